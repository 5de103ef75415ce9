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
//
// At fixed pressure (Ensemble::FixedPressure) the box area A is one more relaxed coordinate of the
// enthalpy H = U + p_t A: H is extended by the row (Xi_A, d2U/dA2), and the right-hand side by
// d2U/dA dq, so that d2H/dq2 = d2U/dq2|affine - Xi~^T H~^+ Xi~ is the modulus along the path at
// fixed pressure (p_t A is linear in A and does not change the curvature).
#include "minimization/Minimization.hpp"
#include "packing/ContactNetwork.hpp"
#include "packing/Interaction.hpp"
#include "packing/Strain.hpp"
#include <Eigen/SparseCholesky>
#include <memory>
#include <utility>
#include <vector>

namespace jamscope {

template <class Real>
struct AffineDerivatives {
    Real first = 0;  ///< dU/dq
    Real second = 0; ///< d2U/dq2 with every disk carried affinely
    Vector<Real> xi; ///< d2U/dr dq, 2N entries
};

/// Affine derivatives summed over the given contacts.
template <class Real>
AffineDerivatives<Real> affineDerivatives(const std::vector<Contact<Real>>& contacts,
                                          const StrainRates<Real>& rates, Real alpha, int n);

/// d2U/dqa dqb with every disk carried affinely by both strains (their maps commute here: the
/// compression map is a multiple of the identity).
template <class Real>
Real mixedAffineSecond(const std::vector<Contact<Real>>& contacts, const StrainRates<Real>& a,
                       const StrainRates<Real>& b, Real alpha);

template <class Real>
struct StrainResponse {
    Real first = 0;      ///< dU/dq over all contacts
    Real affine = 0;     ///< d2U/dq2, affine part, backbone contacts
    Real total = 0;      ///< d2U/dq2 along the quasistatic path
    Vector<Real> motion; ///< non-affine dr/dq, 2N entries, zero on rattlers
    Real boxRate = 0;    ///< dA/dq along the path (fixed pressure; 0 at fixed phi)
};

enum class SoftestModeMethod { Automatic, Dense, ShiftInvert };

template <class Real>
class LinearResponse {
public:
    /// Keeps copies of the state; p should be a minimum (force balance) for d2U/dq2 to be the
    /// derivative along the quasistatic path.
    /// orderingFrom: an earlier response whose fill-reducing ordering is taken over if its
    /// Hessian has the same sparsity pattern (the same backbone pairs and coordinates; the
    /// ordering depends only on the pattern, so the factorization is the same).
    LinearResponse(const Packing<Real>& p, const ContactNetwork<Real>& network,
                   Ensemble ensemble = Ensemble::FixedPhi,
                   const LinearResponse* orderingFrom = nullptr);
    ~LinearResponse();
    LinearResponse(LinearResponse&&) noexcept;

    /// False when the backbone Hessian is singular or not positive definite (not a stable
    /// minimum); total and motion are then NaN.
    bool stable() const { return stable_; }
    StrainResponse<Real> respond(Strain s) const;
    StrainResponse<Real> respond(const StrainRates<Real>& rates) const;
    /// Solves H x = b on the backbone (b and x have 2N entries; rattler entries are ignored/zero).
    /// At fixed pressure the box row takes bBox and returns its solution in *xBox.
    Vector<Real> solve(const Vector<Real>& b, Real bBox = 0, Real* xBox = nullptr) const;
    Ensemble ensemble() const { return ensemble_; }
    /// The state and the network this response was computed for.
    const Packing<Real>& packing() const { return packing_; }
    const ContactNetwork<Real>& network() const { return network_; }
    /// Whether the Hessian of o has the sparsity pattern of this one.
    bool samePattern(const LinearResponse& o) const;
    /// Whether a network has the coordinates of this response (the same rattlers), so that its
    /// Newton steps can be solved with this factorization (a chord step).
    bool sameCoordinates(const ContactNetwork<Real>& network) const;
    /// The eigenvector of the backbone Hessian (with the box row at fixed pressure) with the
    /// lowest eigenvalue, as 2N disk entries (zero on rattlers) and the box-area entry (unit norm
    /// over the backbone coordinates); empty if it could not be computed. The direction in which
    /// an unstable state leaves its saddle. Automatic: a dense eigen-solve up to 200
    /// coordinates, sparse shift-and-invert iteration above (O(N^3) against a few sparse
    /// factorizations).
    Vector<Real> softestMode(Real* boxEntry, Real* eigenvalue,
                             SoftestModeMethod method = SoftestModeMethod::Automatic) const;

private:
    /// Solves the backbone system (backbone coordinates, box row last).
    Vector<Real> solveBackbone(const Vector<Real>& rhs) const;

    Packing<Real> packing_;
    ContactNetwork<Real> network_;
    Ensemble ensemble_;
    std::vector<int> dof_;                    // backbone coordinate -> packing coordinate
    int boxRow_ = -1;                         // index of the box coordinate at fixed pressure
    std::vector<std::pair<int, int>> blocks_; // the disk pairs of the backbone: the pattern
    struct Ordering;
    std::shared_ptr<const Ordering> ordering_;
    struct Solver;
    std::unique_ptr<Solver> solver_;
    bool stable_ = false;
};

} // namespace jamscope
