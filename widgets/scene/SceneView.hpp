#pragma once
// Which part of the world a drawer shows: a centre and the half height of the visible region, and
// the map between world coordinates and the pixels of a target of a given size (y up in the
// world, down in pixels). The fitted view shows the cell and the disks sticking out of it, with
// the strip for the colour bar kept free at the right.
#include "PackingScene.hpp"

namespace jamscope::scene {

struct ViewState {
    double cx = 0.5, cy = 0.5, halfHeight = 0.6;
};

/// The view that fits the scene's cell into a target of this aspect ratio (width / height).
ViewState fitView(const PackingScene& scene, double aspect);

/// The same view in a target of another aspect ratio: the same centre, and at least what was
/// shown (a wider target shows more on the sides, a narrower one more above and below).
ViewState viewForAspect(const ViewState& view, double fromAspect, double toAspect);

/// World <-> pixel coordinates of a view drawn into width x height (logical) pixels.
class ViewTransform {
public:
    ViewTransform(const ViewState& view, double width, double height);
    double worldPerPixel() const { return 2 * view_.halfHeight / height_; }
    Point toPixel(double x, double y) const;
    Point toWorld(double px, double py) const;
    double width() const { return width_; }
    double height() const { return height_; }
    /// The world rectangle shown {x0, y0, x1, y1}.
    std::array<double, 4> worldBounds() const;

private:
    ViewState view_;
    double width_, height_;
};

} // namespace jamscope::scene
