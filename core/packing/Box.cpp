#include "packing/Box.hpp"
#include <cmath>
#include <utility>

namespace jamscope {

template <class Real>
Real Box<Real>::shortestImage() const {
    // Lagrange-Gauss reduction of the lattice basis: the first vector of a reduced basis is a
    // shortest non-zero lattice vector, whatever the shape of the cell.
    Vec2<Real> u = edge1(), v = edge2();
    if (u.squaredNorm() > v.squaredNorm())
        std::swap(u, v);
    for (int it = 0; it < 200; ++it) {
        v -= std::round(u.dot(v) / u.squaredNorm()) * u;
        if (v.squaredNorm() >= u.squaredNorm())
            break;
        std::swap(u, v);
    }
    return u.norm();
}

template struct Box<double>;
template struct Box<long double>;

} // namespace jamscope
