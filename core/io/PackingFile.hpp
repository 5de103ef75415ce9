#pragma once
// One entry point for packing files, choosing the format by the file name's extension
// (io/FileFormat.hpp, matched case-insensitively):
//   read and written   .h5 .h5md .hdf5 (H5MD packing, or a frame of an H5MD trajectory),
//                      .xyz .extxyz (extended XYZ, any frame of a multi-frame file),
//                      .data .lmp (LAMMPS data file)
//   read only          .dump .lammpstrj (LAMMPS text dump, any snapshot)
//   written only       .vtp (VTK XML PolyData for ParaView: the state as it is, with its contacts)
#include "Real.hpp"
#include "io/FileFormat.hpp"
#include "io/LammpsFile.hpp"
#include "packing/Packing.hpp"
#include <string>

namespace jamscope {

using PackingFormat = FileFormat;

/// The format for path; BadInput if the extension is unknown or its format holds no packing
/// (.pvd, .csv, .json).
PackingFormat packingFormatOf(const std::string& path);

/// The precision the file's values are stored in (LAMMPS dumps: double).
Precision packingFilePrecision(const std::string& path);

struct PackingReadOptions {
    /// For files of several states (trajectories, multi-frame XYZ, dumps): which one, negative
    /// counting from the end. Files of one state have only frame 0 (= -1).
    long frame = -1;
    /// Sizes by atom type, for LAMMPS files without per-atom sizes.
    LammpsOptions lammps;
};

/// Reads and validates a packing: the last state of a file of several unless options say
/// otherwise. BadInput naming the file and the problem (a format Jamscope only writes included).
template <class Real>
Packing<Real> readPacking(const std::string& path, const PackingReadOptions& options = {});

/// Writes p atomically in the format of path's extension; BadInput for a format Jamscope does not
/// write packings in (.dump: LAMMPS dumps are read, data files written).
template <class Real>
void writePacking(const std::string& path, const Packing<Real>& p);

} // namespace jamscope
