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
    template SparseMatrix<R> hessianOf(const std::vector<Contact<R>>&, R, int);                    \
    template R forceBalance(const Vector<R>&);                                                     \
    template double forceBalanceFloor(const Packing<R>&);                                          \
    template R virialPressure(const std::vector<Contact<R>>&, R, R);
JAMSCOPE_INSTANTIATE(double)
JAMSCOPE_INSTANTIATE(long double)

} // namespace jamscope
