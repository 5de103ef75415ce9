#pragma once
// One immutable snapshot of a phi-strain landscape for display and export: what Frame is to the
// packing view, LandscapeMap is to the landscape view (widgets/landscape/LandscapeView.hpp), its
// exporters and the family panel. It holds the analysis (families, networks, boundaries, lines,
// merges and the class of every cell; core/landscape/LandscapeAnalysis.hpp), the per-cell Sigma and
// p in plain doubles, and the type of every grid edge, but not the cells' packings: those stay with
// the landscape that made the map (a map of a landscape being computed is one column behind it).
#include "landscape/LandscapeAnalysis.hpp"
#include <memory>
#include <string>
#include <vector>

namespace jamscope {

/// What separates two neighbouring cells of the grid.
enum class EdgeKind : unsigned char {
    Same,    ///< the same class (one family, or both unjammed, or both not computed)
    Point,   ///< a boundary of point changes
    Jump,    ///< a boundary of jump changes
    Untyped, ///< different classes, not typed (a seam or a column not computed yet)
};

struct LandscapeMap {
    LandscapeSpec spec;
    std::string precision; ///< "double" or "long", as computed
    int columns = 0, rows = 0;
    int finishedColumns = 0, finishedSeams = 0, seams = 0;
    /// Families, networks, boundaries, lines, merges and every cell's class.
    LandscapeAnalysis analysis;
    /// Per cell [column * rows + row]: Sigma (the landscape's stress, along the strain at fixed
    /// phi) and p; NaN where not computed.
    std::vector<double> stress, pressure;
    /// The edges along the strain [column * rows + row] (column < columns - 1) and along phi
    /// [column * (rows - 1) + row] (row < rows - 1).
    std::vector<EdgeKind> strainEdges, phiEdges;
    /// The source packing's disks: a session on the same disks has the same delta.
    std::vector<double> sourceDelta;

    bool complete() const { return finishedColumns == columns && finishedSeams == seams; }
    std::size_t cell(int column, int row) const { return std::size_t(column) * rows + row; }
    /// The cell's family, kUnjammed or kNotComputed.
    int cellClass(int column, int row) const { return analysis.family(column, row); }
    double strainValue(int column) const { return spec.strainAxis.value(column); }
    double phiValue(int row) const { return spec.phiAxis.value(row); }
    EdgeKind strainEdge(int column, int row) const { return strainEdges[cell(column, row)]; }
    EdgeKind phiEdge(int column, int row) const {
        return phiEdges[std::size_t(column) * (rows - 1) + row];
    }
    /// The family with this index, or null (kUnjammed, kNotComputed, out of range).
    const Family* family(int index) const;
    /// The cell (column, row) nearest to a point of the plane, or false outside the grid.
    bool cellAt(double strain, double phi, int& column, int& row) const;
};

using LandscapeMapPtr = std::shared_ptr<const LandscapeMap>;

/// The map of a landscape and its analysis (analyzeLandscape(landscape)).
template <class Real>
LandscapeMap makeLandscapeMap(const Landscape<Real>& landscape, LandscapeAnalysis analysis);

} // namespace jamscope
