#pragma once
// Colour checks on rendered images (the packing view's and the landscape view's tests): a pixel
// of a colour within a tolerance per channel, and how many pixels have it.
#include <QColor>
#include <QImage>
#include <cstdlib>

inline bool isColor(QRgb p, QColor c, int tolerance = 2) {
    return std::abs(qRed(p) - c.red()) <= tolerance &&
           std::abs(qGreen(p) - c.green()) <= tolerance &&
           std::abs(qBlue(p) - c.blue()) <= tolerance;
}

/// The pixels of an RGB32 (or ARGB32) image within the tolerance of c.
inline int countColor(const QImage& img, QColor c, int tolerance = 2) {
    const QImage rgb = img.convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int y = 0; y < rgb.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x)
            n += isColor(line[x], c, tolerance);
    }
    return n;
}
