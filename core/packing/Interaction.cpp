#include "packing/Interaction.hpp"
#include <cmath>
#include <limits>

namespace jamscope {

template <class Real>
std::vector<Contact<Real>> contactsAmong(const Packing<Real>& p,
                                         const std::vector<PairImage>& candidates) {
    std::vector<Contact<Real>> out;
    out.reserve(candidates.size());
    for (const PairImage& q : candidates) {
        const Vec2<Real> d = separation(p, q);
        const Real sigma = p.pairDiameter(q.i, q.j);
        const Real r2 = d.squaredNorm();
        if (r2 < sigma * sigma)
            out.push_back({q, d, std::sqrt(r2), sigma});
    }
    return out;
}

template <class Real>
Real energyOf(const std::vector<Contact<Real>>& contacts, Real alpha) {
    const PowerLawRepulsion<Real> v(alpha);
    Real u = 0;
    for (const auto& c : contacts)
        u += v.energy(c.r, c.sigma);
    return u;
}

template <class Real>
Real forcesOf(const std::vector<Contact<Real>>& contacts, Real alpha, int n, Vector<Real>& f) {
    const PowerLawRepulsion<Real> v(alpha);
    f.setZero(2 * n);
    Real u = 0;
    for (const auto& c : contacts) {
        const PairTerms<Real> t = v.evaluate(c.r, c.sigma);
        u += t.u;
        const Vec2<Real> g = (t.ur / c.r) * c.d; // dU/dd
        f[2 * c.pair.i] += g.x();
        f[2 * c.pair.i + 1] += g.y();
        f[2 * c.pair.j] -= g.x();
        f[2 * c.pair.j + 1] -= g.y();
    }
    return u;
}

template <class Real>
Real forcesAmong(const Packing<Real>& p, const std::vector<PairImage>& candidates, Vector<Real>& f,
                 Real* virial) {
    const PowerLawRepulsion<Real> v(p.alpha);
    const int n = p.size();
    f.setZero(2 * n);
    // Per-disk diameters once, not twice per pair (pairDiameter computes the same numbers).
    std::vector<Real> diameter(n);
    for (int i = 0; i < n; ++i)
        diameter[i] = p.diameter(i);
    Real u = 0, w = 0;
    for (const PairImage& q : candidates) {
        const Vec2<Real> d = separation(p, q);
        const Real sigma = (diameter[q.i] + diameter[q.j]) / Real(2);
        const Real r2 = d.squaredNorm();
        if (!(r2 < sigma * sigma))
            continue;
        const Real r = std::sqrt(r2);
        Real e = 0, ur = 0;
        v.forceTerms(r, sigma, e, ur);
        u += e;
        const Vec2<Real> g = (ur / r) * d; // dU/dd
        f[2 * q.i] += g.x();
        f[2 * q.i + 1] += g.y();
        f[2 * q.j] -= g.x();
        f[2 * q.j + 1] -= g.y();
        if (virial)
            w += v.forceFactor(Real(1) - r / sigma) * r / sigma;
    }
    if (virial)
        *virial = w;
    return u;
}

template <class Real>
const std::vector<ResolvedPair<Real>>& PairTable<Real>::resolve(const Packing<Real>& p,
                                                                const NeighborList<Real>& list) {
    if (list.rebuilds() == rebuilds_ && p.box == box_ && p.eta == eta_ &&
        p.meanDiameter == meanDiameter_)
        return pairs_;
    const std::vector<PairImage>& candidates = list.pairs();
    pairs_.resize(candidates.size());
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        const PairImage& q = candidates[k];
        const Vec2<Real> shift = p.box.image(q.n1, q.n2);
        const Real sigma = p.pairDiameter(q.i, q.j);
        pairs_[k] = {q.i, q.j, shift.x(), shift.y(), sigma, sigma * sigma};
    }
    rebuilds_ = list.rebuilds();
    box_ = p.box;
    eta_ = p.eta;
    meanDiameter_ = p.meanDiameter;
    return pairs_;
}

template <class Real>
Real forcesResolved(const Packing<Real>& p, const std::vector<ResolvedPair<Real>>& pairs,
                    Vector<Real>& f, Real* virial) {
    const PowerLawRepulsion<Real> v(p.alpha);
    f.setZero(p.positions.size());
    const Real* x = p.positions.data();
    Real* force = f.data();
    Real u = 0, w = 0;
    for (const ResolvedPair<Real>& q : pairs) {
        // separation(): (r_j - r_i) + (n1 a1 + n2 a2), coordinate by coordinate.
        const Real dx = (x[2 * q.j] - x[2 * q.i]) + q.shiftX;
        const Real dy = (x[2 * q.j + 1] - x[2 * q.i + 1]) + q.shiftY;
        const Real r2 = dx * dx + dy * dy;
        if (!(r2 < q.sigma2))
            continue;
        const Real r = std::sqrt(r2);
        Real e = 0, ur = 0, xa1 = 0;
        v.forceTerms(r, q.sigma, e, ur, &xa1);
        u += e;
        const Real s = ur / r; // dU/dd = (ur / r) d
        const Real gx = s * dx, gy = s * dy;
        force[2 * q.i] += gx;
        force[2 * q.i + 1] += gy;
        force[2 * q.j] -= gx;
        force[2 * q.j + 1] -= gy;
        if (virial)
            w += xa1 * r / q.sigma;
    }
    if (virial)
        *virial = w;
    return u;
}

template <class Real>
SparseMatrix<Real> hessianOf(const std::vector<Contact<Real>>& contacts, Real alpha, int n) {
    const PowerLawRepulsion<Real> v(alpha);
    std::vector<Eigen::Triplet<Real>> t;
    t.reserve(16 * contacts.size());
    for (const auto& c : contacts) {
        const Mat2<Real> k = contactStiffness(c, v.evaluate(c.r, c.sigma));
        const int i = 2 * c.pair.i, j = 2 * c.pair.j;
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) {
                t.emplace_back(i + a, i + b, k(a, b));
                t.emplace_back(j + a, j + b, k(a, b));
                t.emplace_back(i + a, j + b, -k(a, b));
                t.emplace_back(j + a, i + b, -k(a, b));
            }
    }
    SparseMatrix<Real> h(2 * n, 2 * n);
    h.setFromTriplets(t.begin(), t.end());
    return h;
}

template <class Real>
Real forceBalance(const Vector<Real>& f) {
    Real s = 0;
    for (int i = 0; i + 1 < f.size(); i += 2)
        s += std::sqrt(f[i] * f[i] + f[i + 1] * f[i + 1]);
    return s;
}

template <class Real>
Real virialPressure(const std::vector<Contact<Real>>& contacts, Real alpha, Real area) {
    const PowerLawRepulsion<Real> v(alpha);
    Real sum = 0;
    for (const auto& c : contacts)
        sum += v.forceFactor(c.overlap()) * c.r / c.sigma;
    return sum / (Real(2) * area);
}

template <class Real>
double forceBalanceFloor(const Packing<Real>& p) {
    const double L = std::sqrt(static_cast<double>(p.box.area()));
    return p.size() * L * static_cast<double>(std::numeric_limits<Real>::epsilon()) / 2;
}

#define JAMSCOPE_INSTANTIATE(R)                                                                    \
    template std::vector<Contact<R>> contactsAmong(const Packing<R>&,                              \
                                                   const std::vector<PairImage>&);                 \
    template R energyOf(const std::vector<Contact<R>>&, R);                                        \
    template R forcesAmong(const Packing<R>&, const std::vector<PairImage>&, Vector<R>&, R*);      \
    template R forcesOf(const std::vector<Contact<R>>&, R, int, Vector<R>&);                       \
    template class PairTable<R>;                                                                   \
    template R forcesResolved(const Packing<R>&, const std::vector<ResolvedPair<R>>&, Vector<R>&,  \
                              R*);                                                                 \
    template SparseMatrix<R> hessianOf(const std::vector<Contact<R>>&, R, int);                    \
    template R forceBalance(const Vector<R>&);                                                     \
    template double forceBalanceFloor(const Packing<R>&);                                          \
    template R virialPressure(const std::vector<Contact<R>>&, R, R);
JAMSCOPE_INSTANTIATE(double)
JAMSCOPE_INSTANTIATE(long double)

} // namespace jamscope
