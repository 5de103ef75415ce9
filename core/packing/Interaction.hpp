#pragma once
// Energy, forces and the analytic Hessian of a packing under the pair potential of Eq. (1). The
// neighbour list is kept between calls (Verlet skin), so repeated force calls during a minimization
// cost O(N) each.
#include "packing/Contact.hpp"
#include "packing/NeighborList.hpp"
#include <Eigen/SparseCore>

namespace jamscope {

template <class Real>
using SparseMatrix = Eigen::SparseMatrix<Real>;

template <class Real>
Real energyOf(const std::vector<Contact<Real>>& contacts, Real alpha);
/// Forces f = -dU/dr (2N entries); returns the energy.
template <class Real>
Real forcesOf(const std::vector<Contact<Real>>& contacts, Real alpha, int n, Vector<Real>& f);
/// Hessian d2U/dr dr (2N x 2N) of the given contacts.
template <class Real>
SparseMatrix<Real> hessianOf(const std::vector<Contact<Real>>& contacts, Real alpha, int n);
/// Forces f = -dU/dr (2N entries) of the contacts among the candidate pair images, without
/// building the contact list: the same arithmetic in the same order as
/// forcesOf(contactsAmong(p, candidates)), so the same digits. Returns the energy; if virial is
/// given, it receives sum (1 - r/sigma)^(alpha-1) r/sigma, summed as virialPressure() sums it.
template <class Real>
Real forcesAmong(const Packing<Real>& p, const std::vector<PairImage>& candidates, Vector<Real>& f,
                 Real* virial = nullptr);
/// Sum over disks of |f_i|, the paper's force-balance measure.
template <class Real>
Real forceBalance(const Vector<Real>& f);

/// p = -dU/dA = (1/2A) sum (1 - r/sigma)^(alpha-1) r/sigma (paper Sec. II E, any alpha).
template <class Real>
Real virialPressure(const std::vector<Contact<Real>>& contacts, Real alpha, Real area);

/// N L eps / 2: where rounding of absolute positions floors sum_i |f_i| (DESIGN.md section 2).
template <class Real>
double forceBalanceFloor(const Packing<Real>& p);

template <class Real>
class Interaction {
public:
    explicit Interaction(Real skin = Real(0.1)) : neighbors_(skin) {}

    std::vector<Contact<Real>> contacts(const Packing<Real>& p) {
        return contactsAmong(p, neighbors_.update(p));
    }
    Real energy(const Packing<Real>& p) { return energyOf(contacts(p), p.alpha); }
    Real forces(const Packing<Real>& p, Vector<Real>& f) {
        return forcesAmong(p, neighbors_.update(p), f);
    }
    /// Forces and the virial pressure p = -dU/dA together (one pass over the pairs).
    Real forces(const Packing<Real>& p, Vector<Real>& f, Real& pressure) {
        Real virial = 0;
        const Real u = forcesAmong(p, neighbors_.update(p), f, &virial);
        pressure = virial / (Real(2) * p.box.area());
        return u;
    }
    SparseMatrix<Real> hessian(const Packing<Real>& p) {
        return hessianOf(contacts(p), p.alpha, p.size());
    }
    NeighborList<Real>& neighbors() { return neighbors_; }

private:
    NeighborList<Real> neighbors_;
};

} // namespace jamscope
