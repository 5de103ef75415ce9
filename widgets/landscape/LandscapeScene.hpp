#pragma once
// What the landscape picture draws of one map, built once: the regions and the boundary lines
// (widgets/landscape/LandscapeGeometry.hpp) and the contours of Sigma at one spacing
// (widgets/landscape/LandscapeContours.hpp). Immutable, so that the landscape's own thread can
// build it for each snapshot of a landscape being computed (app/gui/LandscapeJob.hpp) and the GUI
// thread only draws it.
#include "LandscapeContours.hpp"
#include "LandscapeGeometry.hpp"
#include <memory>

namespace jamscope {

struct LandscapeScene {
    LandscapeMapPtr map;
    LandscapeRegions regions;
    std::vector<BoundaryPolyline> lines;
    StressContours contours;
};

using LandscapeScenePtr = std::shared_ptr<const LandscapeScene>;

/// The scene of a map, with contours every `spacing` (0: defaultContourSpacing of the map).
LandscapeScenePtr buildLandscapeScene(LandscapeMapPtr map, double spacing);

/// The contour spacing a request resolves to on a map: itself if > 0, else the default.
double resolvedSpacing(const LandscapeMap& map, double spacing);

} // namespace jamscope
