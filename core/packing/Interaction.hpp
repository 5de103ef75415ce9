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
        return forcesOf(contacts(p), p.alpha, p.size(), f);
    }
    SparseMatrix<Real> hessian(const Packing<Real>& p) {
        return hessianOf(contacts(p), p.alpha, p.size());
    }
    NeighborList<Real>& neighbors() { return neighbors_; }

private:
    NeighborList<Real> neighbors_;
};

} // namespace jamscope
