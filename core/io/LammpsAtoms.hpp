#pragma once
// Internal to the LAMMPS readers: the atoms of one configuration as read, and the packing they
// make (io/LammpsFile.hpp has the conventions). Include only from their .cpp files.
#include "io/LammpsFile.hpp"
#include "io/TextFile.hpp"
#include "packing/Packing.hpp"
#include <cstdint>
#include <optional>
#include <vector>

namespace jamscope::lammps {

template <class Real>
struct Atoms {
    std::vector<long long> id;
    std::vector<int> type;
    std::vector<std::size_t> line; ///< of each atom, for messages
    std::vector<Real> x, y, z;     ///< unwrapped
    std::vector<Real> diameter;    ///< empty when the file gives none
};

template <class Real>
struct Cell {
    Real xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0, xy = 0, xz = 0, yz = 0;
};

/// What a Jamscope-written file adds: the parameters and every disk's delta.
template <class Real>
struct Native {
    Real alpha = 2, eta = 0, meanDiameter = 1, gamma = 0;
    std::uint64_t seed = 0;
    std::vector<Real> delta; ///< by atom, in file order
};

/// The packing of atoms in cell: checked (2D, sizes given once, unique IDs), ordered by atom ID.
/// native, if given, supplies eta, <sigma>, delta, alpha, seed and the exact gamma.
template <class Real>
Packing<Real> packingOf(const text::Lines& t, const Cell<Real>& cell, const Atoms<Real>& atoms,
                        const LammpsOptions& options, const std::optional<Native<Real>>& native);

} // namespace jamscope::lammps
