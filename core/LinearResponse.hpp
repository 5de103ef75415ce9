#pragma once
// Derivatives of the energy along a strain q, and the exact response of a packing at a minimum
// (DESIGN.md section 1; the affine/non-affine split of Sec. II):
//
//   dU/dq                              first derivative (stress times area)
//   d2U/dq2 |affine = d'Kd' + g.d'' + 2 u_rs (n.d') s' + u_ss s'^2 + u_s s''  (per contact)
//   d2U/dq2 = d2U/dq2|affine - Xi^T H^+ Xi                     along the quasistatic path
//   dr/dq   = -H^+ Xi                                           the non-affine motion field
//
// with K the contact stiffness, g = dU/dd, Xi = d2U/dr dq and H the Hessian of the non-rattler
// disks. H^+ excludes the two global translations (one disk is held, then the mean translation is
// removed) and the rattlers. The factorization (Eigen's sparse LDL^T) is done once per state and
// reused for every strain.
#include "ContactNetwork.hpp"
#include "Interaction.hpp"
#include "Strain.hpp"
#include <Eigen/SparseCholesky>
#include <memory>

namespace jamscope {

template <class Real>
struct AffineDerivatives {
    Real first = 0;   ///< dU/dq
    Real second = 0;  ///< d2U/dq2 with every disk carried affinely
    Vector<Real> xi;  ///< d2U/dr dq, 2N entries
};

/// Affine derivatives summed over the given contacts.
template <class Real>
AffineDerivatives<Real> affineDerivatives(const std::vector<Contact<Real>>& contacts,
                                          const StrainRates<Real>& rates, Real alpha, int n);

template <class Real>
struct StrainResponse {
    Real first = 0;       ///< dU/dq over all contacts
    Real affine = 0;      ///< d2U/dq2, affine part, backbone contacts
    Real total = 0;       ///< d2U/dq2 along the quasistatic path
    Vector<Real> motion;  ///< non-affine dr/dq, 2N entries, zero on rattlers
};

template <class Real>
class LinearResponse {
public:
    /// Keeps copies of the state; p should be a minimum (force balance) for d2U/dq2 to be the
    /// derivative along the quasistatic path.
    LinearResponse(const Packing<Real>& p, const ContactNetwork<Real>& network);
    ~LinearResponse();
    LinearResponse(LinearResponse&&) noexcept;

    /// False when the backbone Hessian is singular or not positive definite (not a stable
    /// minimum); total and motion are then NaN.
    bool stable() const { return stable_; }
    StrainResponse<Real> respond(Strain s) const;
    StrainResponse<Real> respond(const StrainRates<Real>& rates) const;
    /// Solves H x = b on the backbone (b and x have 2N entries; rattler entries are ignored/zero).
    Vector<Real> solve(const Vector<Real>& b) const;

private:
    Packing<Real> packing_;
    ContactNetwork<Real> network_;
    std::vector<int> dof_; // backbone coordinate -> packing coordinate
    struct Solver;
    std::unique_ptr<Solver> solver_;
    bool stable_ = false;
};

} // namespace jamscope
