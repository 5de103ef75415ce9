#pragma once
// The landscape picture (LandscapePicture.hpp) as an image or a file, through the project's image
// writers (render/ImageExport.hpp): PNG at any size, SVG (the regions, lines and contours as vector
// paths, the text as text) and PDF (one page of the picture's size in points), each written
// atomically. The same paint function draws them and the screen.
#include "LandscapePicture.hpp"
#include <QImage>
#include <QSize>
#include <QString>

namespace jamscope {

/// The picture as an image of this size (white background); BadInput for a size out of range.
QImage renderLandscape(const LandscapePicture& picture, QSize size);

/// By the file's extension: .png, .svg or .pdf. Returns an empty string on success, else why
/// nothing was written (another extension, a size out of range, a file that cannot be written).
QString exportLandscape(const LandscapePicture& picture, const QString& path, QSize size);

} // namespace jamscope
