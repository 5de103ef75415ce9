#pragma once
// The landscape picture (widgets/LandscapePicture.hpp) as a file: PNG at any size, SVG
// (QSvgGenerator: the regions, lines and contours as vector paths, the text as text) and PDF
// (QPdfWriter, one page of the picture's size in points). The same paint function draws all three
// and the screen. Each file is written whole or not at all (QSaveFile).
#include "LandscapePicture.hpp"
#include <QImage>
#include <QSize>
#include <QString>

namespace jamscope {

/// The picture as an image of this size (white background).
QImage renderLandscape(const LandscapePicture& picture, QSize size);

/// Each returns an empty string on success, else why nothing was written.
QString exportLandscapePng(const LandscapePicture& picture, const QString& path, QSize size);
QString exportLandscapeSvg(const LandscapePicture& picture, const QString& path, QSize size);
QString exportLandscapePdf(const LandscapePicture& picture, const QString& path, QSize size);
/// By the file's extension: .png, .svg or .pdf (else an error naming them).
QString exportLandscape(const LandscapePicture& picture, const QString& path, QSize size);

} // namespace jamscope
