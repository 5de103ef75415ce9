#pragma once
// What a computed landscape shows (paper Sec. III C): its geometric families, the boundaries
// between them typed point or jump, the lines those boundaries form, and where two lines of point
// changes merge as p -> 0.
//
// Families. A family is a connected region (4-connectivity on the grid) of jammed cells with the
// same contact network; the same network in two disconnected regions gives two families that share
// the network index. Unjammed cells (p <= spec.jammedPressure) are their own class (white in the
// paper's figures), not a family.
//
// Boundaries. Every pair of neighbouring computed cells in different classes is a boundary edge.
// Along phi (one column) its type is that of the column's located changes between the two cells
// (any jump makes it a jump). Along the strain (two columns at the same phi) the two cells were
// reached by different paths, and the edge is the seam crossing of its row (landscape/Seam.hpp,
// landscape/Boundaries.hpp).
//
// Lines. A line is a connected chain of boundary edges (edges that share a grid corner) between
// the same two classes with the same type.
//
// Merges. A hyperstatic family bordered by point lines to two different isostatic families is the
// window between a contact added and a contact removed (paper Sec. III B, Fig. WidthHyperstatic);
// its width along the strain shrinks with p and the two lines meet near the jamming line. Each such
// family gives a merge record: its tip (the cell with the lowest p), its width where it is
// narrowest, and the width extrapolated to p = 0 (MergePoint).
#include "landscape/Landscape.hpp"
#include <map>

namespace jamscope {

/// The class of a cell that is not in a family.
constexpr int kUnjammed = -1;
constexpr int kNotComputed = -2;

enum class EdgeDirection { Strain, Phi };

struct FamilyNeighbor {
    int family = kUnjammed; ///< a family index, or kUnjammed
    int pointEdges = 0, jumpEdges = 0;
};

struct Family {
    int network = -1; ///< index into LandscapeAnalysis::networks
    int contacts = 0, contactsIso = 0;
    double z = 0;
    int cells = 0;
    double area = 0; ///< cells times the area of one cell, in the (strain, phi) plane
    int columnMin = 0, columnMax = 0, rowMin = 0, rowMax = 0;
    double pressureMin = 0, pressureMax = 0;
    std::vector<FamilyNeighbor> neighbors; ///< by family index, kUnjammed first
    int excess() const { return contacts - contactsIso; }
};

/// One grid edge between cells of different classes: (column, row) and (column + 1, row) along
/// the strain, (column, row) and (column, row + 1) along phi.
struct Boundary {
    int column = 0, row = 0;
    EdgeDirection direction = EdgeDirection::Strain;
    int familyA = kUnjammed, familyB = kUnjammed; ///< of the first and the second cell
    ChangeType type = ChangeType::Point;
    int events = 0; ///< the located changes between the two cells
    /// Where the boundary lies: the strain (along the strain) or phi (along phi) of the first
    /// located change, the midpoint between the cells if none was located.
    double position = 0;
    /// Along the strain: the linear-prediction residuals (landscape/Boundaries.hpp); zero along
    /// phi.
    double stressResidual = 0, pressureResidual = 0, displacementResidual = 0;
};

struct BoundaryLine {
    int familyA = kUnjammed, familyB = kUnjammed; ///< familyA < familyB
    ChangeType type = ChangeType::Point;
    int strainEdges = 0, phiEdges = 0, events = 0;
    double strainMin = 0, strainMax = 0, phiMin = 0, phiMax = 0; ///< extent of its edges
    double pressureMin = 0; ///< lowest p of the jammed cells along it
};

struct MergePoint {
    int family = 0;                           ///< the hyperstatic family between the two lines
    int familyA = 0, familyB = 0;             ///< the isostatic families on either side
    double strain = 0, phi = 0, pressure = 0; ///< the family's cell with the lowest p
    /// The phi rows in which the family lies between point lines to the two isostatic families,
    /// and in the one with the lowest p, its width along the strain (the distance between the
    /// located crossings of the two lines) and that p.
    int rows = 0;
    double lowestWidth = 0, lowestPressure = 0;
    /// w(p) = w0 + w1 p fitted (least squares) to the quarter of those rows with the lowest p
    /// (at least two): the width extrapolated to p = 0.
    double widthAtZeroPressure = 0, widthPerPressure = 0;
};

struct LandscapeAnalysis {
    int columns = 0, rows = 0;
    /// Every contact network of the landscape's cells and located changes, numbered in the order
    /// first met (columns in order, along each column from the start).
    std::vector<std::vector<PairImage>> networks;
    std::vector<int> cellNetwork; ///< [column * rows + row], -1 if not computed
    std::vector<int> cellFamily;  ///< a family index, kUnjammed or kNotComputed
    std::vector<Family> families;
    std::vector<Boundary> boundaries;
    std::vector<BoundaryLine> lines;
    std::vector<MergePoint> merges;

    int family(int column, int row) const { return cellFamily[column * rows + row]; }
    int network(int column, int row) const { return cellNetwork[column * rows + row]; }
    /// The index of a network in `networks`, -1 if it is not there.
    int networkIndex(const std::vector<PairImage>& pairs) const;

    std::map<std::vector<PairImage>, int> lookup; ///< networks -> index
};

/// Analyses the computed columns (unfinished ones are left out: their cells are kNotComputed).
template <class Real>
LandscapeAnalysis analyzeLandscape(const Landscape<Real>& landscape);

} // namespace jamscope
