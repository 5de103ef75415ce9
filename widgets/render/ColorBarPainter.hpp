#pragma once
// The colour bar of a scene's colour scale, in the strip at the right of a view (kLegendFraction of
// its width), drawn with QPainter on every device: the on-screen view, PNG, SVG and PDF. A
// continuous scale is a vertical gradient with round ticks (AxisTicks.hpp), a uniform field one
// colour and its value in the heading, contact numbers one box each.
#include "AxisTicks.hpp"
#include "DiskColors.hpp"
#include <QRectF>
#include <QSizeF>

class QPainter;

namespace jamscope::render {

/// The strip a picture of this size keeps for the colour bar.
QRectF colorBarStrip(QSizeF size);

/// The ticks the bar of a picture of this size shows: round values for a continuous scale, none
/// for a uniform field or contact numbers (whose boxes are labelled).
AxisTicks colorBarTicks(const scene::ColorScale& scale, QSizeF size);

/// Clears the strip to the background and draws the bar, its heading and its labels.
void paintColorBar(QPainter& painter, const scene::ColorScale& scale, QSizeF size);

} // namespace jamscope::render
