#pragma once
// One column of a landscape: the quasistatic compression, at one strain value, of the chain state
// at phi = below through the phi axis (paper Sec. III C). A column is an independent task: the
// task holds everything it needs (its start state and the landscape's settings), so that a thread
// here, or another machine, computes the same result bit for bit from it.
//
// Each cell of the column is the minimized state at phi_k = phiAxis.value(k), reached by
// runStrain from the cell before (steps of phiAxis.step): every contact change on the way is
// located by bisection in phi to spec.refine and classified point or jump (docs/events.md).
#include "landscape/LandscapeSpec.hpp"
#include "minimization/Minimization.hpp"
#include "packing/NeighborList.hpp"
#include "packing/Packing.hpp"
#include "protocols/ContactChange.hpp"
#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace jamscope {

/// A contact network (backbone pairs with their image offsets, sorted), shared by the cells that
/// have it.
using NetworkPtr = std::shared_ptr<const std::vector<PairImage>>;

template <class Real>
struct LandscapeCell {
    bool computed = false;
    NetworkPtr network;  ///< the contact network (identity: its pairs)
    bool jammed = false; ///< pressure > spec.jammedPressure
    int contacts = 0, contactsIso = 0, rattlers = 0;
    double z = 0;
    Real energy = 0, pressure = 0;
    Real stress = 0;       ///< Sigma_gamma or Sigma_eta, along the strain at fixed phi
    Real modulus = 0;      ///< G_gamma or G_eta, along the strain at fixed phi
    Real stressRate = 0;   ///< dSigma/dq along the strain at fixed phi (-G for shear)
    Real pressureRate = 0; ///< dp/dq along the strain at fixed phi
    Real phi = 0, forceBalance = 0;
    MinimizationStatus status = MinimizationStatus::IterationLimit;
    // The minimized state; with the source's delta, mean diameter, alpha and seed it is the exact
    // packing of the cell.
    Box<Real> box;
    Real eta = 0;
    Vector<Real> positions;

    /// N_c - N_c^iso.
    int excess() const { return contacts - contactsIso; }
};

/// A located change of a column, between the cells cell - 1 and cell (cell 0: between the column
/// start at phi = below and the first cell).
struct ColumnEvent {
    ContactChange change; ///< strain = phi
    int cell = 0;
    NetworkPtr before, after;
    double pressure = 0; ///< p just past the change (extrapolated from the cell after it)
};

template <class Real>
struct ColumnTask {
    int index = 0;       ///< the strain value spec.strainAxis.value(index)
    Packing<Real> start; ///< minimized, at that strain and phi = spec.below
    LandscapeSpec spec;
};

template <class Real>
struct ColumnResult {
    int index = 0;
    bool finished = false;  ///< false: cancelled (then nothing of it is kept)
    std::string stopReason; ///< why cells are missing (a minimization failed); empty if none are
    long minimizations = 0;
    double seconds = 0; ///< wall time; reported, never stored (files do not depend on timing)
    std::vector<LandscapeCell<Real>> cells; ///< one per phi value
    std::vector<ColumnEvent> events;
};

/// Computes one column. When cancel is set the result comes back unfinished, and is discarded.
template <class Real>
ColumnResult<Real> runColumn(const ColumnTask<Real>& task,
                             const std::atomic<bool>* cancel = nullptr);

} // namespace jamscope
