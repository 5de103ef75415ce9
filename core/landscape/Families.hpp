#pragma once
// The geometric families of a landscape (landscape/LandscapeAnalysis.hpp): the network table, the
// labelling of connected regions of equal network, and each family's neighbours.
#include "landscape/LandscapeAnalysis.hpp"

namespace jamscope {

/// Fills networks, cellNetwork, cellFamily and families (without neighbours). Families are
/// numbered in the order of their first cell (columns in order, rows upwards).
template <class Real>
void labelFamilies(const Landscape<Real>& landscape, LandscapeAnalysis& analysis);

/// Fills each family's neighbours from analysis.boundaries.
void collectNeighbors(LandscapeAnalysis& analysis);

} // namespace jamscope
