// applyTicks (AxisTicks.hpp): kept apart from the tick values, which the raster colour bar uses
// without Qt Charts.
#include "AxisTicks.hpp"
#include <QCategoryAxis>
#include <algorithm>

namespace jamscope {

void applyTicks(QCategoryAxis* axis, double lo, double hi, const AxisTicks& ticks) {
    for (const QString& l : axis->categoriesLabels())
        axis->remove(l);
    axis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    // A category ends at each tick and is labelled there; the first starts below the range.
    axis->setStartValue(ticks.values.empty() ? lo
                                             : std::min(lo, ticks.values.front()) -
                                                   (ticks.step > 0 ? ticks.step : 1));
    for (std::size_t k = 0; k < ticks.values.size(); ++k)
        axis->append(ticks.labels[static_cast<int>(k)], ticks.values[k]);
    axis->setRange(lo, hi);
}

} // namespace jamscope
