#pragma once
// The LAMMPS-style benchmark start of issue 10 (docs/benchmarks.md): a bidisperse 50:50 packing,
// diameter ratio 1.4 (sigma = 1 -/+ eta/2 with eta = 1/3), at phi = 0.86, disks placed uniformly
// at random (fixed seed, no library distribution).
#include "packing/Packing.hpp"
#include <cmath>
#include <random>

namespace jamscope::fixtures {

template <class Real>
Packing<Real> randomBidisperse(int n, std::uint64_t seed) {
    Packing<Real> p;
    p.eta = Real(1) / Real(3);
    p.delta.resize(n);
    for (int i = 0; i < n; ++i)
        p.delta[i] = i < n / 2 ? Real(-0.5) : Real(0.5);
    p.box.Lx = p.box.Ly = std::sqrt(p.diskArea() / Real(0.86));
    std::mt19937_64 rng(seed);
    p.positions.resize(2 * n);
    for (int k = 0; k < 2 * n; ++k)
        p.positions[k] = Real((rng() >> 11) * 0x1.0p-53) * p.box.Lx;
    return p;
}

} // namespace jamscope::fixtures
