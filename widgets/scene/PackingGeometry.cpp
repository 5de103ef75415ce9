#include "PackingGeometry.hpp"
#include <algorithm>
#include <cmath>

namespace jamscope::packing {

Wrapped wrapIntoCell(const Cell& cell, double x, double y) {
    const double s2 = y / cell.Ly;
    const double s1 = (x - cell.gamma * cell.Lx * s2) / cell.Lx;
    Wrapped w = shiftByImage(cell, x, y, static_cast<int>(std::floor(s1)),
                             static_cast<int>(std::floor(s2)));
    return w;
}

namespace {

template <std::size_t n>
Rgb interpolate(const std::array<Rgb, n>& stops, double t) {
    if (!(t > 0)) // also NaN
        t = 0;
    if (t > 1)
        t = 1;
    const double u = t * (n - 1);
    const std::size_t k = std::min(static_cast<std::size_t>(u), n - 2);
    const double f = u - k;
    auto mix = [f](std::uint8_t a, std::uint8_t b) {
        return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
    };
    return {mix(stops[k].r, stops[k + 1].r), mix(stops[k].g, stops[k + 1].g),
            mix(stops[k].b, stops[k + 1].b)};
}

} // namespace

Rgb viridis(double t) {
    static const std::array<Rgb, 9> stops{{{68, 1, 84},
                                           {71, 44, 122},
                                           {59, 81, 139},
                                           {44, 113, 142},
                                           {33, 144, 141},
                                           {39, 173, 129},
                                           {92, 200, 99},
                                           {170, 220, 50},
                                           {253, 231, 37}}};
    return interpolate(stops, t);
}

Rgb yellowOrangeRed(double t) {
    static const std::array<Rgb, 5> stops{
        {{255, 255, 204}, {254, 217, 118}, {253, 141, 60}, {227, 26, 28}, {128, 0, 38}}};
    return interpolate(stops, t);
}

Rgb lighter(Rgb c, double f) {
    auto up = [f](std::uint8_t v) {
        return static_cast<std::uint8_t>(std::lround(v + f * (255 - v)));
    };
    return {up(c.r), up(c.g), up(c.b)};
}

double distanceToSegmentSquared(double px, double py, double ax, double ay, double bx, double by) {
    const double ux = bx - ax, uy = by - ay;
    const double len2 = ux * ux + uy * uy;
    double t = len2 > 0 ? ((px - ax) * ux + (py - ay) * uy) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const double dx = px - (ax + t * ux), dy = py - (ay + t * uy);
    return dx * dx + dy * dy;
}

} // namespace jamscope::packing
