#pragma once
// What a point of the world hits in a scene (no VTK picker): the same circles and segments the
// drawers draw, periodic images included when they are shown.
#include "PackingScene.hpp"
#include <utility>

namespace jamscope::scene {

/// The disk whose drawn circle contains the point, else -1.
int diskAt(const PackingScene& scene, double x, double y);
/// The contact (index in the frame's contacts) whose drawn segment passes within `tolerance`
/// world units (or within its half width) of the point, else -1. None when contacts are hidden.
int contactAt(const PackingScene& scene, double x, double y, double tolerance);
/// What a click picks: a contact within `tolerance` unless the point is near the centre of the
/// disk under it (within 0.3 of its radius, where all of a disk's contacts meet), else the disk
/// under it. {disk, contact}, -1 for none.
std::pair<int, int> pickAt(const PackingScene& scene, double x, double y, double tolerance);

} // namespace jamscope::scene
