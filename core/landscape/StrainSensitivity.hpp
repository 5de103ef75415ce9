#pragma once
// How a minimized landscape state responds to the landscape's strain q (gamma or eta) at fixed
// phi, by linear response (DESIGN.md section 1): the stress Sigma_q = -(1/A) dU/dq, the modulus
// G_q = -dSigma_q/dq = (1/A) d2U/dq2 along the quasistatic path, the motion field dr/dq, and the
// rate of the pressure along the same path,
//
//   dp/dq = -(d2U/dA dq|affine + Xi_A . dr/dq) - p d ln A / dq,
//
// with Xi_A = d2U/dr dA (every disk carried affinely by both strains: LinearResponse's
// mixedAffineSecond) and dr/dq the non-affine motion, both over every contact as p itself
// (rattlers do not move in the linear response). The last term is there because p = -dU/dA is
// taken at the current area: polydispersity strain at fixed phi rescales the box, with
// d ln A / dq = tr M1 of the strain (zero for shear). These are the linear predictions from each
// side of a boundary between two families (landscape/Boundaries.hpp).
//
// With Sigma_q = -(1/A) dU/dq and G_q = (1/A) d2U/dq2 (DESIGN.md section 1), the slope of the
// stress along the path is dSigma_q/dq = -G_q - Sigma_q d ln A / dq: -G_q for shear (fixed box),
// but not for polydispersity strain at fixed phi, whose box grows with eta.
#include "packing/NeighborList.hpp"
#include "packing/Packing.hpp"
#include "protocols/Protocol.hpp"

namespace jamscope {

template <class Real>
struct StrainSensitivity {
    Real stress = 0;       ///< Sigma_q
    Real modulus = 0;      ///< G_q along the path at fixed phi (NaN if the state is not stable)
    Real stressRate = 0;   ///< dSigma_q/dq along the same path (NaN if not stable)
    Real pressure = 0;     ///< p
    Real pressureRate = 0; ///< dp/dq along the same path (NaN if not stable)
    Vector<Real> motion;   ///< non-affine dr/dq, 2N entries, zero on rattlers (NaN if not stable)
    std::vector<char> rattler;
    std::vector<PairImage> network; ///< the backbone pairs (ContactNetwork::pairs())
    bool stable = false;
};

/// strain is Protocol::Shear or Protocol::Polydispersity (at fixed phi).
template <class Real>
StrainSensitivity<Real> strainSensitivity(const Packing<Real>& p, Protocol strain);

} // namespace jamscope
