#pragma once
// The legend of a view: a boxed list at the bottom left of what a reader cannot tell from the
// picture alone (contacts added and removed at an event, the dashed state before it), each with
// the symbol the drawers use. Nothing is drawn when there is nothing to explain.
#include "PackingScene.hpp"
#include <QRectF>
#include <QSizeF>
#include <vector>

class QPainter;

namespace jamscope::render {

/// Where the legend goes in a picture of this size (empty for no entries).
QRectF legendBox(const std::vector<scene::LegendEntry>& entries, QSizeF size);

void paintLegend(QPainter& painter, const std::vector<scene::LegendEntry>& entries, QSizeF size);

} // namespace jamscope::render
