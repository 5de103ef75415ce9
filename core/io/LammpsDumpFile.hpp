#pragma once
// Packings from LAMMPS text dump files (https://docs.lammps.org/dump.html: dump atom or dump
// custom), one frame per snapshot:
//
//   ITEM: TIMESTEP                      (ITEM: UNITS and ITEM: TIME may come first)
//   0
//   ITEM: NUMBER OF ATOMS
//   N
//   ITEM: BOX BOUNDS xy xz yz pp pp pp  (or "ITEM: BOX BOUNDS pp pp pp" without tilt)
//   xlo_bound xhi_bound xy              (two numbers per line without tilt)
//   ylo_bound yhi_bound xz
//   zlo_bound zhi_bound yz
//   ITEM: ATOMS id type x y z diameter  (any columns, in any order)
//   ...                                 (N lines)
//
// The box is recovered from the bounds as LAMMPS defines them (xlo = xlo_bound - min(0, xy, xz,
// xy + xz), ...); x and y must be periodic (pp). Positions come from xu yu (unwrapped), else x y
// with the image flags ix iy when present, else the scaled xsu ysu or xs ys; z (or zu, zs, zsu)
// must be 0 when present. Sizes from a diameter or radius column, else per atom type from
// LammpsOptions. Disks are ordered by id (by line without an id column). io/LammpsFile.hpp has the
// remaining conventions; a dump carries no Jamscope keys.
#include "io/LammpsFile.hpp"
#include "packing/Packing.hpp"
#include <cstddef>
#include <optional>
#include <string>

namespace jamscope {

/// The number of snapshots in the file. BadInput naming the line if the file is malformed.
std::size_t lammpsDumpFrameCount(const std::string& path);

/// Snapshot `frame` (negative counting from the end: -1 is the last) as a packing. BadInput
/// naming the file, the line and the problem, or the valid range of frames.
template <class Real>
Packing<Real> readLammpsDump(const std::string& path, long frame = -1,
                             const LammpsOptions& options = {});

/// For fuzzing: snapshot `frame` of bytes (a whole file), or nothing if they are not a dump.
/// Never throws; allocates in proportion to bytes.size().
std::optional<Packing<double>> tryReadLammpsDump(const std::string& bytes, long frame = -1,
                                                 const LammpsOptions& options = {});

} // namespace jamscope
