#pragma once
// A phi-strain landscape (paper Sec. III C, figures GammaPhiLandscape, EtaPhiLandscape and
// CrystalToIsoLandscape) and its computation.
//
// prepareLandscape brings the source packing to phi = spec.below by quasistatic compression (or
// decompression) in steps of spec.approachStep, then strains it at that fixed phi through the
// strain axis in steps of the axis step: a sequential chain whose state at each strain value is the
// start of one column. computeLandscape then runs the columns that are not finished yet
// (landscape/Column.hpp), in parallel; each column is one independent task, so the result does
// not depend on the number of threads, and a cancelled computation keeps every finished column.
// When two neighbouring columns are finished, the seam between them is crossed along the strain
// where their cells differ (landscape/Seam.hpp): one more independent task per pair of columns.
#include "landscape/Column.hpp"
#include "landscape/Seam.hpp"
#include <functional>

namespace jamscope {

template <class Real>
struct Landscape {
    LandscapeSpec spec;
    Packing<Real> source;                    ///< as given, before it is brought to phi = below
    std::vector<Packing<Real>> starts;       ///< the chain: one column start per strain value
    std::vector<ColumnResult<Real>> columns; ///< one per strain value; unfinished: not computed
    std::vector<SeamResult> seams;           ///< between columns j and j + 1; unfinished: not yet

    ColumnTask<Real> task(int column) const { return {column, starts[column], spec}; }
    int finishedColumns() const;
    int finishedSeams() const;
    bool complete() const {
        return finishedColumns() == spec.strainAxis.count &&
               finishedSeams() == static_cast<int>(seams.size());
    }
    /// The exact packing of a computed cell (of a finished column).
    Packing<Real> cellPacking(int column, int row) const;
    /// A cell of a finished column (an unfinished column has no cells yet).
    const LandscapeCell<Real>& cell(int column, int row) const {
        return columns[column].cells[row];
    }
};

/// The chain and empty columns. Throws BadInput (with the reason) if the source cannot be brought
/// to phi = below or strained through the strain axis, and Cancelled if cancel is set meanwhile.
template <class Real>
Landscape<Real> prepareLandscape(const LandscapeSpec& spec, const Packing<Real>& source,
                                 const std::atomic<bool>* cancel = nullptr);

/// The rows of seam `index` (between two finished columns) whose cells differ in class.
template <class Real>
SeamTask<Real> seamTask(const Landscape<Real>& landscape, int index);

template <class Real>
struct ComputeSettings {
    int threads = 1;
    const std::atomic<bool>* cancel = nullptr;
    /// Called after each column is stored, one call at a time (the landscape is not changed
    /// during the call, so it may be written out as a checkpoint).
    std::function<void(const Landscape<Real>&, const ColumnResult<Real>&)> onColumn;
    std::function<void(const Landscape<Real>&, const SeamResult&)> onSeam; ///< the same, per seam
};

/// Computes every unfinished column, then every unfinished seam. Returns when all are finished or
/// cancel is set (the finished ones are kept either way).
template <class Real>
void computeLandscape(Landscape<Real>& landscape, const ComputeSettings<Real>& settings);

} // namespace jamscope
