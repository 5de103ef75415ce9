#pragma once
// What `jamscope-cli landscape --families FILE` prints: the landscape's families with their
// networks and neighbours (and the type of each shared boundary), its lines of changes and its
// merge points, as text or as one JSON object.
#include "landscape/LandscapeAnalysis.hpp"
#include <string>

namespace jamscope::cli {

/// The header facts of a landscape file for the report.
struct LandscapeSummary {
    std::string path;
    LandscapeSpec spec;
    int finishedColumns = 0;
    int events = 0, pointEvents = 0, jumpEvents = 0;
    long unjammedCells = 0;
};

std::string familiesText(const LandscapeSummary& s, const LandscapeAnalysis& a);
std::string familiesJson(const LandscapeSummary& s, const LandscapeAnalysis& a);

/// "point", "jump" or "point and jump" for a boundary with these edge counts.
std::string boundaryKind(int pointEdges, int jumpEdges);

} // namespace jamscope::cli
