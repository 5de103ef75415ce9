#include "Box.hpp"
#include <cmath>

namespace jamscope {

template <class Real>
Real Box<Real>::shortestImage() const {
    using std::abs;
    using std::floor;
    using std::sqrt;
    // Reduce a2 by the nearest multiple of a1 (Gauss reduction for this shape); then the shortest
    // vector is among small combinations of a1 and the reduced a2.
    const Real k = floor(gamma + Real(0.5));
    const Real g = gamma - k;
    Real best = Lx;
    for (int n2 = 1; n2 <= 3; ++n2)
        for (int n1 = -3; n1 <= 3; ++n1) {
            const Real x = Real(n1) * Lx + Real(n2) * g * Lx;
            const Real y = Real(n2) * Ly;
            best = std::min(best, sqrt(x * x + y * y));
        }
    return best;
}

template struct Box<double>;
template struct Box<long double>;

} // namespace jamscope
