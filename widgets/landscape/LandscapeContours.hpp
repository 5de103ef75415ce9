#pragma once
// Lines of constant Sigma on a landscape (the paper's figures GammaPhiLandscape, EtaPhiLandscape,
// CrystalToIsoLandscape: "the lines are contours of constant Sigma"), computed with VTK.
//
// Sigma is sampled at the cell centres; the contours are the level lines of its bilinear
// interpolation (vtkFlyingEdges2D on a vtkImageData of the grid), kept only in the squares between
// four cell centres over which Sigma is continuous: all four cells jammed, and no two of them
// separated by a jump boundary or by a boundary not typed yet (an unjammed cell has Sigma = 0, and
// across a jump Sigma is discontinuous, so interpolating there would draw lines that do not
// exist). Across a point boundary Sigma is continuous (its derivative jumps), and the contours go
// on through it with a kink. So contours stop within one cell of a jump line or of the jamming
// line, and cross point lines.
#include "LandscapeMap.hpp"
#include <QPolygonF>
#include <vector>

namespace jamscope {

struct StressContours {
    double spacing = 0;
    int levels = 0;                 ///< the values k * spacing drawn
    bool tooMany = false;           ///< more than the limit: nothing drawn
    std::vector<QPolygonF> lines;   ///< polylines in (strain, phi)
    std::vector<double> lineLevels; ///< the Sigma of each line
};

/// The contours at every integer multiple of spacing (> 0) within the range of Sigma over the
/// jammed cells, at most maxLevels of them (else tooMany and no lines).
StressContours stressContours(const LandscapeMap& map, double spacing, int maxLevels = 400);

/// A round spacing (1, 2 or 5 times a power of ten) that puts about `levels` contours over the
/// range of Sigma of the jammed cells; 0 if there is none.
double defaultContourSpacing(const LandscapeMap& map, int levels = 20);

} // namespace jamscope
