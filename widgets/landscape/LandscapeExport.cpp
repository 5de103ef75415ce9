#include "LandscapeExport.hpp"
#include "Error.hpp"
#include "ImageExport.hpp"
#include <QObject>
#include <QPainter>

namespace jamscope {

namespace {

render::ImageRequest requestOf(QSize size) {
    render::ImageRequest r;
    r.size = size;
    r.title = QObject::tr("Jamscope landscape");
    r.description = QObject::tr(
        "Packing fraction-strain landscape: families, Σ contours, point and jump lines");
    return r;
}

render::Painting paintingOf(const LandscapePicture& picture) {
    return [&picture](QPainter& painter, QSizeF size) {
        painter.setRenderHint(QPainter::TextAntialiasing);
        picture.paint(painter, QRectF(QPointF(0, 0), size));
    };
}

} // namespace

QImage renderLandscape(const LandscapePicture& picture, QSize size) {
    return render::renderImage(requestOf(size), paintingOf(picture));
}

QString exportLandscape(const LandscapePicture& picture, const QString& path, QSize size) {
    const std::optional<render::ImageFormat> format = render::imageFormatOf(path.toStdString());
    if (!format)
        return QObject::tr("%1: the landscape is exported as .png, .svg or .pdf").arg(path);
    try {
        render::writeImage(path.toStdString(), *format, requestOf(size), paintingOf(picture));
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

} // namespace jamscope
