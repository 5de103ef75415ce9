#pragma once
// Lines of changes and their merge points (landscape/LandscapeAnalysis.hpp).
#include "landscape/LandscapeAnalysis.hpp"

namespace jamscope {

/// Fills analysis.lines from analysis.boundaries: connected chains of edges (sharing a grid corner)
/// between the same two classes with the same type.
template <class Real>
void traceLines(const Landscape<Real>& landscape, LandscapeAnalysis& analysis);

/// Fills analysis.merges (needs the families' neighbours).
template <class Real>
void findMerges(const Landscape<Real>& landscape, LandscapeAnalysis& analysis);

} // namespace jamscope
