#include "ImageExport.hpp"
#include "Error.hpp"
#include "FileExtension.hpp"
#include "io/AtomicFile.hpp"
#include <QBuffer>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <cmath>
#include <string_view>

namespace jamscope::render {

std::optional<ImageFormat> imageFormatOf(const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext == "png")
        return ImageFormat::Png;
    if (ext == "svg")
        return ImageFormat::Svg;
    if (ext == "pdf")
        return ImageFormat::Pdf;
    return std::nullopt;
}

void checkImageRequest(const ImageRequest& r) {
    if (r.size.width() <= 0 || r.size.height() <= 0)
        throw BadInput("the image size " + std::to_string(r.size.width()) + "x" +
                       std::to_string(r.size.height()) + " is not positive");
    if (!(r.scale >= 0.1 && r.scale <= 16))
        throw BadInput("the scale must be in [0.1, 16], got " + std::to_string(r.scale));
    const double w = std::round(r.size.width() * r.scale),
                 h = std::round(r.size.height() * r.scale);
    if (w < 1 || h < 1 || w > maxImageSide || h > maxImageSide || w * h > maxImagePixels)
        throw BadInput("an image of " + std::to_string(long(w)) + "x" + std::to_string(long(h)) +
                       " pixels is larger than " + std::to_string(maxImageSide) +
                       " pixels a side or 2^26 pixels in all");
}

QImage renderImage(const ImageRequest& r, const Painting& painting) {
    checkImageRequest(r);
    const QSize pixels(static_cast<int>(std::round(r.size.width() * r.scale)),
                       static_cast<int>(std::round(r.size.height() * r.scale)));
    QImage image(pixels, QImage::Format_RGB32);
    if (image.isNull())
        throw IoError("cannot allocate an image of " + std::to_string(pixels.width()) + "x" +
                      std::to_string(pixels.height()) + " pixels");
    image.fill(Qt::white);
    const int dpm = static_cast<int>(std::lround(96 * r.scale / 0.0254));
    image.setDotsPerMeterX(dpm);
    image.setDotsPerMeterY(dpm);
    QPainter p(&image);
    p.scale(double(pixels.width()) / r.size.width(), double(pixels.height()) / r.size.height());
    painting(p, QSizeF(r.size));
    p.end();
    return image;
}

namespace {

void writeBytes(const std::string& path, const QByteArray& bytes) {
    writeFileAtomically(path, std::string_view(bytes.constData(), std::size_t(bytes.size())));
}

QByteArray pngBytes(const QImage& image) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG"))
        throw IoError("cannot encode the PNG");
    return bytes;
}

QByteArray svgBytes(const ImageRequest& r, const Painting& painting) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(r.size);
    // 96 DPI, the CSS pixel: the file's width and height (in mm) are then r.size pixels in a
    // browser, Inkscape or rsvg-convert (Qt's default, 72, made them a third larger).
    svg.setResolution(96);
    svg.setViewBox(QRect(QPoint(0, 0), r.size));
    svg.setTitle(r.title);
    svg.setDescription(r.description);
    QPainter p;
    if (!p.begin(&svg))
        throw IoError("cannot start the SVG");
    painting(p, QSizeF(r.size));
    p.end();
    return bytes;
}

QByteArray pdfBytes(const ImageRequest& r, const Painting& painting) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter pdf(&buffer);
        // One page of the picture's size in points, drawn at 72 DPI: a logical pixel is a point.
        pdf.setPageSize(
            QPageSize(QSizeF(r.size), QPageSize::Point, QString(), QPageSize::ExactMatch));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setResolution(72);
        pdf.setTitle(r.title);
        pdf.setCreator(QStringLiteral("Jamscope"));
        QPainter p;
        if (!p.begin(&pdf))
            throw IoError("cannot start the PDF");
        painting(p, QSizeF(r.size));
        p.end();
    }
    return bytes;
}

} // namespace

void writeImage(const std::string& path, ImageFormat format, const ImageRequest& r,
                const Painting& painting) {
    checkImageRequest(r);
    switch (format) {
    case ImageFormat::Png:
        return writeBytes(path, pngBytes(renderImage(r, painting)));
    case ImageFormat::Svg:
        return writeBytes(path, svgBytes(r, painting));
    case ImageFormat::Pdf:
        return writeBytes(path, pdfBytes(r, painting));
    }
}

void writePng(const std::string& path, const QImage& image) {
    writeBytes(path, pngBytes(image));
}

} // namespace jamscope::render
