#include "AxisTicks.hpp"
#include <algorithm>
#include <cmath>

namespace jamscope {

namespace {

/// The round steps from the smallest that can matter for this span, increasing.
double firstRoundStep(double span, int maxCount) {
    const double raw = span / std::max(1, maxCount);
    return std::pow(10.0, std::floor(std::log10(raw)));
}

double nextRoundStep(double step) {
    // 1, 2, 5, 10, 20, ... times the same power of ten.
    const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double m = step / decade;
    return m < 1.5 ? 2 * decade : m < 3.5 ? 5 * decade : 10 * decade;
}

QString label(double v, double step, double largest) {
    if (v == 0)
        return QStringLiteral("0");
    // Digits enough to tell ticks a step apart, and to show the integer part in full.
    const int digits =
        std::max({1, static_cast<int>(std::ceil(std::log10(largest / step) - 1e-9)) + 1,
                  static_cast<int>(std::floor(std::log10(largest))) + 1});
    return QString::number(v, 'g', std::min(digits, 15));
}

AxisTicks ticksFor(double lo, double hi, double step) {
    AxisTicks t;
    t.step = step;
    const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
    const long last = static_cast<long>(std::floor(hi / step + 1e-9));
    for (long k = first; k <= last; ++k)
        t.values.push_back(k == 0 ? 0.0 : double(k) * step);
    double largest = 0;
    for (const double v : t.values)
        largest = std::max(largest, std::abs(v));
    for (const double v : t.values)
        t.labels << label(v, step, largest);
    return t;
}

bool usable(double lo, double hi) {
    return std::isfinite(lo) && std::isfinite(hi) && hi > lo;
}

} // namespace

AxisTicks roundTicks(double lo, double hi, int maxCount) {
    if (!usable(lo, hi) || maxCount < 1)
        return {};
    for (double step = firstRoundStep(hi - lo, maxCount);; step = nextRoundStep(step)) {
        AxisTicks t = ticksFor(lo, hi, step);
        if (static_cast<int>(t.values.size()) <= maxCount)
            return t;
    }
}

AxisTicks roundRange(double& lo, double& hi, int maxCount) {
    if (!usable(lo, hi) || maxCount < 2)
        return {};
    for (double step = firstRoundStep(hi - lo, maxCount - 1);; step = nextRoundStep(step)) {
        const double a = std::floor(lo / step + 1e-9) * step,
                     b = std::ceil(hi / step - 1e-9) * step;
        AxisTicks t = ticksFor(a, b, step);
        if (static_cast<int>(t.values.size()) <= maxCount) {
            lo = t.values.front();
            hi = t.values.back();
            return t;
        }
    }
}

} // namespace jamscope
