#pragma once
// The paper's example systems, shipped as data in resources/presets: one NAME.preset text file per
// preset (key = value lines, '#' comments) naming a packing file beside it and the protocol to run
// on it. Used by `jamscope-cli strain --preset NAME` and by the app's preset menu.
//
// Keys: title, figure (the paper's \label{fgr:...}), packing, protocol, ensemble, pressure, to,
// step, description (may repeat; lines are joined).
#include "protocols/Protocol.hpp"
#include <string>
#include <vector>

namespace jamscope {

struct Preset {
    std::string name, title, figure, description;
    std::string packingPath; ///< absolute, resolved against the preset folder
    Protocol protocol = Protocol::Shear;
    Ensemble ensemble = Ensemble::FixedPhi;
    double pressure = 0;
    double to = 0;
    double step = 1e-4;
};

/// The folder of the shipped presets: $JAMSCOPE_RESOURCES/presets if set, else the source tree's.
std::string presetFolder();
/// Every preset in the folder, sorted by name.
std::vector<std::string> presetNames(const std::string& folder = presetFolder());
/// Reads NAME.preset; BadInput naming the file and line for anything malformed or missing, and
/// listing the available presets for an unknown name.
Preset loadPreset(const std::string& name, const std::string& folder = presetFolder());

} // namespace jamscope
