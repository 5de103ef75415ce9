#pragma once
// The colouring of the disks by a per-disk quantity of the frame: size (diameter), pressure (each
// disk's share of the virial) or contact number, and the colour scale that a colour bar shows.
// Rattlers are grey in every colouring; the range (or the categories) is taken over the
// non-rattlers, or over all disks if every one rattles.
#include "SceneStyle.hpp"
#include "session/Frame.hpp"
#include <optional>
#include <string>
#include <vector>

namespace jamscope {

enum class DiskColoring { Uniform, Size, Pressure, ContactNumber };

/// "uniform", "size", "pressure", "contacts" (the CLI's --color values).
std::string coloringName(DiskColoring c);
/// The colouring of a name coloringName gives; nullopt for any other.
std::optional<DiskColoring> parseColoring(const std::string& name);

namespace scene {

enum class ColorMap { Viridis, YellowOrangeRed };

/// What a colour bar shows: nothing (uniform colouring), a continuous map over [lo, hi], or one
/// colour per contact number.
struct ColorScale {
    enum class Kind { None, Continuous, Categories };
    Kind kind = Kind::None;
    std::string name; ///< "diameter", "pressure" or "contacts"
    ColorMap map = ColorMap::Viridis;
    double lo = 0, hi = 0;
    /// Every disk coloured has one value, (lo + hi) / 2: the range is padded around it and the
    /// bar says the value instead of ticks.
    bool uniform = false;
    std::vector<int> categories; ///< the contact numbers, increasing (Categories)

    bool shown() const { return kind != Kind::None; }
    /// The map at t in [0, 1] (clamped).
    Rgb at(double t) const;
    /// The colour of categories[k].
    Rgb category(std::size_t k) const;
    /// The bar's heading: the name, and for a uniform field its value and "(uniform)", one per
    /// line.
    std::string heading() const;
    bool operator==(const ColorScale& o) const;
    bool operator!=(const ColorScale& o) const { return !(*this == o); }
};

/// The fill of every disk of the frame (fills is resized to its N) and the scale it follows.
ColorScale colorDisks(const Frame& frame, DiskColoring coloring, std::vector<Rgb>& fills);

} // namespace scene
} // namespace jamscope
