#pragma once
// Shared helpers of the core physics tests: hand-built random packings (fixed seeds, no library
// distributions, so the numbers are the same everywhere), an independent brute-force pair search,
// rounding-error bounds, and central differences that carry their own error estimate.
#include "packing/Contact.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "packing/Interaction.hpp"
#include "packing/NeighborList.hpp"
#include "packing/Packing.hpp"
#include "packing/PowerLawRepulsion.hpp"
#include <QByteArray>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace jamscope::fixtures {

template <class Real>
constexpr Real eps() {
    return std::numeric_limits<Real>::epsilon();
}

/// Uniform in [0, 1) from the top 53 bits of mt19937_64 (specified by the standard).
inline double uniform01(std::mt19937_64& rng) {
    return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

struct RandomSpec {
    int n = 10;
    double phi = 0.95;
    double eta = 0.3;
    double alpha = 2;
    double aspect = 1; ///< Ly / Lx
    double gamma = 0;
    std::uint64_t seed = 1;
    /// Redraw disks until every pair image has |r - sigma_ij| >= minGap, so that finite-difference
    /// steps well below minGap never change the contact set or cross the kink of U at r = sigma.
    double minGap = 0;
};

/// A pair image with its unwrapped separation, found without the engine.
template <class Real>
Vec2<Real> separationOf(const Packing<Real>& p, int i, int j, int n1, int n2) {
    return p.position(j) - p.position(i) + p.box.image(n1, n2);
}

/// Every pair image (i < j) with r < sigma_ij + range, by exact enumeration of the image offsets in
/// the original (a1, a2) basis: |dy| < R bounds n2, then |dx| < R bounds n1 for each n2.
template <class Real>
std::vector<PairImage> bruteForcePairs(const Packing<Real>& p, Real range) {
    std::vector<PairImage> out;
    const Real Lx = p.box.Lx, Ly = p.box.Ly, g = p.box.gamma;
    for (int i = 0; i < p.size(); ++i)
        for (int j = i + 1; j < p.size(); ++j) {
            const Real R = p.pairDiameter(i, j) + range;
            const Vec2<Real> D = p.position(j) - p.position(i);
            const int lo2 = int(std::ceil((-R - D.y()) / Ly)) - 1;
            const int hi2 = int(std::floor((R - D.y()) / Ly)) + 1;
            for (int n2 = lo2; n2 <= hi2; ++n2) {
                const Real x0 = D.x() + Real(n2) * g * Lx;
                const int lo1 = int(std::ceil((-R - x0) / Lx)) - 1;
                const int hi1 = int(std::floor((R - x0) / Lx)) + 1;
                for (int n1 = lo1; n1 <= hi1; ++n1)
                    if (separationOf(p, i, j, n1, n2).squaredNorm() < R * R)
                        out.push_back({i, j, n1, n2});
            }
        }
    std::sort(out.begin(), out.end());
    return out;
}

/// Sum of (1/alpha)(1 - r/sigma)^alpha over the brute-force contacts.
template <class Real>
Real bruteForceEnergy(const Packing<Real>& p) {
    Real u = 0;
    for (const PairImage& q : bruteForcePairs(p, Real(0))) {
        const Real r = separationOf(p, q.i, q.j, q.n1, q.n2).norm();
        u += std::pow(Real(1) - r / p.pairDiameter(q.i, q.j), p.alpha) / p.alpha;
    }
    return u;
}

template <class Real>
std::vector<Contact<Real>> contactsOf(const Packing<Real>& p) {
    return contactsAmong(p, findPairs(p, Real(0.1) * p.meanDiameter));
}

template <class Real>
std::vector<PairImage> pairsOf(const std::vector<Contact<Real>>& cs) {
    std::vector<PairImage> out;
    for (const auto& c : cs)
        out.push_back(c.pair);
    std::sort(out.begin(), out.end());
    return out;
}

/// Random overlapping disks: delta from drawDeltas, positions uniform in the sheared cell centred
/// on the origin (small coordinates keep the rounding of positions, and so the noise, small).
/// Generated in double and converted, so both precisions see the same configuration.
template <class Real = double>
Packing<Real> randomPacking(const RandomSpec& s) {
    Packing<double> p;
    p.delta = drawDeltas<double>(s.n, s.seed);
    p.eta = s.eta;
    p.meanDiameter = 1;
    p.alpha = s.alpha;
    p.seed = s.seed;
    p.positions.resize(2 * s.n);
    const double A = p.diskArea() / s.phi;
    p.box.Lx = std::sqrt(A / s.aspect);
    p.box.Ly = s.aspect * p.box.Lx;
    p.box.gamma = s.gamma;
    std::mt19937_64 rng(s.seed ^ 0x9E3779B97F4A7C15ull);
    auto place = [&](int i) {
        const double s1 = uniform01(rng) - 0.5, s2 = uniform01(rng) - 0.5;
        const Vec2<double> r = p.box.cartesian({s1, s2});
        p.positions[2 * i] = r.x();
        p.positions[2 * i + 1] = r.y();
    };
    for (int i = 0; i < s.n; ++i)
        place(i);
    for (int round = 0; s.minGap > 0 && round < 100000; ++round) {
        int bad = -1;
        for (const PairImage& q : bruteForcePairs(p, s.minGap)) {
            const double r = separationOf(p, q.i, q.j, q.n1, q.n2).norm();
            if (std::abs(r - p.pairDiameter(q.i, q.j)) < s.minGap) {
                bad = q.j;
                break;
            }
        }
        if (bad < 0)
            break;
        place(bad);
    }
    p.validate();
    return convertPacking<Real>(p);
}

/// Bound on the rounding error of one evaluation of U for a configuration near p (also after an
/// affine strain step): the sum of Nc positive terms (Nc eps U) and the power (a few eps each),
/// plus the rounding of positions and separations, eps (|r_i| + |r_j| + |image|), times |dU/dr|.
template <class Real>
Real energyNoise(const Packing<Real>& p, const std::vector<Contact<Real>>& cs) {
    const PowerLawRepulsion<Real> v(p.alpha);
    Real u = 0, moved = 0;
    for (const auto& c : cs) {
        const PairTerms<Real> t = v.evaluate(c.r, c.sigma);
        u += t.u;
        const Real reach = p.position(c.pair.i).norm() + p.position(c.pair.j).norm() +
                           p.box.image(c.pair.n1, c.pair.n2).norm() + c.r;
        moved += std::abs(t.ur) * reach;
    }
    return eps<Real>() * (Real(cs.size() + 8) * u + Real(2) * moved);
}

/// Bound on the rounding error of one force component: per disk, a few eps |g| per contact plus the
/// stiffness times the rounding of the separation; the largest over the disks.
template <class Real>
Real forceNoise(const Packing<Real>& p, const std::vector<Contact<Real>>& cs) {
    const PowerLawRepulsion<Real> v(p.alpha);
    std::vector<Real> perDisk(p.size(), Real(0));
    for (const auto& c : cs) {
        const PairTerms<Real> t = v.evaluate(c.r, c.sigma);
        const Real reach = p.position(c.pair.i).norm() + p.position(c.pair.j).norm() +
                           p.box.image(c.pair.n1, c.pair.n2).norm() + c.r;
        const Real e =
            Real(8) * std::abs(t.ur) + Real(2) * (std::abs(t.urr) + std::abs(t.ur) / c.r) * reach;
        perDisk[c.pair.i] += e;
        perDisk[c.pair.j] += e;
    }
    return eps<Real>() * *std::max_element(perDisk.begin(), perDisk.end());
}

/// A finite-difference value with the bound on its error.
template <class Real>
struct Difference {
    Real value = 0;
    Real tolerance = 0;
};

/// Central difference D(h) = (f(h) - f(-h)) / 2h. Truncation error h^2 f'''/6: since
/// D(2h) - D(h) = 3 h^2 f'''/6 + O(h^4), it is estimated as |D(2h) - D(h)| / 3 (Richardson). The
/// rounding error is at most noise/h when each evaluation of f is off by at most noise. The
/// tolerance is 4x the truncation estimate (for the O(h^4) remainder) plus 2x the rounding bound.
template <class Real, class F>
Difference<Real> firstDifference(F&& f, Real h, Real noise) {
    const Real d1 = (f(h) - f(-h)) / (Real(2) * h);
    const Real d2 = (f(Real(2) * h) - f(Real(-2) * h)) / (Real(4) * h);
    return {d1, Real(4) * std::abs(d2 - d1) / Real(3) + Real(2) * noise / h};
}

/// Second central difference (f(h) - 2 f(0) + f(-h)) / h^2: truncation h^2 f''''/12, estimated from
/// D(2h) - D(h) = 3 h^2 f''''/12 as above; rounding at most 4 noise / h^2.
template <class Real, class F>
Difference<Real> secondDifference(F&& f, Real h, Real noise) {
    const Real f0 = f(Real(0));
    const Real d1 = (f(h) - Real(2) * f0 + f(-h)) / (h * h);
    const Real d2 = (f(Real(2) * h) - Real(2) * f0 + f(Real(-2) * h)) / (Real(4) * h * h);
    return {d1, Real(4) * std::abs(d2 - d1) / Real(3) + Real(8) * noise / (h * h)};
}

/// Componentwise central difference of a vector-valued f, with per-component tolerances.
template <class Real, class F>
void vectorDifference(F&& f, Real h, Real noise, Vector<Real>& value, Vector<Real>& tolerance) {
    const Vector<Real> p1 = f(h), m1 = f(-h), p2 = f(Real(2) * h), m2 = f(Real(-2) * h);
    value = (p1 - m1) / (Real(2) * h);
    const Vector<Real> d2 = (p2 - m2) / (Real(4) * h);
    tolerance = (Real(4) / Real(3)) * (d2 - value).cwiseAbs();
    tolerance.array() += Real(2) * noise / h;
}

template <class Real>
QByteArray str(Real x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.21Lg", static_cast<long double>(x));
    return buf;
}

template <class Real>
bool within(Real actual, Real expected, Real tolerance) {
    using std::abs;
    return std::isfinite(static_cast<long double>(actual)) && abs(actual - expected) <= tolerance;
}

template <class Real>
QByteArray describe(const char* what, Real actual, Real expected, Real tolerance) {
    return QByteArray(what) + ": actual " + str(actual) + ", expected " + str(expected) +
           ", difference " + str(actual - expected) + ", tolerance " + str(tolerance);
}

template <class Real>
const char* precisionName() {
    return sizeof(Real) == sizeof(double) ? "double" : "long double";
}

} // namespace jamscope::fixtures

/// Fails (and returns) unless |actual - expected| <= tolerance and actual is finite.
#define JS_VERIFY_CLOSE(actual, expected, tolerance)                                               \
    QVERIFY2(                                                                                      \
        ::jamscope::fixtures::within((actual), (expected), (tolerance)),                           \
        ::jamscope::fixtures::describe(#actual, (actual), (expected), (tolerance)).constData())

/// Fails unless a finite difference's error bound is tight enough to see a wrong formula.
#define JS_VERIFY_MEANINGFUL(tolerance, scale, fraction)                                           \
    QVERIFY2((tolerance) <= (fraction) * (scale),                                                  \
             (QByteArray("tolerance too loose to test anything: ") +                               \
              ::jamscope::fixtures::str(tolerance) + " vs scale " +                                \
              ::jamscope::fixtures::str(scale))                                                    \
                 .constData())
