#pragma once
// Internal to the landscape file (io/LandscapeFile.hpp): the lines section, where the families
// meet: /landscape/boundaries (every boundary edge of the grid with its type and where it is
// crossed), /landscape/lines (the chains of edges) and /landscape/merges (the tips of hyperstatic
// wedges between two point lines). Include only from .cpp files.
#include "io/LandscapeFileTables.hpp"
#include "landscape/LandscapeAnalysis.hpp"

namespace jamscope::landscapefile {

void writeBoundaries(hid_t root, const LandscapeAnalysis& a);
void writeLines(hid_t root, const LandscapeAnalysis& a);
void writeMerges(hid_t root, const LandscapeAnalysis& a);

/// Each of these after the families (their family indices are checked against them).
void readBoundaries(const Source& s, LandscapeAnalysis& a);
void readLines(const Source& s, LandscapeAnalysis& a);
void readMerges(const Source& s, LandscapeAnalysis& a);

} // namespace jamscope::landscapefile
