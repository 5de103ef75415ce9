#pragma once
// The landscapes of the paper's figures, shipped as data in resources/landscapes: one
// NAME.landscape text file per preset (key = value lines, '#' comments) naming a packing file
// beside it and the landscape to compute from it. Used by `jamscope-cli landscape --preset NAME`.
//
// Keys: title, figure (the paper's \label{fgr:...}), packing, kind (shear | poly), strain and phi
// (A:B:D), below, description (may repeat; lines are joined).
#include "landscape/LandscapeSpec.hpp"
#include <string>
#include <vector>

namespace jamscope {

struct LandscapePreset {
    std::string name, title, figure, description;
    std::string packingPath; ///< absolute, resolved against the preset folder
    LandscapeSpec spec;      ///< kind, axes and below; the other settings at their defaults
};

/// resources/landscapes, beside the strain presets' folder (protocols/Preset.hpp), so that
/// $JAMSCOPE_RESOURCES moves both.
std::string landscapePresetFolder();
/// Every landscape preset in the folder, sorted by name.
std::vector<std::string> landscapePresetNames(const std::string& folder = landscapePresetFolder());
/// Reads NAME.landscape; BadInput naming the file and line for anything malformed or missing, and
/// listing the available presets for an unknown name.
LandscapePreset loadLandscapePreset(const std::string& name,
                                    const std::string& folder = landscapePresetFolder());

} // namespace jamscope
