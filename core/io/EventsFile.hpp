#pragma once
// Contact-change events as JSON: a list of objects, one per change, with the keys other tools rely
// on (the strain command's --events): strain, bracket [low, high], type ("point" or "jump"),
// jamming ("none", or "onset" / "unjamming" for a change from / to an unjammed state),
// added and removed as disk-index pairs [i, j] (with the image offsets [n1, n2] of each in
// added_images and removed_images), dU (the change of U, or of H at fixed pressure), dG,
// displacement_excess, and step (the trajectory step after which it happened).
#include "protocols/ContactChange.hpp"
#include <string>
#include <vector>

namespace jamscope {

std::string eventsJson(const std::vector<ContactChange>& events);
/// Written atomically (temporary file, then rename).
void writeEvents(const std::string& path, const std::vector<ContactChange>& events);

} // namespace jamscope
