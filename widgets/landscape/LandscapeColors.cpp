#include "LandscapeColors.hpp"
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace jamscope {

namespace {

/// The k-th colour of a band of hues [lo, hi] degrees (wrapping past 360): the golden ratio
/// spreads successive networks over the band, and four lightness levels keep neighbours in the
/// band apart when there are many.
QColor bandColor(int k, double lo, double hi) {
    const double golden = 0.6180339887498949;
    const double t = std::fmod(0.5 + k * golden, 1.0);
    const double hue = std::fmod(lo + t * (hi - lo) + 360.0, 360.0);
    static const std::array<double, 4> lightness = {0.55, 0.74, 0.38, 0.64};
    static const std::array<double, 4> saturation = {0.75, 0.85, 0.65, 0.95};
    const int level = k % 4;
    return QColor::fromHslF(float(hue / 360.0), float(saturation[level]), float(lightness[level]));
}

} // namespace

QColor isostaticColor(int k) {
    return bandColor(k, -25, 30);
}

QColor hyperstaticColor(int k) {
    return bandColor(k, 85, 145);
}

QColor hypostaticColor(int k) {
    return bandColor(k, 200, 250);
}

QColor coordinationColor(double t) {
    // ColorBrewer's RdYlBu, reversed: blue for low z, red for high z.
    static const std::array<QColor, 6> stops = {QColor(49, 54, 149),   QColor(69, 117, 180),
                                                QColor(171, 217, 233), QColor(254, 224, 144),
                                                QColor(244, 109, 67),  QColor(165, 0, 38)};
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    const double x = t * (stops.size() - 1);
    const int i = std::min(static_cast<int>(x), static_cast<int>(stops.size()) - 2);
    const double f = x - i;
    auto mix = [&](int a, int b) { return static_cast<int>(std::lround(a + f * (b - a))); };
    return QColor(mix(stops[i].red(), stops[i + 1].red()),
                  mix(stops[i].green(), stops[i + 1].green()),
                  mix(stops[i].blue(), stops[i + 1].blue()));
}

LandscapePalette landscapePalette(const LandscapeMap& map, LandscapeColoring coloring) {
    LandscapePalette p;
    const auto& families = map.analysis.families;
    p.family.resize(families.size());
    if (coloring == LandscapeColoring::Coordination) {
        p.zMin = p.zMax = families.empty() ? 0 : families[0].z;
        for (const Family& f : families) {
            p.zMin = std::min(p.zMin, f.z);
            p.zMax = std::max(p.zMax, f.z);
        }
        const double span = p.zMax - p.zMin;
        for (std::size_t i = 0; i < families.size(); ++i)
            p.family[i] = coordinationColor(span > 0 ? (families[i].z - p.zMin) / span : 0.5);
        return p;
    }
    // Each network's colour in its band, in the order the families first show it.
    std::map<int, QColor> byNetwork;
    int isostatic = 0, hyperstatic = 0, other = 0;
    for (std::size_t i = 0; i < families.size(); ++i) {
        const Family& f = families[i];
        auto it = byNetwork.find(f.network);
        if (it == byNetwork.end()) {
            const QColor c = f.excess() == 0  ? isostaticColor(isostatic++)
                             : f.excess() > 0 ? hyperstaticColor(hyperstatic++)
                                              : hypostaticColor(other++);
            it = byNetwork.emplace(f.network, c).first;
        }
        p.family[i] = it->second;
    }
    return p;
}

QColor unjammedColor() {
    return Qt::white;
}

QColor notComputedColor() {
    return QColor(215, 215, 215);
}

QColor pointLineColor() {
    return Qt::black;
}

QColor jumpLineColor() {
    return QColor(215, 0, 0);
}

QColor jammingLineColor() {
    return QColor(90, 90, 90);
}

QColor contourColor() {
    return QColor(40, 40, 40, 150);
}

} // namespace jamscope
