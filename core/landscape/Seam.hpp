#pragma once
// The seam between two neighbouring columns of a landscape: where the cells (j, k) and (j + 1, k)
// of a row are in different classes (two networks, or jammed and unjammed), the boundary between
// them is crossed along the strain at fixed phi, and typed.
//
// The two cells share phi but were reached by different paths (two columns), so the crossing is
// computed, not guessed: a quasistatic strain run at fixed phi (runStrain, the landscape's
// refinement) from one cell to the strain of the other locates every change on the way by
// bisection and classifies it with the existing classifier (docs/events.md). The run starts from
// the jammed cell (from the left one when both are; an unjammed packing is floppy and its state
// depends on the path that made it). The crossing is a point change when every located change is
// a point change and the run ends in the other cell's state: the same class, and, when that cell
// is jammed, the same network with the same positions of its backbone disks (to jumpThreshold,
// the global translation removed). Otherwise the configuration is discontinuous across the seam:
// a jump.
//
// The linear prediction from each side (landscape/Boundaries.hpp) is computed too and kept with
// each crossing, as evidence for the view and the tests: on the grids of the paper it separates the
// clear cases, but not a weak jump (where a jump line ends) or two changes inside one step (the tip
// of a hyperstatic wedge), which the run resolves.
//
// A seam is an independent task like a column: SeamTask holds the cells it needs.
#include "landscape/LandscapeSpec.hpp"
#include "packing/Packing.hpp"
#include "protocols/ContactChange.hpp"
#include <atomic>
#include <string>
#include <vector>

namespace jamscope {

struct SeamCrossing {
    int row = 0;
    bool fromRight = false;             ///< the run started from the right cell
    std::vector<ContactChange> changes; ///< located along the strain (strain = gamma or eta)
    bool reaches = false;               ///< the run ended in the other cell's state
    std::string stopReason;             ///< why the run stopped early; empty if it did not
    /// Linear-prediction residuals (landscape/Boundaries.hpp); displacement 0 if a cell is
    /// unjammed.
    double stressResidual = 0, pressureResidual = 0, displacementResidual = 0;
    ChangeType type() const;
};

struct SeamResult {
    int index = 0;         ///< the seam between columns index and index + 1
    bool finished = false; ///< false: cancelled (then nothing of it is kept)
    long minimizations = 0;
    std::vector<SeamCrossing> crossings; ///< by row
};

template <class Real>
struct SeamTask {
    int index = 0;
    LandscapeSpec spec;
    std::vector<int> rows;                  ///< the rows whose two cells differ in class
    std::vector<Packing<Real>> left, right; ///< the cells of those rows
    std::vector<char> leftJammed, rightJammed;
};

/// Crosses every row of the task. When cancel is set the result comes back unfinished.
template <class Real>
SeamResult runSeam(const SeamTask<Real>& task, const std::atomic<bool>* cancel = nullptr);

} // namespace jamscope
