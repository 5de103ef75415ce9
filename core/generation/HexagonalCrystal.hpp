#pragma once
// The defect-free hexagonal crystal of the paper's Sec. III F: nx x ny monodisperse disks (ny even)
// in a box of aspect Ly/Lx = (ny/nx) sqrt(3)/2, lattice spacing a = sqrt(phi_x/phi) <sigma> with
// phi_x = pi/(2 sqrt 3). eta = 0, and delta_i drawn from U[-1/2, 1/2] (shifted to sum zero) with
// the seed, so that polydispersity strain can grow eta from 0.
#include "packing/Packing.hpp"

namespace jamscope {

struct CrystalSpec {
    int nx = 4;
    int ny = 4;
    double phi = 0.92;
    double alpha = 2;
    std::uint64_t seed = 1;
};

template <class Real>
Packing<Real> hexagonalCrystal(const CrystalSpec& spec);

/// delta_i from U[-1/2, 1/2] with the given seed, shifted so that sum delta_i = 0 (DESIGN.md 1).
template <class Real>
Vector<Real> drawDeltas(int n, std::uint64_t seed);

} // namespace jamscope
