#include "packing/Packing.hpp"
#include "Error.hpp"
#include <cmath>
#include <sstream>

namespace jamscope {

namespace {
template <class Real>
bool finite(Real x) {
    return std::isfinite(x);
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
    const Real shortest = box.shortestImage();
    const Real largest = maxDiameter();
    if (largest >= shortest) {
        why << "the box is too small: a disk of diameter " << static_cast<double>(largest)
            << " overlaps its own periodic image (shortest lattice vector "
            << static_cast<double>(shortest) << ")";
        throw BadInput(why.str());
    }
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
