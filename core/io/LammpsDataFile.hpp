#pragma once
// A packing as a LAMMPS data file (https://docs.lammps.org/read_data.html), which LAMMPS reads
// with `dimension 2`, `atom_style hybrid sphere bond` and `read_data`, and OVITO opens with its
// contact network as bonds:
//
//   LAMMPS data file written by Jamscope (atom_style hybrid sphere bond; docs/formats.md)
//   # jamscope alpha=A           (one Jamscope key per comment line: alpha, eta, mean_diameter,
//   ...                           gamma, seed, precision; LAMMPS and OVITO skip them)
//   N atoms
//   1 atom types
//   M bonds
//   2 bond types
//   0 Lx xlo xhi
//   0 Ly ylo yhi
//   -0.5 0.5 zlo zhi
//   gLx 0 0 xy xz yz             (gLx = gamma Lx: the shear as the triclinic tilt)
//
//   Atoms # hybrid sphere bond
//
//   ID 1 x y 0 diameter 1 0 # delta=D     (ID = disk + 1; density 1, molecule 0)
//
//   Bonds
//
//   K T I J                      (one per contact, I and J atom IDs; type T = 1 between
//                                 non-rattlers, 2 for a contact of a rattler)
//
// Positions are the packing's own, not wrapped (LAMMPS wraps them as it reads). A pair touching
// through two periodic images gives two bonds; LAMMPS draws each bond by the nearest image, so in
// a box less than two diameters wide a bond can show another image than the contact's.
// LAMMPS 2021/2022 refuses a tilt beyond half the box (|gamma| > 1/2) unless the input script
// says `box tilt large` first.
//
// What the file cannot carry for LAMMPS (delta_i, eta, <sigma>, alpha, the seed and the exact
// gamma) is in the `# jamscope` comments and in each atom line's `# delta=` comment, which the
// reader here understands: a file written here reads back identical, bit for bit. Files from
// other tools (LAMMPS's write_data, OVITO) follow io/LammpsFile.hpp: atom styles atomic, sphere,
// bond, molecular, angle, charge, full and hybrid of these, named in the Atoms line's comment
// ("Atoms # sphere"; without it only 5 columns, atomic, are understood) or in LammpsOptions
// (LAMMPS's write_data writes "Atoms # hybrid" alone), with or without image flags; sizes from
// the diameter column, or per atom type from LammpsOptions.
#include "Real.hpp"
#include "io/LammpsFile.hpp"
#include "packing/Packing.hpp"
#include <optional>
#include <string>

namespace jamscope {

/// The file's text: the contacts of p (as it is) become the bonds. BadInput if p is not valid.
template <class Real>
std::string lammpsDataText(const Packing<Real>& p);

/// Writes lammpsDataText(p) atomically. IoError if the file cannot be written.
template <class Real>
void writeLammpsData(const std::string& path, const Packing<Real>& p);

/// The precision the file was written in (its `# jamscope precision=` key; double without one).
Precision lammpsDataPrecision(const std::string& path);

/// Reads and validates a packing. BadInput naming the file, the line and the problem.
template <class Real>
Packing<Real> readLammpsData(const std::string& path, const LammpsOptions& options = {});

/// For fuzzing: the packing in bytes (a whole file), or nothing if they are not one. Never
/// throws; allocates in proportion to bytes.size().
std::optional<Packing<double>> tryReadLammpsData(const std::string& bytes,
                                                 const LammpsOptions& options = {});

} // namespace jamscope
