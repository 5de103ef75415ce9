#pragma once
// Draws a PackingScene with QPainter: the raster PNG (a QImage of any size), the SVG
// (QSvgGenerator) and the PDF (QPdfWriter) are this one drawing on three devices, so they show the
// same picture, and the picture of the on-screen view (the same scene, style and layout; the view
// rasterizes its disks and contacts with VTK, and draws its colour bar and legend with the
// functions below). Disks are circles with a one-pixel rim, contacts lines as wide as their
// forces, arrows closed paths, the cell a polygon; the colour bar keeps its strip at the right and
// the legend sits at the bottom left.
//
// Sizes are in logical pixels of the painter's coordinates (an image drawn at scale S scales the
// painter by S first). Nothing outside the view is drawn: an SVG holds one circle per disk shown.
#include "PackingScene.hpp"
#include "SceneView.hpp"
#include <QColor>
#include <QFont>
#include <QRectF>
#include <QSizeF>

class QPainter;

namespace jamscope::render {

QColor toQColor(scene::Rgb c);

/// The background, the primitives, the colour bar (if the scene has one) and the legend.
void paintScene(QPainter& painter, const scene::PackingScene& scene, const scene::ViewState& view,
                QSizeF size);

/// The primitives alone (no background, colour bar or legend).
void paintPrimitives(QPainter& painter, const scene::PackingScene& scene,
                     const scene::ViewTransform& transform);

/// The colour bar (if the scene has one) and the legend, over what is drawn.
void paintDecorations(QPainter& painter, const scene::PackingScene& scene, QSizeF size);

/// The text size of the colour bar, the legend and a movie's overlay in a picture of this size.
double textPixels(QSizeF size);
/// The font of that text.
QFont textFont(double pixels);
/// The box under a legend or an overlay's text: the background, nearly opaque, and a thin rim.
void paintPanel(QPainter& painter, const QRectF& box);

} // namespace jamscope::render
