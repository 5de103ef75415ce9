#pragma once
// Tick values and labels for the plots' axes: round numbers (1, 2 or 5 times a power of ten), at
// most a given count, each value computed as k times the step, so that 0 is exactly 0 (Qt's own
// ticks add the step repeatedly and label 0 as 6.93889e-18), and labels with only the digits
// that tell the ticks apart (no "0.00388779" where 0.004 is meant, so narrow plots do not make
// strain labels collide).
#include <QString>
#include <QStringList>
#include <vector>

class QCategoryAxis;

namespace jamscope {

struct AxisTicks {
    double step = 0;
    std::vector<double> values; ///< increasing, within [lo, hi]
    QStringList labels;         ///< one per value
};

/// Round ticks inside [lo, hi], at most maxCount of them (at least 2 for a range that holds two
/// multiples of some round step). Empty for a range that is not finite or not increasing.
AxisTicks roundTicks(double lo, double hi, int maxCount);

/// The same, but for a range to be widened to round numbers: also returns, in lo and hi, the
/// range from the first tick to the last (the axis range to show).
AxisTicks roundRange(double& lo, double& hi, int maxCount);

/// Shows [lo, hi] on the axis with these ticks as its labels and grid lines.
void applyTicks(QCategoryAxis* axis, double lo, double hi, const AxisTicks& ticks);

} // namespace jamscope
