#pragma once
// The boundaries between the classes of a landscape and their type
// (landscape/LandscapeAnalysis.hpp).
//
// Along phi a boundary lies inside one column: its type is that of the changes the column located
// between the two cells (by bisection, classified as in docs/events.md; any jump makes it a jump).
// Along the strain it is the seam crossing of its row (landscape/Seam.hpp): a strain run at fixed
// phi from one cell to the other, typed by the same classifier and by whether it ends in the other
// cell's state.
//
// The linear prediction from each side is kept with every strain boundary as evidence. The cells
// a = (j, k) and b = (j + 1, k) are w = q_b - q_a apart. On a continuous path with one kink in
// between (one point change), a quantity X whose slopes dX/dq along the strain at fixed phi are s_a
// and s_b (landscape/StrainSensitivity.hpp) changes by
//
//     X_b - X_a = w (t s_a + (1 - t) s_b) + O(w^2)   for some t in [0, 1].
//
// The residual of X is the distance of X_b - X_a from that interval, divided by the change the
// linear response predicts, w max(|s_a|, |s_b|). It is computed for Sigma (slope dSigma/dq, which
// is -G for shear; landscape/StrainSensitivity.hpp), for p (slope dp/dq) and, when both cells are
// jammed, for the positions (the displacement excess of docs/events.md divided by w max_i
// |dr_i/dq|; an unjammed packing is floppy, its positions depend on its path). An unjammed cell has
// X = 0 and slopes 0. On a continuous path the residuals are of relative order w |X''| / |X'|; a
// jump changes Sigma, p and the positions by finite amounts, so its residuals grow as 1 / w.
#include "landscape/LandscapeAnalysis.hpp"

namespace jamscope {

struct StrainContinuity {
    double stress = 0, pressure = 0, displacement = 0; ///< relative residuals (see above)
};

/// The relative residual of a quantity with values xa, xb and slopes sa, sb, w apart (see above).
double kinkResidual(double xa, double xb, double sa, double sb, double w);

/// The linear-prediction residuals between the packings a and b of two cells in one row.
template <class Real>
StrainContinuity strainContinuity(const Packing<Real>& a, const Packing<Real>& b, bool aJammed,
                                  bool bJammed, Protocol strain);

/// Fills analysis.boundaries (needs the labels of landscape/Families.hpp). Strain boundaries of
/// seams not yet computed are left out.
template <class Real>
void findBoundaries(const Landscape<Real>& landscape, LandscapeAnalysis& analysis);

} // namespace jamscope
