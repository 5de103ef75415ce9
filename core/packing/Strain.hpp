#pragma once
// The strain coordinates q of the paper's deformations and how each moves a contact: the separation
// d of every pair is carried affinely, d' = M1 d and d'' = M2 d, and the pair diameter changes as
// sigma_ij' and sigma_ij''. Derivatives are taken at the current state.
//
//   Shear                   q = gamma. x -> x + gamma (Lx/Ly) y (Sec. II A), so M1 = [[0, Lx/Ly],
//                           [0, 0]]; a modulus in a non-square box is the conventional one times
//                           (Lx/Ly)^2 (DESIGN.md section 1).
//   Compression             q = A, the box area at fixed aspect ratio: d = sqrt(A/A0) d0.
//   Polydispersity          q = eta at fixed box: sigma_i = <sigma>(1 + eta delta_i) (Sec. II C).
//   PolydispersityFixedPhi  q = eta with the box rescaled isotropically to keep phi, as the paper's
//                           fixed-phi protocol does after every step.
#include "packing/Packing.hpp"
#include <string>

namespace jamscope {

enum class Strain { Shear, Compression, Polydispersity, PolydispersityFixedPhi };
std::string toString(Strain s);

template <class Real>
struct StrainRates {
    Mat2<Real> M1 = Mat2<Real>::Zero();
    Mat2<Real> M2 = Mat2<Real>::Zero();
    Vector<Real> sigma1; ///< d sigma_i / dq per disk; sigma_ij' is the mean of the pair's
    Vector<Real> sigma2; ///< d2 sigma_i / dq2 per disk
};

template <class Real>
StrainRates<Real> strainRates(const Packing<Real>& p, Strain s);

/// Applies a finite strain step dq affinely (no minimization): the exact map whose derivatives
/// strainRates gives. Shear changes gamma and maps x -> x + dgamma (Lx/Ly) y; compression scales
/// box and positions; polydispersity changes eta (and, at fixed phi, rescales the box and
/// positions).
template <class Real>
void applyAffineStrain(Packing<Real>& p, Strain s, Real dq);

} // namespace jamscope
