#pragma once
// A packing as extended XYZ (https://github.com/libAtoms/extxyz), which OVITO and ASE read:
//
//   N
//   Lattice="Lx 0 0 gLx Ly 0 0 0 1" Properties=species:S:1:pos:R:3:radius:R:1:delta:R:1
//     pbc="T T F" gamma=... alpha=... eta=... mean_diameter=... seed=... precision=double|long
//   X x y 0 radius delta          (one line per disk)
//
// with gLx = gamma Lx: the Lattice lists the cell vectors a1, a2 and a3 = (0, 0, 1). The species
// is X because ASE accepts only chemical symbols there (X is its dummy atom) and fails on any other
// name such as A; OVITO takes any name. gLx is a
// rounded product, so the exact gamma is kept in its own key; a file whose Lattice no longer
// matches that key (another tool changed the cell) takes gamma = gLx / Lx from the Lattice.
// Numbers are written with 17 (double) or 21 (long double) significant digits and read back
// exactly, independently of the C locale.
//
// Files from other tools are accepted: properties in any order, a "diameter" instead of a
// "radius" column, extra columns and keys (ignored). Without a delta column or an eta key the
// file's diameters are kept: eta = 1, mean_diameter = mean sigma_i, delta_i = sigma_i / mean - 1.
// alpha defaults to 2, mean_diameter to 1, seed to 0, precision to double. Only the first frame
// is read.
#include "packing/Packing.hpp"
#include "Real.hpp"
#include <string>

namespace jamscope {

/// Writes p atomically. Throws BadInput if p is not valid, IoError if the file cannot be written.
template <class Real>
void writeExtendedXyz(const std::string& path, const Packing<Real>& p);

/// The precision the file was written in (its precision key; double if absent).
Precision extendedXyzPrecision(const std::string& path);

/// Reads and validates a packing. Throws BadInput naming the file, the line and the problem.
template <class Real>
Packing<Real> readExtendedXyz(const std::string& path);

} // namespace jamscope
