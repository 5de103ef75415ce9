#pragma once
// Image checks against the reference images in tests/baselines: an image matches when the mean
// absolute difference over pixels and channels and the fraction of pixels with a channel off by
// more than 64 are under the test's tolerance. The default (1 % of 255 and 1.5 % of the pixels)
// is for OpenGL renders, whose antialiased edges and text may move by a pixel between rasterizers
// (the references are made with Mesa llvmpipe under Xvfb, as CI runs it); QPainter's raster
// engine draws the same pixels anywhere but the text, and its pictures take a tighter one.
//
// The rendered image is always written next to the test binary (NAME.actual.png) for inspection;
// with JAMSCOPE_UPDATE_BASELINES=1 it is also copied over the reference (the check still fails on
// that run if the reference was missing or differed). A missing reference fails.
#include "../common/ImageDifference.hpp"
#include <QDir>
#include <QFile>
#include <QImage>
#include <QString>

namespace imageBaseline {

struct Tolerance {
    double meanAbs = 0.01;
    double badPixels = 0.015;
};

/// Empty if the image matches tests/baselines/NAME.png (JAMSCOPE_BASELINES), else why not.
inline QString mismatch(const QImage& image, const QString& name, Tolerance tolerance = {}) {
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    const QString actual = QDir::current().absoluteFilePath(name + ".actual.png");
    img.save(actual);
    const QString ref = QString(JAMSCOPE_BASELINES) + "/" + name + ".png";
    const bool exists = QFile::exists(ref);
    if (qEnvironmentVariableIntValue("JAMSCOPE_UPDATE_BASELINES") == 1) {
        QFile::remove(ref);
        img.save(ref);
    }
    if (!exists)
        return "missing reference image " + ref + " (rendered: " + actual +
               "; set JAMSCOPE_UPDATE_BASELINES=1 to store it)";
    const QImage expected = QImage(ref).convertToFormat(QImage::Format_RGB32);
    if (expected.size() != img.size())
        return QString("%1 is %2x%3, the image %4x%5")
            .arg(ref)
            .arg(expected.width())
            .arg(expected.height())
            .arg(img.width())
            .arg(img.height());
    const ImageDifference d = compareImages(img, expected);
    if (d.meanAbs < tolerance.meanAbs && d.badPixels < tolerance.badPixels)
        return {};
    return QString("differs from %1: mean %2, bad pixels %3 (rendered: %4)")
        .arg(ref)
        .arg(d.meanAbs)
        .arg(d.badPixels)
        .arg(actual);
}

} // namespace imageBaseline
