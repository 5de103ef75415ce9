#include "landscape/LandscapeAnalysis.hpp"
#include "landscape/Boundaries.hpp"
#include "landscape/BoundaryLines.hpp"
#include "landscape/Families.hpp"

namespace jamscope {

template <class Real>
LandscapeAnalysis analyzeLandscape(const Landscape<Real>& landscape) {
    LandscapeAnalysis a;
    labelFamilies(landscape, a);
    findBoundaries(landscape, a);
    collectNeighbors(a);
    traceLines(landscape, a);
    findMerges(landscape, a);
    return a;
}

template LandscapeAnalysis analyzeLandscape(const Landscape<double>&);
template LandscapeAnalysis analyzeLandscape(const Landscape<long double>&);

} // namespace jamscope
