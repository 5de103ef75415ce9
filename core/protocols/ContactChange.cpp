#include "protocols/ContactChange.hpp"
#include <algorithm>
#include <cmath>
#include <iterator>

namespace jamscope {

std::string toString(ChangeType t) {
    return t == ChangeType::Point ? "point" : "jump";
}

std::string toString(JammingChange j) {
    switch (j) {
    case JammingChange::Onset:
        return "onset";
    case JammingChange::Unjamming:
        return "unjamming";
    case JammingChange::None:
        break;
    }
    return "none";
}

std::string typeLabel(const ContactChange& c) {
    switch (c.jamming) {
    case JammingChange::Onset:
        return toString(c.type) + " (jamming onset)";
    case JammingChange::Unjamming:
        return toString(c.type) + " (unjamming)";
    case JammingChange::None:
        break;
    }
    return toString(c.type);
}

void networkDifference(const std::vector<PairImage>& a, const std::vector<PairImage>& b,
                       std::vector<PairImage>& added, std::vector<PairImage>& removed) {
    added.clear();
    removed.clear();
    std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(added));
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(removed));
}

namespace {

/// The disks whose positions are defined by force balance on both sides: non-rattlers in a and in
/// b. A rattler sits anywhere in its cage (the minimizer leaves it where it stopped), so the
/// motion of a disk that is a rattler on one side, captured or released at the change, says
/// nothing about the continuity of the packing. Only where no disk carries load on both sides are
/// the disks loaded on either side used; for a change to or from an unjammed state that result is
/// only reported (the unjammed side's positions are arbitrary) and onsetExcess classifies it.
std::vector<int> backboneOfBoth(const std::vector<char>& ra, const std::vector<char>& rb) {
    std::vector<int> both, either;
    for (std::size_t i = 0; i < ra.size(); ++i) {
        if (!ra[i] && !rb[i])
            both.push_back(static_cast<int>(i));
        if (!ra[i] || !rb[i])
            either.push_back(static_cast<int>(i));
    }
    return both.empty() ? either : both;
}

/// The mean overlap sigma_ij - r_ij of the backbone contacts of a and of b, in units of <sigma>.
template <class Real>
double meanOverlap(const Packing<Real>& a, const StateRecord<Real>& ra, const Packing<Real>& b,
                   const StateRecord<Real>& rb) {
    Real sum = 0;
    std::size_t count = 0;
    auto add = [&](const Packing<Real>& p, const StateRecord<Real>& r) {
        for (const auto& c : contactsAmong(p, r.contactSet)) {
            sum += c.sigma - c.r;
            ++count;
        }
    };
    add(a, ra);
    add(b, rb);
    return count ? static_cast<double>(sum / (Real(count) * a.meanDiameter)) : 0.0;
}

/// The kink fit of b from a (see ContactChange.hpp): the residual u - w (t v_a + (1 - t) v_b) of
/// each disk in `used` (zero for the others), global translation removed.
template <class Real>
struct KinkFit {
    std::vector<int> used;
    Vector<Real> residual;
};

template <class Real>
KinkFit<Real> kinkFit(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& a,
                      const StateRecord<Real>& ra, const Packing<Real>& b,
                      const StateRecord<Real>& rb) {
    const double w = rb.strain - ra.strain;
    // The affine image of a at b's strain and box, so u is b's non-affine displacement.
    Packing<Real> carried = a;
    protocol.applyAffineStep(carried, w);
    if (protocol.spec().ensemble == Ensemble::FixedPressure)
        applyAffineStrain(carried, Strain::Compression, b.box.area() - carried.box.area());
    const int n = a.size();
    KinkFit<Real> fit{backboneOfBoth(ra.rattler, rb.rattler), Vector<Real>::Zero(2 * n)};
    if (fit.used.empty())
        return fit;
    auto centred = [&](const Vector<Real>& x) {
        Vec2<Real> mean = Vec2<Real>::Zero();
        for (int i : fit.used)
            mean += x.template segment<2>(2 * i);
        mean /= Real(fit.used.size());
        Vector<Real> y = Vector<Real>::Zero(2 * n);
        for (int i : fit.used)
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
    fit.residual = u - vb - t * diff;
    return fit;
}

/// The largest change of a backbone contact's overlap max(sigma_ij - r_ij, 0) between b and b's
/// kink prediction (b moved back by the residual), over the backbone contacts of a and of b, in
/// units of <sigma>. A disk that moves without load (a rattler, or a disk whose contacts carry
/// no force) changes no overlap; a rearrangement redistributes the contact forces by a finite
/// amount, and so the overlaps by a fraction of their typical value.
template <class Real>
double overlapExcess(const Packing<Real>& b, const StateRecord<Real>& ra,
                     const StateRecord<Real>& rb, const KinkFit<Real>& fit) {
    Packing<Real> predicted = b;
    predicted.positions -= fit.residual;
    std::vector<PairImage> pairs = ra.contactSet;
    pairs.insert(pairs.end(), rb.contactSet.begin(), rb.contactSet.end());
    Real worst = 0;
    for (const PairImage& q : pairs) {
        const Real sigma = b.pairDiameter(q.i, q.j);
        auto overlap = [&](const Packing<Real>& p) {
            return std::max(Real(0), sigma - separation(p, q).norm());
        };
        worst = std::max(worst, std::abs(overlap(b) - overlap(predicted)));
    }
    return static_cast<double>(worst / b.meanDiameter);
}

/// A change between the jammed state j (record rj) and an unjammed one, across a bracket of width
/// w: the largest excess of j's backbone overlaps over their rate times the width,
/// max_c max(h_c - w |dh_c/dq|, 0), in units of <sigma> (see ContactChange.hpp). It is O(w^2) when
/// the overlaps grow from zero inside the bracket (a continuous onset) and about h_c when a
/// jammed state with finite stress unjams at once. The bound uses |dh_c/dq|, not the signed
/// extrapolation: a contact of j that is about to open again (another change within 1e-10 of the
/// onset, where j's linear response no longer holds back to it) has dh_c/dq < 0 and an overlap
/// that grew from zero all the same (the eta-phi landscape preset has one such onset).
template <class Real>
double onsetExcess(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& j,
                   const StateRecord<Real>& rj, double w) {
    Real worst = 0;
    for (const PairImage& q : rj.contactSet) {
        const auto [g, rate] = protocol.overlapRate(j, rj, q);
        // g = 1 - r/sigma_ij, so the overlap is sigma_ij g; an unknown rate bounds nothing.
        const Real bound = std::isfinite(static_cast<double>(rate)) ? Real(w) * std::abs(rate) : 0;
        worst = std::max(worst, j.pairDiameter(q.i, q.j) * (g - bound));
    }
    return static_cast<double>(worst / j.meanDiameter);
}

/// The largest per-disk residual of the fit, in units of <sigma>.
template <class Real>
double largestResidual(const KinkFit<Real>& fit, Real meanDiameter) {
    Real worst = 0;
    for (int i : fit.used)
        worst = std::max(worst, fit.residual.template segment<2>(2 * i).norm());
    return static_cast<double>(worst / meanDiameter);
}

} // namespace

template <class Real>
double displacementExcess(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& a,
                          const StateRecord<Real>& ra, const Packing<Real>& b,
                          const StateRecord<Real>& rb) {
    return largestResidual(kinkFit(protocol, a, ra, b, rb), a.meanDiameter);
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
    const KinkFit<Real> fit = kinkFit(protocol, a, ra, b, rb);
    c.displacementExcess = largestResidual(fit, a.meanDiameter);
    c.overlapScale = meanOverlap(a, ra, b, rb);
    const bool aJammed = !ra.contactSet.empty(), bJammed = !rb.contactSet.empty();
    const double width = c.bracketHigh - c.bracketLow;
    if (aJammed == bJammed)
        c.overlapExcess = overlapExcess(b, ra, rb, fit);
    else if (bJammed) {
        c.jamming = JammingChange::Onset;
        c.overlapExcess = onsetExcess(protocol, b, rb, width);
    } else {
        c.jamming = JammingChange::Unjamming;
        c.overlapExcess = onsetExcess(protocol, a, ra, width);
    }
    c.type = c.overlapExcess > jumpFraction * c.overlapScale ? ChangeType::Jump : ChangeType::Point;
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
