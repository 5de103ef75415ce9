#pragma once
// One entry point for packing files, choosing the format by the file name's extension:
// .h5, .h5md, .hdf5 -> H5MD (io/H5mdFile.hpp); .xyz, .extxyz -> extended XYZ
// (io/ExtendedXyzFile.hpp). Extensions are matched case-insensitively.
#include "packing/Packing.hpp"
#include "Real.hpp"
#include <string>

namespace jamscope {

enum class PackingFormat { H5md, ExtendedXyz };

/// The format for path; BadInput listing the valid extensions if there is none.
PackingFormat packingFormatOf(const std::string& path);

/// The precision the file's values are stored in.
Precision packingFilePrecision(const std::string& path);

template <class Real>
Packing<Real> readPacking(const std::string& path);

template <class Real>
void writePacking(const std::string& path, const Packing<Real>& p);

} // namespace jamscope
