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
#include <QDir>
#include <QFile>
#include <QImage>
#include <QString>
#include <algorithm>
#include <cstdlib>

namespace imageBaseline {

struct Difference {
    double meanAbs = 0;   ///< mean |a - b| over pixels and channels, as a fraction of 255
    double badPixels = 0; ///< fraction of pixels with some channel off by more than 64
};

struct Tolerance {
    double meanAbs = 0.01;
    double badPixels = 0.015;
};

inline Difference compare(const QImage& a, const QImage& b) {
    Difference d;
    double sum = 0;
    long bad = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            const int dr = std::abs(qRed(p) - qRed(q)), dg = std::abs(qGreen(p) - qGreen(q)),
                      db = std::abs(qBlue(p) - qBlue(q));
            sum += dr + dg + db;
            bad += std::max({dr, dg, db}) > 64 ? 1 : 0;
        }
    const double pixels = double(a.width()) * a.height();
    d.meanAbs = sum / (3 * 255.0 * pixels);
    d.badPixels = bad / pixels;
    return d;
}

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
    const Difference d = compare(img, expected);
    if (d.meanAbs < tolerance.meanAbs && d.badPixels < tolerance.badPixels)
        return {};
    return QString("differs from %1: mean %2, bad pixels %3 (rendered: %4)")
        .arg(ref)
        .arg(d.meanAbs)
        .arg(d.badPixels)
        .arg(actual);
}

} // namespace imageBaseline
