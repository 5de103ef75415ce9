#pragma once
// The boundaries between the classes of a landscape and their type
// (landscape/LandscapeAnalysis.hpp).
//
// Along phi a boundary lies inside one column: its type is that of the changes the column located
// between the two cells (by bisection, classified as in docs/events.md; any jump makes it a jump).
//
// Along the strain, the cells a = (j, k) and b = (j + 1, k) share phi and are w = q_b - q_a apart,
// but were reached by different paths (two columns). The boundary is typed by continuity against
// the linear prediction from each side (landscape/StrainSensitivity.hpp). On a continuous path
// with one kink in between (a point change), a quantity X whose slopes dX/dq along the strain at
// fixed phi are s_a and s_b changes by
//
//     X_b - X_a = w (t s_a + (1 - t) s_b) + O(w^2)   for some t in [0, 1].
//
// The residual of X is the distance of X_b - X_a from that interval, divided by the change the
// linear response predicts, w max(|s_a|, |s_b|). It is computed for
//   - Sigma (the protocol's stress; slope -G along the strain),
//   - p (slope dp/dq), which catches a jump to the unjammed region where Sigma happens to be near
//     zero, and
//   - the positions, when both cells are jammed: the displacement excess of docs/events.md (the
//     per-disk residual of the best two-sided linear path), divided by w max_i |dr_i/dq|. (An
//     unjammed packing is floppy: its positions depend on the path that reached it.)
// On a continuous path the residuals are of relative order w |X''| / |X'|, which shrinks with the
// step; a jump changes Sigma, p and the positions by finite amounts, so its residuals grow as
// 1 / w. The boundary is a jump when a residual exceeds boundaryJumpThreshold = 1: the mismatch is
// larger than the whole change the linear response predicts across the step. An unjammed cell has
// X = 0 and slopes 0.
#include "landscape/LandscapeAnalysis.hpp"

namespace jamscope {

constexpr double boundaryJumpThreshold = 1;

struct StrainContinuity {
    /// Relative residuals (see above); displacement is 0 when a cell is unjammed.
    double stress = 0, pressure = 0, displacement = 0;
    bool jump() const {
        return stress > boundaryJumpThreshold || pressure > boundaryJumpThreshold ||
               displacement > boundaryJumpThreshold;
    }
};

/// The relative residual of a quantity with values xa, xb and slopes sa, sb, w apart (see above).
double kinkResidual(double xa, double xb, double sa, double sb, double w);

/// The continuity residuals between the computed cells (column, row) and (column + 1, row).
template <class Real>
StrainContinuity strainContinuity(const Landscape<Real>& landscape, int column, int row);

/// Fills analysis.boundaries (needs the labels of landscape/Families.hpp).
template <class Real>
void findBoundaries(const Landscape<Real>& landscape, LandscapeAnalysis& analysis);

} // namespace jamscope
