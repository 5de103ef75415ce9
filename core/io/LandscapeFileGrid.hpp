#pragma once
// Internal to the landscape file (io/LandscapeFile.hpp): the grid section, what a landscape is
// computed from: /parameters (the spec, its axes, the source's scalars and the precision),
// /particles/source (the source packing) and /landscape/columns (the chain: each column's start
// state and whether it is finished). Include only from .cpp files.
#include "io/LandscapeFileTables.hpp"
#include "landscape/Landscape.hpp"

namespace jamscope::landscapefile {

template <class Real>
void writeSource(hid_t file, const Packing<Real>& p);
template <class Real>
void writeParameters(hid_t file, const Landscape<Real>& ls);
template <class Real>
void writeColumns(hid_t root, const Landscape<Real>& ls);

/// The spec from /parameters, validated.
LandscapeSpec readSpec(const Source& s);
/// The source packing, checked against its derived copies (box edges, diameters).
template <class Real>
Packing<Real> readSource(const Source& s);
/// The column starts and the columns' status (ls.spec and ls.source read).
template <class Real>
void readColumns(const Source& s, Landscape<Real>& ls);

} // namespace jamscope::landscapefile
