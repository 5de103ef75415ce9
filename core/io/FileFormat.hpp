#pragma once
// Every file format Jamscope reads or writes, known by the file name's extension (matched
// case-insensitively). docs/formats.md has the exact layouts.
//
//   .h5 .h5md .hdf5    H5MD: a packing or a trajectory (native; read and written)
//   .xyz .extxyz       extended XYZ: one packing, or a trajectory as one frame per state
//   .data .lmp         LAMMPS data file (read and written)
//   .dump .lammpstrj   LAMMPS text dump (read only)
//   .vtp               VTK XML PolyData of one state, for ParaView (written only)
//   .pvd               ParaView collection of a trajectory's .vtp files (written only)
//   .csv               per-step observables or events of a trajectory (written only)
//   .json              events (written only)
#include <cstddef>
#include <string>

namespace jamscope {

enum class FileFormat { H5md, ExtendedXyz, LammpsData, LammpsDump, Vtp, Pvd, Csv, Json };

/// The format for path; BadInput listing every known extension if there is none.
FileFormat fileFormatOf(const std::string& path);

/// "H5MD", "extended XYZ", "LAMMPS data", ...
std::string formatName(FileFormat f);
/// The extensions of f, e.g. ".h5, .h5md, .hdf5".
std::string extensionsOf(FileFormat f);

/// Whether Jamscope reads a packing from (writes a packing to) a file of this format.
bool readsPacking(FileFormat f);
bool writesPacking(FileFormat f);

/// The index of frame `frame` among `count` frames of the file at path, negative counting from
/// the end (-1 is the last). BadInput giving the valid range if there is no such frame.
std::size_t frameIndex(const std::string& path, long frame, std::size_t count);

} // namespace jamscope
