#pragma once
// How a command reads its input packing: --frame K (a state of a trajectory, multi-frame XYZ or
// LAMMPS dump; negative counts from the end, default the last) and --type-diameter T:D,... (the
// sizes of a LAMMPS file's atom types, when it gives none per atom).
#include "Arguments.hpp"
#include "io/PackingFile.hpp"

namespace jamscope::cli {

/// The options' help lines, shared by every command that reads a packing.
extern const char* const inputOptionsHelp;

/// Parses both options. UsageError if --type-diameter is given for a file that is not LAMMPS.
PackingReadOptions inputOptions(Arguments& a, const std::string& input);

} // namespace jamscope::cli
