#pragma once
// How far two images of the same size are apart, for the reference-image checks (the packing
// view's, the exported pictures'): the mean absolute difference and the share of clearly wrong
// pixels. The tolerances each test uses are measured and stated next to it.
#include <QImage>
#include <algorithm>
#include <cstdlib>

struct ImageDifference {
    double meanAbs = 0;   ///< mean |a - b| over pixels and channels, as a fraction of 255
    double badPixels = 0; ///< fraction of pixels with some channel off by more than 64
};

inline ImageDifference compareImages(const QImage& a, const QImage& b) {
    ImageDifference d;
    double sum = 0;
    long bad = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            const int dr = std::abs(qRed(p) - qRed(q)), dg = std::abs(qGreen(p) - qGreen(q)),
                      db = std::abs(qBlue(p) - qBlue(q));
            sum += dr + dg + db;
            if (std::max({dr, dg, db}) > 64)
                ++bad;
        }
    const double pixels = double(a.width()) * a.height();
    d.meanAbs = sum / (3 * 255.0 * pixels);
    d.badPixels = bad / pixels;
    return d;
}
