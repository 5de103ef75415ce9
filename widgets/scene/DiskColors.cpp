#include "DiskColors.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace jamscope {

std::string coloringName(DiskColoring c) {
    switch (c) {
    case DiskColoring::Uniform:
        return "uniform";
    case DiskColoring::Size:
        return "size";
    case DiskColoring::Pressure:
        return "pressure";
    case DiskColoring::ContactNumber:
        return "contacts";
    }
    return "uniform";
}

std::optional<DiskColoring> parseColoring(const std::string& name) {
    for (const DiskColoring c : {DiskColoring::Uniform, DiskColoring::Size, DiskColoring::Pressure,
                                 DiskColoring::ContactNumber})
        if (coloringName(c) == name)
            return c;
    return std::nullopt;
}

namespace scene {

Rgb ColorScale::at(double t) const {
    return map == ColorMap::Viridis ? packing::viridis(t) : packing::yellowOrangeRed(t);
}

Rgb ColorScale::category(std::size_t k) const {
    const double m = double(categories.size());
    return packing::viridis(m > 1 ? double(k) / (m - 1) : 0.5);
}

std::string ColorScale::heading() const {
    if (!uniform || kind != Kind::Continuous)
        return name;
    char value[32];
    std::snprintf(value, sizeof value, "%.6g", (lo + hi) / 2);
    return name + "\n" + value + "\n(uniform)";
}

bool ColorScale::operator==(const ColorScale& o) const {
    return kind == o.kind && name == o.name && map == o.map && lo == o.lo && hi == o.hi &&
           uniform == o.uniform && categories == o.categories;
}

namespace {

double valueOf(const Frame& f, DiskColoring coloring, int i) {
    switch (coloring) {
    case DiskColoring::Size:
        return f.diameter[i];
    case DiskColoring::Pressure:
        return i < int(f.diskPressure.size()) ? f.diskPressure[i] : 0.0;
    case DiskColoring::ContactNumber:
        return i < int(f.contactNumber.size()) ? f.contactNumber[i] : 0;
    case DiskColoring::Uniform:
        break;
    }
    return 0;
}

bool isRattler(const Frame& f, int i) {
    return i < int(f.rattler.size()) && f.rattler[i];
}

/// The range (or the categories) of the values over the non-rattlers, or over all if all rattle.
ColorScale scaleOf(const Frame& f, DiskColoring coloring) {
    ColorScale s;
    if (coloring == DiskColoring::Uniform)
        return s;
    const int n = f.size();
    bool anyMobile = false;
    for (int i = 0; i < n && !anyMobile; ++i)
        anyMobile = !isRattler(f, i);
    s.kind = coloring == DiskColoring::ContactNumber ? ColorScale::Kind::Categories
                                                     : ColorScale::Kind::Continuous;
    s.name = coloring == DiskColoring::Size       ? "diameter"
             : coloring == DiskColoring::Pressure ? "pressure"
                                                  : "contacts";
    s.map = coloring == DiskColoring::Pressure ? ColorMap::YellowOrangeRed : ColorMap::Viridis;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < n; ++i) {
        if (anyMobile && isRattler(f, i))
            continue;
        const double v = valueOf(f, coloring, i);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        if (coloring == DiskColoring::ContactNumber)
            s.categories.push_back(static_cast<int>(v));
    }
    std::sort(s.categories.begin(), s.categories.end());
    s.categories.erase(std::unique(s.categories.begin(), s.categories.end()), s.categories.end());
    s.uniform = !(hi > lo);
    if (s.uniform) { // one value: a small range around it
        const double pad = std::max(std::abs(lo) * 1e-3, 1e-12);
        lo -= pad;
        hi += pad;
    }
    s.lo = lo;
    s.hi = hi;
    return s;
}

} // namespace

ColorScale colorDisks(const Frame& f, DiskColoring coloring, std::vector<Rgb>& fills) {
    if (coloring == DiskColoring::Pressure && f.diskPressure.size() != f.x.size()) {
        // A frame made while the disks were not coloured by pressure (a past one on the
        // timeline): its pressures from its contact forces.
        Frame withPressure = f;
        withPressure.diskPressure = diskPressures(f);
        return colorDisks(withPressure, coloring, fills);
    }
    const ColorScale s = scaleOf(f, coloring);
    const int n = f.size();
    fills.resize(n);
    for (int i = 0; i < n; ++i) {
        if (isRattler(f, i)) {
            fills[i] = kRattler;
            continue;
        }
        const double v = valueOf(f, coloring, i);
        switch (coloring) {
        case DiskColoring::Uniform:
            fills[i] = kDisk;
            break;
        case DiskColoring::Size:
        case DiskColoring::Pressure:
            fills[i] = s.at((v - s.lo) / (s.hi - s.lo));
            break;
        case DiskColoring::ContactNumber: {
            const auto it =
                std::lower_bound(s.categories.begin(), s.categories.end(), static_cast<int>(v));
            fills[i] = s.category(static_cast<std::size_t>(it - s.categories.begin()));
            break;
        }
        }
    }
    return s;
}

} // namespace scene
} // namespace jamscope
