#include "packing/Packing.hpp"
#include "Error.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <vector>

namespace jamscope {

namespace {
template <class Real>
bool finite(Real x) {
    return std::isfinite(x);
}
template <class Real>
std::string text(Real x) {
    std::ostringstream out;
    out << static_cast<double>(x);
    return out.str();
}

/// Offsets between disks are ints: the strain and the spread of the disks' fractional coordinates
/// must stay within kMaxPeriods (a tilt of 2.6e11 wrapped an offset around and touching disks had
/// U = 0), and squared lengths within the range of Real.
template <class Real>
void checkRepresentable(const Packing<Real>& p) {
    const Box<Real>& b = p.box;
    if (b.Lx > Real(kMaxEdge) || b.Ly > Real(kMaxEdge) || std::abs(b.gamma) * b.Lx > Real(kMaxEdge))
        throw BadInput("the box (Lx = " + text(b.Lx) + ", Ly = " + text(b.Ly) +
                       ", tilt gamma Lx = " + text(b.gamma * b.Lx) + ") is beyond " +
                       text(kMaxEdge) + ": its squared lengths cannot be represented");
    if (std::abs(b.gamma) > Real(kMaxPeriods))
        throw BadInput("the shear strain gamma = " + text(b.gamma) + " is beyond +-" +
                       text(kMaxPeriods) + ": lattice image offsets could not be represented");
    // The extremes of each fractional coordinate, and the disks at them.
    const Vec2<Real> s0 = b.fractional(p.position(0));
    Real lo[2] = {s0.x(), s0.y()}, hi[2] = {s0.x(), s0.y()};
    int first[2] = {0, 0}, last[2] = {0, 0};
    for (int i = 1; i < p.size(); ++i) {
        const Vec2<Real> s = b.fractional(p.position(i));
        for (int c = 0; c < 2; ++c) {
            if (s[c] < lo[c])
                lo[c] = s[c], first[c] = i;
            if (s[c] > hi[c])
                hi[c] = s[c], last[c] = i;
        }
    }
    for (int c = 0; c < 2; ++c)
        if (!(hi[c] - lo[c] <= Real(kMaxPeriods)))
            throw BadInput("disks " + std::to_string(std::min(first[c], last[c])) + " and " +
                           std::to_string(std::max(first[c], last[c])) + " are " +
                           text(hi[c] - lo[c]) + " periods of the cell apart, more than " +
                           text(kMaxPeriods) + ": lattice image offsets could not be represented");
}

/// Two disks at the same position (or so close that their squared distance underflows) have a
/// contact force without direction (r_ij / |r_ij| = 0 / 0): the state is not a packing. Disks are
/// sorted by their wrapped fractional coordinates, where coinciding disks are neighbours.
template <class Real>
void checkDistinctPositions(const Packing<Real>& p) {
    std::vector<Vec2<Real>> s(static_cast<std::size_t>(p.size()));
    for (int i = 0; i < p.size(); ++i) {
        Vec2<Real> f = p.box.fractional(p.position(i));
        f.x() -= std::floor(f.x());
        f.y() -= std::floor(f.y());
        s[static_cast<std::size_t>(i)] = f;
    }
    std::vector<int> order(s.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const Vec2<Real>&u = s[static_cast<std::size_t>(a)], &v = s[static_cast<std::size_t>(b)];
        return u.x() < v.x() || (u.x() == v.x() && (u.y() < v.y() || (u.y() == v.y() && a < b)));
    });
    for (std::size_t k = 1; k < order.size(); ++k) {
        const int i = std::min(order[k - 1], order[k]), j = std::max(order[k - 1], order[k]);
        Vec2<Real> ds = s[static_cast<std::size_t>(j)] - s[static_cast<std::size_t>(i)];
        ds.x() -= std::round(ds.x());
        ds.y() -= std::round(ds.y());
        if (p.box.cartesian(ds).squaredNorm() < std::numeric_limits<Real>::min())
            throw BadInput("disks " + std::to_string(i) + " and " + std::to_string(j) +
                           " are at the same position (" + text(p.positions[2 * i]) + ", " +
                           text(p.positions[2 * i + 1]) +
                           "), up to a period: the force between them has no direction");
    }
}

} // namespace

template <class Real>
Real Packing<Real>::maxDiameter() const {
    Real m = 0;
    for (int i = 0; i < size(); ++i)
        m = std::max(m, diameter(i));
    return m;
}

template <class Real>
Real Packing<Real>::diskArea() const {
    const Real pi = Real(3.141592653589793238462643383279502884L);
    Real s = 0;
    for (int i = 0; i < size(); ++i)
        s += diameter(i) * diameter(i);
    return pi * s / Real(4);
}

template <class Real>
Real Packing<Real>::packingFraction() const {
    return diskArea() / box.area();
}

template <class Real>
void Packing<Real>::validate() const {
    std::ostringstream why;
    if (size() == 0)
        throw BadInput("the packing has no disks (N = 0)");
    if (size() > kMaxDisks)
        throw BadInput("N = " + std::to_string(size()) + " disks is more than the " +
                       std::to_string(kMaxDisks) + " Jamscope handles");
    if (positions.size() != 2 * delta.size()) {
        why << "inconsistent N: " << positions.size() / 2 << " positions but " << delta.size()
            << " diameters";
        throw BadInput(why.str());
    }
    if (!finite(box.Lx) || !finite(box.Ly) || !finite(box.gamma) || box.Lx <= 0 || box.Ly <= 0)
        throw BadInput("the box must have finite Lx > 0, Ly > 0 and a finite shear strain");
    if (!finite(eta) || !finite(meanDiameter) || meanDiameter <= 0)
        throw BadInput("eta must be finite and the mean diameter finite and > 0");
    if (!finite(alpha) || alpha <= 1)
        throw BadInput("the potential exponent alpha must be finite and > 1");
    for (int i = 0; i < positions.size(); ++i)
        if (!finite(positions[i]))
            throw BadInput("position of disk " + std::to_string(i / 2) + " is not finite");
    for (int i = 0; i < size(); ++i) {
        if (!finite(delta[i]))
            throw BadInput("delta of disk " + std::to_string(i) + " is not finite");
        if (!(diameter(i) > 0)) {
            why << "eta = " << static_cast<double>(eta) << " makes the diameter of disk " << i
                << " (delta = " << static_cast<double>(delta[i]) << ") "
                << static_cast<double>(diameter(i)) << " <= 0";
            throw BadInput(why.str());
        }
    }
    checkRepresentable(*this);
    const Real shortest = box.shortestImage();
    const Real largest = maxDiameter();
    if (largest >= shortest) {
        why << "the box is too small: a disk of diameter " << static_cast<double>(largest)
            << " overlaps its own periodic image (shortest lattice vector "
            << static_cast<double>(shortest) << ")";
        throw BadInput(why.str());
    }
    checkDistinctPositions(*this);
}

template <class Real>
void wrapIntoCell(Packing<Real>& p) {
    for (int i = 0; i < p.size(); ++i) {
        Vec2<Real> s = p.box.fractional(p.position(i));
        s.x() -= std::floor(s.x());
        s.y() -= std::floor(s.y());
        const Vec2<Real> r = p.box.cartesian(s);
        p.positions[2 * i] = r.x();
        p.positions[2 * i + 1] = r.y();
    }
}

template struct Packing<double>;
template struct Packing<long double>;
template void wrapIntoCell(Packing<double>&);
template void wrapIntoCell(Packing<long double>&);

} // namespace jamscope
