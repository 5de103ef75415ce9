#pragma once
// Every observable of a packing at one state (paper Sec. II, corrected as in DESIGN.md section 1;
// units eps = 1, lengths in the packing's own units):
//   p = -dU/dA, stress tensor P_ab = -(1/A) sum g_a d_b (pressure-positive, p = tr P / 2),
//   Sigma_gamma = -(1/A) dU/dgamma,  G_gamma = (1/A) d2U/dgamma2 (non-square box: times (Lx/Ly)^2),
//   B = A d2U/dA2 (= phi dp/dphi),
//   Sigma_eta = -(1/A) dU/deta,  G_eta = (1/A) d2U/deta2, at fixed box (the paper's Eqs.) and
//   along the fixed-phi path (box rescaled with eta).
// Each modulus is given as its affine part and as the total along the quasistatic path (linear
// response). Moduli use the backbone (non-rattler) contacts; U, p and stresses use all contacts.
#include "observables/StateObservation.hpp"
#include "packing/ContactNetwork.hpp"
#include "packing/Packing.hpp"
#include <string>

namespace jamscope {

template <class Real>
struct Measurement {
    int N = 0;
    Real phi = 0, alpha = 0, eta = 0, gamma = 0, Lx = 0, Ly = 0, meanDiameter = 0;
    Real energy = 0, enthalpy = 0, pressure = 0;
    Mat2<Real> stress = Mat2<Real>::Zero();
    Real shearStress = 0, shearModulus = 0, shearModulusAffine = 0;
    Real bulkModulus = 0, bulkModulusAffine = 0;
    Real polyStress = 0, polyModulus = 0, polyModulusAffine = 0;
    Real polyStressFixedPhi = 0, polyModulusFixedPhi = 0, polyModulusFixedPhiAffine = 0;
    int contacts = 0, contactsIso = 0, rattlers = 0;
    double z = 0;
    Jamming jamming = Jamming::Unjammed;
    Real forceBalance = 0;
    bool stable = false; ///< backbone Hessian positive definite (moduli are defined)
    std::string network; ///< contact-network identity
};

/// Every observable of p (validated first).
template <class Real>
Measurement<Real> measure(const Packing<Real>& p);
/// The same from an observation of the state (its contacts not searched again; the moduli at
/// fixed box reuse its factorization when it was made at fixed phi).
template <class Real>
Measurement<Real> measure(const StateObservation<Real>& observation);

} // namespace jamscope
