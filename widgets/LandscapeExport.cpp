#include "LandscapeExport.hpp"
#include <QObject>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <functional>

namespace jamscope {

namespace {

constexpr int maxSide = 20000;

QString badSize(QSize size) {
    if (size.width() < 100 || size.height() < 100 || size.width() > maxSide ||
        size.height() > maxSide)
        return QObject::tr("the size %1 x %2 is out of range (100 to %3 on each side)")
            .arg(size.width())
            .arg(size.height())
            .arg(maxSide);
    return {};
}

/// Writes path through a QSaveFile: nothing is left unless write() succeeds and the file commits.
QString saveWith(const QString& path, const std::function<QString(QIODevice&)>& write) {
    if (path.isEmpty())
        return QObject::tr("no file name given");
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QObject::tr("cannot write %1: %2").arg(path, file.errorString());
    const QString why = write(file);
    if (!why.isEmpty()) {
        file.cancelWriting();
        return why;
    }
    if (file.error() != QFileDevice::NoError || !file.commit())
        return QObject::tr("cannot write %1: %2").arg(path, file.errorString());
    return {};
}

void paintOn(QPainter& painter, const LandscapePicture& picture, QSizeF size) {
    painter.setRenderHint(QPainter::TextAntialiasing);
    picture.paint(painter, QRectF(QPointF(0, 0), size));
}

} // namespace

QImage renderLandscape(const LandscapePicture& picture, QSize size) {
    QImage image(size, QImage::Format_RGB32);
    if (image.isNull())
        return image;
    image.fill(Qt::white);
    QPainter painter(&image);
    paintOn(painter, picture, size);
    return image;
}

QString exportLandscapePng(const LandscapePicture& picture, const QString& path, QSize size) {
    if (const QString why = badSize(size); !why.isEmpty())
        return why;
    const QImage image = renderLandscape(picture, size);
    if (image.isNull())
        return QObject::tr("cannot allocate a %1 x %2 image").arg(size.width()).arg(size.height());
    return saveWith(path, [&](QIODevice& out) {
        return image.save(&out, "PNG") ? QString() : QObject::tr("cannot encode PNG %1").arg(path);
    });
}

QString exportLandscapeSvg(const LandscapePicture& picture, const QString& path, QSize size) {
    if (const QString why = badSize(size); !why.isEmpty())
        return why;
    return saveWith(path, [&](QIODevice& out) {
        QSvgGenerator svg;
        svg.setOutputDevice(&out);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setResolution(96); // a screen's, for the physical size; the text is sized in pixels
        svg.setTitle(QObject::tr("Jamscope landscape"));
        svg.setDescription(QObject::tr("Packing fraction-strain landscape: families, Σ contours, "
                                       "point and jump lines"));
        QPainter painter;
        if (!painter.begin(&svg))
            return QObject::tr("cannot start the SVG of %1").arg(path);
        paintOn(painter, picture, size);
        painter.end();
        return QString();
    });
}

QString exportLandscapePdf(const LandscapePicture& picture, const QString& path, QSize size) {
    if (const QString why = badSize(size); !why.isEmpty())
        return why;
    return saveWith(path, [&](QIODevice& out) {
        QPdfWriter pdf(&out);
        // One point per unit of the picture: a page of the picture's size.
        pdf.setResolution(72);
        pdf.setPageSize(
            QPageSize(QSizeF(size), QPageSize::Point, QString(), QPageSize::ExactMatch));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setTitle(QObject::tr("Jamscope landscape"));
        pdf.setCreator(QStringLiteral("Jamscope"));
        QPainter painter;
        if (!painter.begin(&pdf))
            return QObject::tr("cannot start the PDF of %1").arg(path);
        paintOn(painter, picture, QSizeF(pdf.width(), pdf.height()));
        painter.end();
        return QString();
    });
}

QString exportLandscape(const LandscapePicture& picture, const QString& path, QSize size) {
    const QString lower = path.toLower();
    if (lower.endsWith(".png"))
        return exportLandscapePng(picture, path, size);
    if (lower.endsWith(".svg"))
        return exportLandscapeSvg(picture, path, size);
    if (lower.endsWith(".pdf"))
        return exportLandscapePdf(picture, path, size);
    return QObject::tr("%1: the landscape is exported as .png, .svg or .pdf").arg(path);
}

} // namespace jamscope
