#include "protocols/ContactChange.hpp"
#include <algorithm>
#include <iterator>

namespace jamscope {

std::string toString(ChangeType t) {
    return t == ChangeType::Point ? "point" : "jump";
}

void networkDifference(const std::vector<PairImage>& a, const std::vector<PairImage>& b,
                       std::vector<PairImage>& added, std::vector<PairImage>& removed) {
    added.clear();
    removed.clear();
    std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(added));
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(removed));
}

template <class Real>
double displacementExcess(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& a,
                          const StateRecord<Real>& ra, const Packing<Real>& b,
                          const StateRecord<Real>& rb) {
    const double w = rb.strain - ra.strain;
    // The affine image of a at b's strain and box, so u is b's non-affine displacement.
    Packing<Real> carried = a;
    protocol.applyAffineStep(carried, w);
    if (protocol.spec().ensemble == Ensemble::FixedPressure)
        applyAffineStrain(carried, Strain::Compression, b.box.area() - carried.box.area());
    const int n = a.size();
    std::vector<int> used;
    // Disks that carry load on either side. A disk that is a rattler on one side has no force
    // there and stays where it was (its motion field is zero), so it is predicted too; and a
    // change to an unjammed state (no backbone left) is judged by how the jammed side's disks
    // moved.
    for (int i = 0; i < n; ++i)
        if (!ra.rattler[i] || !rb.rattler[i])
            used.push_back(i);
    if (used.empty())
        return 0;
    auto centred = [&](const Vector<Real>& x) {
        Vec2<Real> mean = Vec2<Real>::Zero();
        for (int i : used)
            mean += x.template segment<2>(2 * i);
        mean /= Real(used.size());
        Vector<Real> y = Vector<Real>::Zero(2 * n);
        for (int i : used)
            y.template segment<2>(2 * i) = x.template segment<2>(2 * i) - mean;
        return y;
    };
    const Vector<Real> u = centred(b.positions - carried.positions);
    // A side without a stable Hessian has no motion field (NaN); its linear term is dropped, which
    // changes u by O(w) and so cannot turn a point change into a jump.
    auto rate = [&](const StateRecord<Real>& r) {
        return r.motion.allFinite() ? Vector<Real>(Real(w) * r.motion)
                                    : Vector<Real>(Vector<Real>::Zero(2 * n));
    };
    const Vector<Real> va = centred(rate(ra)), vb = centred(rate(rb));
    // Least squares in t for u = t va + (1 - t) vb, clamped to [0, 1].
    const Vector<Real> diff = va - vb;
    const Real dd = diff.squaredNorm();
    Real t = dd > 0 ? (u - vb).dot(diff) / dd : Real(0.5);
    t = std::min(Real(1), std::max(Real(0), t));
    const Vector<Real> residual = u - vb - t * diff;
    Real worst = 0;
    for (int i : used)
        worst = std::max(worst, residual.template segment<2>(2 * i).norm());
    return static_cast<double>(worst / a.meanDiameter);
}

template <class Real>
ContactChange describeChange(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& a,
                             const StateRecord<Real>& ra, const Packing<Real>& b,
                             const StateRecord<Real>& rb) {
    ContactChange c;
    c.bracketLow = std::min(ra.strain, rb.strain);
    c.bracketHigh = std::max(ra.strain, rb.strain);
    c.strain = (ra.strain + rb.strain) / 2;
    networkDifference(ra.contactSet, rb.contactSet, c.added, c.removed);
    c.dEnergy = static_cast<double>(rb.energy - ra.energy);
    c.dModulus = static_cast<double>(rb.modulus - ra.modulus);
    c.displacementExcess = displacementExcess(protocol, a, ra, b, rb);
    c.type = c.displacementExcess > jumpThreshold ? ChangeType::Jump : ChangeType::Point;
    return c;
}

template double displacementExcess(const QuasistaticProtocol<double>&, const Packing<double>&,
                                   const StateRecord<double>&, const Packing<double>&,
                                   const StateRecord<double>&);
template double displacementExcess(const QuasistaticProtocol<long double>&,
                                   const Packing<long double>&, const StateRecord<long double>&,
                                   const Packing<long double>&, const StateRecord<long double>&);
template ContactChange describeChange(const QuasistaticProtocol<double>&, const Packing<double>&,
                                      const StateRecord<double>&, const Packing<double>&,
                                      const StateRecord<double>&);
template ContactChange describeChange(const QuasistaticProtocol<long double>&,
                                      const Packing<long double>&, const StateRecord<long double>&,
                                      const Packing<long double>&, const StateRecord<long double>&);

} // namespace jamscope
