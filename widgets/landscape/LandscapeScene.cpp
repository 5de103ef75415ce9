#include "LandscapeScene.hpp"

namespace jamscope {

double resolvedSpacing(const LandscapeMap& map, double spacing) {
    return spacing > 0 ? spacing : defaultContourSpacing(map);
}

LandscapeScenePtr buildLandscapeScene(LandscapeMapPtr map, double spacing) {
    auto scene = std::make_shared<LandscapeScene>();
    if (map) {
        scene->regions = landscapeRegions(*map);
        scene->lines = boundaryPolylines(*map);
        scene->contours = stressContours(*map, resolvedSpacing(*map, spacing));
    }
    scene->map = std::move(map);
    return scene;
}

} // namespace jamscope
