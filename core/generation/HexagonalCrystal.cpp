#include "generation/HexagonalCrystal.hpp"
#include "Error.hpp"
#include <cmath>
#include <random>

namespace jamscope {

template <class Real>
Vector<Real> drawDeltas(int n, std::uint64_t seed) {
    // mt19937_64 output is specified by the standard; the uniform mapping is done by hand so the
    // numbers do not depend on the library's distribution implementation.
    std::mt19937_64 rng(seed);
    Vector<Real> d(n);
    for (int i = 0; i < n; ++i)
        d[i] = static_cast<Real>(rng() >> 11) * Real(1.0 / 9007199254740992.0) - Real(0.5);
    if (n > 0)
        d.array() -= d.sum() / Real(n);
    return d;
}

template <class Real>
Packing<Real> hexagonalCrystal(const CrystalSpec& spec) {
    if (spec.nx < 1 || spec.ny < 2 || spec.ny % 2 != 0)
        throw BadInput("crystal: need nx >= 1 and an even ny >= 2 (got nx = " +
                       std::to_string(spec.nx) + ", ny = " + std::to_string(spec.ny) + ")");
    if (static_cast<long long>(spec.nx) * spec.ny > kMaxDisks)
        throw BadInput(
            "crystal: nx ny = " + std::to_string(static_cast<long long>(spec.nx) * spec.ny) +
            " disks is more than the " + std::to_string(kMaxDisks) + " Jamscope handles");
    // Soft disks may overlap: phi >= 1 is physical (only nearest neighbours touch up to 3 phi_x).
    if (!(std::isfinite(spec.phi) && spec.phi > 0 && spec.phi < 2.5))
        throw BadInput("crystal: phi must be in (0, 2.5)");
    const Real pi = Real(3.141592653589793238462643383279502884L);
    const Real phiX = pi / (Real(2) * std::sqrt(Real(3)));
    const Real a = std::sqrt(phiX / Real(spec.phi));
    const Real h = a * std::sqrt(Real(3)) / Real(2);
    Packing<Real> p;
    const int n = spec.nx * spec.ny;
    p.box = {Real(spec.nx) * a, Real(spec.ny) * h, Real(0)};
    p.positions.resize(2 * n);
    for (int row = 0; row < spec.ny; ++row)
        for (int col = 0; col < spec.nx; ++col) {
            const int i = row * spec.nx + col;
            // Offset by a quarter spacing so no disk sits on a cell boundary.
            p.positions[2 * i] = (Real(col) + Real(row % 2) / Real(2) + Real(0.25)) * a;
            p.positions[2 * i + 1] = (Real(row) + Real(0.25)) * h;
        }
    p.delta = drawDeltas<Real>(n, spec.seed);
    p.eta = 0;
    p.meanDiameter = 1;
    p.alpha = Real(spec.alpha);
    p.seed = spec.seed;
    p.validate();
    return p;
}

template Packing<double> hexagonalCrystal(const CrystalSpec&);
template Packing<long double> hexagonalCrystal(const CrystalSpec&);
template Vector<double> drawDeltas(int, std::uint64_t);
template Vector<long double> drawDeltas(int, std::uint64_t);

} // namespace jamscope
