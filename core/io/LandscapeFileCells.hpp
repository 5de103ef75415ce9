#pragma once
// Internal to the landscape file (io/LandscapeFile.hpp): the cells section, /landscape/cells (every
// cell's fields and minimized state, [C][R]) and /landscape/networks (the contact networks the
// cells and the located changes refer to). Include only from .cpp files.
#include "io/LandscapeFileTables.hpp"
#include "landscape/LandscapeAnalysis.hpp"

namespace jamscope::landscapefile {

template <class Real>
void writeCells(hid_t root, const Landscape<Real>& ls, const LandscapeAnalysis& a);
void writeNetworks(hid_t root, const LandscapeAnalysis& a);

/// One shared copy of each network read, for the cells and events that refer to it.
std::vector<NetworkPtr> sharedNetworks(const LandscapeAnalysis& a);
/// The networks of N = n disks into a.networks and a.lookup.
void readNetworks(const Source& s, LandscapeAnalysis& a, int n);
/// The cells of the finished columns (the columns and networks read).
template <class Real>
void readCells(const Source& s, Landscape<Real>& ls, LandscapeAnalysis& a);

} // namespace jamscope::landscapefile
