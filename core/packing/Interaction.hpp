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

/// A candidate pair image resolved for one box and one set of diameters: its lattice shift
/// n1 a1 + n2 a2 and sigma_ij, computed by the same arithmetic as separation() and
/// Packing::pairDiameter(), so that the force loop gives the same digits as forcesAmong().
template <class Real>
struct ResolvedPair {
    int i = 0, j = 0;
    Real shiftX = 0, shiftY = 0;
    Real sigma = 0, sigma2 = 0; ///< sigma_ij and sigma_ij^2
};

/// The candidate pairs of a neighbour list, resolved (ResolvedPair) and kept until the list is
/// rebuilt or the box or the diameters change: a force call then reads one contiguous array and
/// computes no image, no diameter and allocates nothing.
template <class Real>
class PairTable {
public:
    const std::vector<ResolvedPair<Real>>& resolve(const Packing<Real>& p,
                                                   const NeighborList<Real>& list);

private:
    std::vector<ResolvedPair<Real>> pairs_;
    int rebuilds_ = -1;
    Box<Real> box_;
    Real eta_ = 0, meanDiameter_ = 0;
};

/// forcesAmong() over a resolved table: the same arithmetic in the same order, so the same digits.
template <class Real>
Real forcesResolved(const Packing<Real>& p, const std::vector<ResolvedPair<Real>>& pairs,
                    Vector<Real>& f, Real* virial = nullptr);

template <class Real>
class Interaction {
public:
    /// skin: the Verlet skin of the neighbour list. Results do not depend on it (every contact is
    /// in the list whatever the skin); 0.3 <sigma> (LAMMPS's "neighbor 0.3") rebuilds it 3-4x less
    /// often than 0.1 from a random start (docs/benchmarks.md), for 13 % more candidates.
    explicit Interaction(Real skin = Real(0.3)) : neighbors_(skin) {}

    std::vector<Contact<Real>> contacts(const Packing<Real>& p) {
        return contactsAmong(p, neighbors_.update(p));
    }
    Real energy(const Packing<Real>& p) { return energyOf(contacts(p), p.alpha); }
    Real forces(const Packing<Real>& p, Vector<Real>& f) {
        return forcesResolved(p, resolved(p), f);
    }
    /// Forces and the virial pressure p = -dU/dA together (one pass over the pairs).
    Real forces(const Packing<Real>& p, Vector<Real>& f, Real& pressure) {
        Real virial = 0;
        const Real u = forcesResolved(p, resolved(p), f, &virial);
        pressure = virial / (Real(2) * p.box.area());
        return u;
    }
    SparseMatrix<Real> hessian(const Packing<Real>& p) {
        return hessianOf(contacts(p), p.alpha, p.size());
    }
    NeighborList<Real>& neighbors() { return neighbors_; }

private:
    const std::vector<ResolvedPair<Real>>& resolved(const Packing<Real>& p) {
        neighbors_.update(p);
        return table_.resolve(p, neighbors_);
    }

    NeighborList<Real> neighbors_;
    PairTable<Real> table_;
};

} // namespace jamscope
