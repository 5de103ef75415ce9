#pragma once
// What the LAMMPS readers (io/LammpsDataFile.hpp, io/LammpsDumpFile.hpp) share: the sizes of disks
// whose file gives none, and how a LAMMPS configuration becomes a packing.
//
// A LAMMPS box is xlo..xhi x ylo..yhi with tilt xy (a restricted triclinic cell with edge vectors
// (xhi - xlo, 0) and (xy, yhi - ylo)): Jamscope's Lees-Edwards cell with Lx = xhi - xlo,
// Ly = yhi - ylo and gamma = xy / Lx. Only 2D packings are read: xz = yz = 0 and every z = 0.
// Positions are kept where the file puts them (unwrapped with the image flags when the file has
// them), disks in the order of their atom IDs. A file that carries no Jamscope keys keeps its
// diameters exactly, as extended XYZ files from other tools do: eta = 1, <sigma> = the mean
// diameter, delta_i = sigma_i / <sigma> - 1; alpha = 2.
#include <map>
#include <string>

namespace jamscope {

struct LammpsOptions {
    /// Diameters by atom type, for files without per-atom sizes (atom_style atomic, a dump
    /// without a diameter or radius column). Empty: the file must give every size.
    std::map<int, double> typeDiameters;
    /// The atom style of a data file's Atoms section, e.g. "hybrid sphere bond", for a file that
    /// does not name it completely (LAMMPS's write_data writes "Atoms # hybrid" without the
    /// sub-styles). Empty: the Atoms line's comment names it.
    std::string atomStyle;
};

/// Parses "TYPE:DIAMETER,TYPE:DIAMETER,..." (e.g. "1:1.0,2:1.4"); BadInput naming the bad item.
std::map<int, double> parseTypeDiameters(const std::string& text);

} // namespace jamscope
