#pragma once
// Internal to the landscape file (io/LandscapeFile.hpp): the families section,
// /landscape/families (each family's network, counts, z, area, extent, pressure range and
// neighbours). Include only from .cpp files.
#include "io/LandscapeFileTables.hpp"
#include "landscape/LandscapeAnalysis.hpp"

namespace jamscope::landscapefile {

void writeFamilies(hid_t root, const LandscapeAnalysis& a);
/// The families (the networks and cells read: the cells' families are checked here).
void readFamilies(const Source& s, LandscapeAnalysis& a);

} // namespace jamscope::landscapefile
