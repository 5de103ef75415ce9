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
// alpha defaults to 2, mean_diameter to 1, seed to 0, precision to double. readExtendedXyz reads
// the first frame; readExtendedXyzFrame any frame of a multi-frame file (frame blocks one after
// the other, as io/ExtendedXyzTrajectory.hpp writes them).
#include "Real.hpp"
#include "packing/Packing.hpp"
#include <cstddef>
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

/// The number of frames of a (multi-frame) file. BadInput naming the line if a frame's N does
/// not fit in the lines that follow it.
std::size_t extendedXyzFrameCount(const std::string& path);

/// Frame `frame` of a (multi-frame) file, negative counting from the end (-1 is the last). BadInput
/// giving the valid range if there is no such frame, or naming the line and the problem.
template <class Real>
Packing<Real> readExtendedXyzFrame(const std::string& path, long frame);

/// One frame block as writeExtendedXyz writes it, with extraKeys (key=value pairs) at the end of
/// its comment line. BadInput if p is not valid.
template <class Real>
std::string extendedXyzFrameText(const Packing<Real>& p, const std::string& extraKeys);

} // namespace jamscope
