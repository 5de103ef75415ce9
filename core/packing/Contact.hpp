#pragma once
// A contact: a pair image with r < sigma_ij (DESIGN.md section 1). d points from disk i to the
// image of disk j: d = r_j - r_i + n1 a1 + n2 a2.
#include "packing/NeighborList.hpp"
#include "packing/Packing.hpp"
#include "packing/PowerLawRepulsion.hpp"
#include <vector>

namespace jamscope {

template <class Real>
struct Contact {
    PairImage pair;
    Vec2<Real> d;
    Real r = 0;
    Real sigma = 0;
    Real overlap() const { return Real(1) - r / sigma; }
};

/// The separation vector of a pair image, computed from the unwrapped positions so that no
/// precision is lost to fractional coordinates.
template <class Real>
Vec2<Real> separation(const Packing<Real>& p, const PairImage& q) {
    return p.position(q.j) - p.position(q.i) + p.box.image(q.n1, q.n2);
}

/// The pair images of `candidates` that are contacts (r < sigma_ij).
template <class Real>
std::vector<Contact<Real>> contactsAmong(const Packing<Real>& p,
                                         const std::vector<PairImage>& candidates);

/// Stiffness block d2U/dd dd of one contact: urr dd^T + (ur/r)(I - dd^T), dd = d/r.
template <class Real>
Mat2<Real> contactStiffness(const Contact<Real>& c, const PairTerms<Real>& t) {
    const Vec2<Real> n = c.d / c.r;
    const Mat2<Real> nn = n * n.transpose();
    return t.urr * nn + (t.ur / c.r) * (Mat2<Real>::Identity() - nn);
}

} // namespace jamscope
