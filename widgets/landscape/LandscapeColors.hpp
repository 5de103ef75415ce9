#pragma once
// The colours of a landscape's regions, as in the paper's figures: by contact network
// (GammaPhiLandscape, EtaPhiLandscape: red hues isostatic, green hues hyperstatic, white unjammed,
// one distinct hue per network) or by coordination number (CrystalToIsoLandscape: from blue at the
// lowest z to red at the highest).
//
// Hues go to networks, not to families: the paper's "each region with a distinct hue indicates
// packings with the same contact network", so two disconnected families of one network share a
// colour (the family panel tells them apart).
#include "LandscapeMap.hpp"
#include <QColor>
#include <vector>

namespace jamscope {

enum class LandscapeColoring { Network, Coordination };

struct LandscapePalette {
    std::vector<QColor> family; ///< by family index
    double zMin = 0, zMax = 0;  ///< the colour bar's range (Coordination)
};

/// The colour of every family of the map.
LandscapePalette landscapePalette(const LandscapeMap& map, LandscapeColoring coloring);

/// The k-th network colour of each kind (k = 0, 1, ... in the order the families show them).
QColor isostaticColor(int k);
QColor hyperstaticColor(int k);
QColor hypostaticColor(int k); ///< a jammed network with N_c < N_c^iso (numerically marginal)

/// Blue (t = 0) through pale yellow to red (t = 1), for the coordination number; t is clamped.
QColor coordinationColor(double t);

QColor unjammedColor();    ///< white
QColor notComputedColor(); ///< light grey (drawn hatched)
QColor pointLineColor();   ///< black
QColor jumpLineColor();    ///< red
QColor jammingLineColor(); ///< dark grey
QColor contourColor();     ///< dark grey, translucent

} // namespace jamscope
