#pragma once
// The order of the VTK view's flat layers: each is drawn at a depth z, the camera looks down -z,
// so a larger z is on top. The same order as the raster drawer's (render/ScenePainter.cpp).
namespace jamscope::vtkview::depth {

constexpr double disks = 0;
constexpr double cell = 0.2;
constexpr double rattlerContacts = 0.25;
constexpr double contacts = 0.3;
constexpr double overlayDisks = 0.4;
constexpr double overlayContacts = 0.45;
constexpr double added = 0.5;
constexpr double removed = 0.52;
constexpr double arrows = 0.6;
constexpr double highlight = 0.7;
constexpr double images = -5; ///< added to a layer's depth for its periodic images
constexpr double camera = 50; ///< the camera's distance

} // namespace jamscope::vtkview::depth
