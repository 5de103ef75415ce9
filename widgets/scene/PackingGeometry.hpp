#pragma once
// Pure geometry and colour helpers of the packing view (no Qt, no VTK): wrapping into the sheared
// periodic cell, image vectors, colour maps, and the distances used for picking. Kept apart so
// that tests and exporters can reproduce what the view draws.
#include <array>
#include <cstdint>

namespace jamscope::packing {

/// The cell is the parallelogram with edges a1 = (Lx, 0) and a2 = (gamma Lx, Ly) (DESIGN.md 1).
struct Cell {
    double Lx = 1, Ly = 1, gamma = 0;

    double area() const { return Lx * Ly; }
    /// The lattice vector n1 a1 + n2 a2.
    std::array<double, 2> image(int n1, int n2) const {
        return {n1 * Lx + n2 * gamma * Lx, n2 * Ly};
    }
};

/// A position wrapped into the cell: (x, y) = r - n1 a1 - n2 a2 with fractional coordinates
/// s2 = y / Ly and s1 = (x - gamma Lx s2) / Lx both in [0, 1).
struct Wrapped {
    double x = 0, y = 0;
    int n1 = 0, n2 = 0; ///< the lattice vector subtracted
};

Wrapped wrapIntoCell(const Cell& cell, double x, double y);

/// Subtracts a given lattice vector (used to wrap a second state of the same disks the same way).
inline Wrapped shiftByImage(const Cell& cell, double x, double y, int n1, int n2) {
    const auto a = cell.image(n1, n2);
    return {x - a[0], y - a[1], n1, n2};
}

/// The 8 neighbouring image offsets (n1, n2) != (0, 0), in a fixed order.
constexpr std::array<std::array<int, 2>, 8> neighbourImages{
    {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}}};

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

/// Sequential colour maps on t in [0, 1] (clamped): viridis (size, contact number) and a
/// yellow-orange-red map (pressure), both by linear interpolation between control points.
Rgb viridis(double t);
Rgb yellowOrangeRed(double t);
/// The colour blended towards white by the fraction f (images are drawn lighter).
Rgb lighter(Rgb c, double f);

/// Squared distance from point p to segment [a, b].
double distanceToSegmentSquared(double px, double py, double ax, double ay, double bx, double by);

/// Number of sides of the polygon whose every other edge draws a dashed circle.
constexpr int circleSides = 24;

} // namespace jamscope::packing
