#pragma once
// Pictures as files: PNG at any size (a raster QImage, not a screen grab), SVG (QSvgGenerator) and
// PDF (QPdfWriter), all drawn by one painting function on their device, and written all or nothing
// through the one atomic writer of the project (io/AtomicFile.hpp): the bytes are made in memory,
// then writeFileAtomically puts them in place, so a failed or cancelled export never leaves a
// torn file. Used by the packing view, the plots, the CLI's render and (for movie frames)
// MovieWriter.
#include <QImage>
#include <QSize>
#include <QSizeF>
#include <QString>
#include <functional>
#include <optional>
#include <string>

class QPainter;

namespace jamscope::render {

enum class ImageFormat { Png, Svg, Pdf };

/// By the extension (.png, .svg, .pdf; any case); nullopt for any other.
std::optional<ImageFormat> imageFormatOf(const std::string& path);

/// Draws into painter's coordinates of the given logical size.
using Painting = std::function<void(QPainter& painter, QSizeF size)>;

struct ImageRequest {
    QSize size{1200, 900}; ///< logical pixels (the SVG's user units, the PDF's points)
    double scale = 1;      ///< device pixels per logical pixel in a PNG (its DPI is 96 x scale)
    QString title, description;
};

/// The largest side and area of a raster picture, in device pixels (a 4K image at scale 2 fits).
constexpr int maxImageSide = 16384;
constexpr double maxImagePixels = 67108864; // 2^26

/// BadInput unless the size is positive, the scale in [0.1, 16] and the raster within the limits
/// above (checked before any memory is taken).
void checkImageRequest(const ImageRequest& request);

/// The painting as a raster image of size x scale device pixels (RGB32), at 96 x scale DPI.
QImage renderImage(const ImageRequest& request, const Painting& painting);

/// Writes the painting to path in the format, atomically. BadInput for a bad request, IoError
/// (naming path and the reason) if the file cannot be written.
void writeImage(const std::string& path, ImageFormat format, const ImageRequest& request,
                const Painting& painting);

/// Writes an image as PNG, atomically.
void writePng(const std::string& path, const QImage& image);

} // namespace jamscope::render
