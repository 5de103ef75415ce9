#include "SceneView.hpp"
#include "SceneStyle.hpp"
#include <algorithm>

namespace jamscope::scene {

ViewState fitView(const PackingScene& s, double aspect) {
    ViewState v;
    if (s.empty || !(aspect > 0))
        return v;
    const double gx = s.cell.gamma * s.cell.Lx;
    const double margin = s.maxRadius + kFitMargin * std::max(s.cell.Lx, s.cell.Ly);
    const double x0 = std::min(0.0, gx) - margin, x1 = std::max(s.cell.Lx, s.cell.Lx + gx) + margin;
    const double y0 = -margin, y1 = s.cell.Ly + margin;
    const double legend = s.hasColorBar() ? kLegendFraction : 0.0;
    v.halfHeight = std::max((y1 - y0) / 2, (x1 - x0) / 2 / (aspect * (1 - legend)));
    v.cx = (x0 + x1) / 2 + legend * v.halfHeight * aspect;
    v.cy = (y0 + y1) / 2;
    return v;
}

ViewState viewForAspect(const ViewState& view, double fromAspect, double toAspect) {
    ViewState v = view;
    if (fromAspect > 0 && toAspect > 0)
        v.halfHeight = std::max(view.halfHeight, view.halfHeight * fromAspect / toAspect);
    return v;
}

ViewTransform::ViewTransform(const ViewState& view, double width, double height)
    : view_(view), width_(std::max(1.0, width)), height_(std::max(1.0, height)) {}

Point ViewTransform::toPixel(double x, double y) const {
    const double s = worldPerPixel();
    return {width_ / 2 + (x - view_.cx) / s, height_ / 2 - (y - view_.cy) / s};
}

Point ViewTransform::toWorld(double px, double py) const {
    const double s = worldPerPixel();
    return {view_.cx + (px - width_ / 2) * s, view_.cy - (py - height_ / 2) * s};
}

std::array<double, 4> ViewTransform::worldBounds() const {
    const double hh = view_.halfHeight, hw = hh * width_ / height_;
    return {view_.cx - hw, view_.cy - hh, view_.cx + hw, view_.cy + hh};
}

} // namespace jamscope::scene
