#include "packing/NeighborList.hpp"
#include "Error.hpp"
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

namespace jamscope {

bool PairImage::operator<(const PairImage& o) const {
    return std::tie(i, j, n1, n2) < std::tie(o.i, o.j, o.n1, o.n2);
}

namespace {

/// x as a long long, clamped far inside its range. Validated packings (Packing::validate: |gamma|
/// and every fractional coordinate within kMaxPeriods) never reach the clamp; it keeps the
/// conversion defined for any input.
template <class Real>
long long wideInt(Real x) {
    const Real bound = Real(1LL << 62);
    return static_cast<long long>(std::clamp(x, -bound, bound));
}

/// An image offset as the int of PairImage. Validated packings always fit; anything else is refused
/// rather than wrapped around (a wrapped offset made touching disks miss each other: energy 0).
int imageOffset(long long n) {
    if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max())
        throw BadInput("a lattice image offset of " + std::to_string(n) +
                       " periods cannot be represented (Packing::validate refuses such states)");
    return static_cast<int>(n);
}

// The cell in the reduced basis a1, a2' = a2 - k a1 with k = round(gamma), which keeps the cell as
// close to rectangular as the strain allows. Offsets found here are converted back to (a1, a2).
// k is wide: a tilt of 2.6e9 overflowed an int (and the cell, unreduced, made the search hang).
template <class Real>
struct ReducedCell {
    Real Lx, Ly, g; // g = gamma - k
    long long k;
    Real width1, width2; // distances between opposite cell faces
    explicit ReducedCell(const Box<Real>& b) : Lx(b.Lx), Ly(b.Ly) {
        const Real kr = std::floor(b.gamma + Real(0.5));
        k = wideInt(kr);
        g = b.gamma - kr;
        // Lx Ly / |a2'|, written so that no square overflows for a box of 1e300.
        const Real aspect = Ly / Lx;
        width1 = Ly / std::sqrt(g * g + aspect * aspect);
        width2 = Ly;
    }
    Vec2<Real> fractional(Real x, Real y) const {
        const Real s2 = y / Ly;
        return {(x - g * Lx * s2) / Lx, s2};
    }
    Real distance2(const Vec2<Real>& ds) const {
        const Real dx = Lx * (ds.x() + g * ds.y());
        const Real dy = Ly * ds.y();
        return dx * dx + dy * dy;
    }
    PairImage toOriginal(int i, int j, long long m1, long long m2) const {
        return {i, j, imageOffset(m1 - k * m2), imageOffset(m2)};
    }
};

template <class Real>
struct Wrapped {
    std::vector<Vec2<Real>> s; // fractional coordinates in [0, 1)
    std::vector<std::array<long long, 2>> shift;
};

template <class Real>
Wrapped<Real> wrap(const Packing<Real>& p, const ReducedCell<Real>& c) {
    Wrapped<Real> w;
    w.s.resize(p.size());
    w.shift.resize(p.size());
    for (int i = 0; i < p.size(); ++i) {
        Vec2<Real> s = c.fractional(p.positions[2 * i], p.positions[2 * i + 1]);
        const Real f1 = std::floor(s.x()), f2 = std::floor(s.y());
        s.x() -= f1;
        s.y() -= f2;
        long long k1 = wideInt(f1), k2 = wideInt(f2);
        // Rounding can put a coordinate exactly at 1: that is 0 in the next cell over.
        if (s.x() >= Real(1)) {
            s.x() = 0;
            ++k1;
        }
        if (s.y() >= Real(1)) {
            s.y() = 0;
            ++k2;
        }
        w.s[i] = s;
        w.shift[i] = {k1, k2};
    }
    return w;
}

template <class Real>
Real cutoff(const Packing<Real>& p, Real range) {
    return p.maxDiameter() + range;
}

// Adds the pair image if it is within range; m is the image offset between the wrapped positions.
template <class Real>
void consider(const Packing<Real>& p, const ReducedCell<Real>& c, const Wrapped<Real>& w,
              Real range, int i, int j, int m1, int m2, std::vector<PairImage>& out) {
    const Vec2<Real> ds(w.s[j].x() + Real(m1) - w.s[i].x(), w.s[j].y() + Real(m2) - w.s[i].y());
    const Real reach = p.pairDiameter(i, j) + range;
    if (c.distance2(ds) >= reach * reach)
        return;
    const long long n1 = m1 - w.shift[j][0] + w.shift[i][0];
    const long long n2 = m2 - w.shift[j][1] + w.shift[i][1];
    out.push_back(c.toOriginal(i, j, n1, n2));
}

/// A bound of the image loops as an int (clamped: r1, r2 are small for every valid packing).
template <class Real>
int imageBound(Real x) {
    return static_cast<int>(std::clamp(x, Real(-(1 << 30)), Real(1 << 30)));
}

template <class Real>
void allImages(const Packing<Real>& p, const ReducedCell<Real>& c, const Wrapped<Real>& w,
               Real range, std::vector<PairImage>& out) {
    const Real rc = cutoff(p, range);
    const Real r1 = rc / c.width1, r2 = rc / c.width2;
    for (int i = 0; i < p.size(); ++i)
        for (int j = i + 1; j < p.size(); ++j) {
            const Real d1 = w.s[j].x() - w.s[i].x(), d2 = w.s[j].y() - w.s[i].y();
            const int lo2 = imageBound(std::ceil(-d2 - r2)), hi2 = imageBound(std::floor(-d2 + r2));
            const int lo1 = imageBound(std::ceil(-d1 - r1)), hi1 = imageBound(std::floor(-d1 + r1));
            for (int m2 = lo2; m2 <= hi2; ++m2)
                for (int m1 = lo1; m1 <= hi1; ++m1)
                    consider(p, c, w, range, i, j, m1, m2, out);
        }
}

/// Cells along a1 and a2: each at least rc wide, at least 3 (cellListApplies) and together at
/// most max(N, 9). More cells than disks only cost memory and time: a box of 1e5 holding two disks
/// asked for 1e10 cells, one of 1e12 overflowed int. Computed in Real, converted once bounded.
template <class Real>
std::array<int, 2> gridSize(const Packing<Real>& p, const ReducedCell<Real>& c, Real range) {
    const Real rc = cutoff(p, range);
    const Real most = Real(std::max(p.size(), 9));
    Real f1 = std::min(std::floor(c.width1 / rc), std::floor(most / Real(3)));
    Real f2 = std::min(std::floor(c.width2 / rc), std::floor(most / Real(3)));
    if (f1 * f2 > most) {
        const Real side = std::floor(std::sqrt(most));
        if (f1 < side)
            f2 = std::floor(most / f1);
        else if (f2 < side)
            f1 = std::floor(most / f2);
        else
            f1 = f2 = side;
    }
    return {static_cast<int>(f1), static_cast<int>(f2)};
}

template <class Real>
void cellList(const Packing<Real>& p, const ReducedCell<Real>& c, const Wrapped<Real>& w,
              Real range, std::vector<PairImage>& out) {
    const auto [n1, n2] = gridSize(p, c, range);
    // Bucket the disks by cell (counting sort: head offsets, then members).
    const int cells = n1 * n2;
    std::vector<int> cellOf(p.size()), start(cells + 1, 0), members(p.size());
    for (int i = 0; i < p.size(); ++i) {
        const int a = std::min(static_cast<int>(w.s[i].x() * Real(n1)), n1 - 1);
        const int b = std::min(static_cast<int>(w.s[i].y() * Real(n2)), n2 - 1);
        cellOf[i] = a + n1 * b;
        ++start[cellOf[i] + 1];
    }
    for (int k = 0; k < cells; ++k)
        start[k + 1] += start[k];
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < p.size(); ++i)
        members[fill[cellOf[i]]++] = i;

    for (int i = 0; i < p.size(); ++i) {
        const int a = cellOf[i] % n1, b = cellOf[i] / n1;
        for (int db = -1; db <= 1; ++db)
            for (int da = -1; da <= 1; ++da) {
                int ca = a + da, cb = b + db, m1 = 0, m2 = 0;
                if (ca < 0) {
                    ca += n1;
                    m1 = -1;
                }
                if (ca >= n1) {
                    ca -= n1;
                    m1 = 1;
                }
                if (cb < 0) {
                    cb += n2;
                    m2 = -1;
                }
                if (cb >= n2) {
                    cb -= n2;
                    m2 = 1;
                }
                const int cell = ca + n1 * cb;
                for (int k = start[cell]; k < start[cell + 1]; ++k) {
                    const int j = members[k];
                    if (j > i)
                        consider(p, c, w, range, i, j, m1, m2, out);
                }
            }
    }
}

} // namespace

template <class Real>
bool cellListApplies(const Packing<Real>& p, Real range) {
    const ReducedCell<Real> c(p.box);
    const Real rc = cutoff(p, range);
    return c.width1 >= Real(3) * rc && c.width2 >= Real(3) * rc;
}

template <class Real>
std::vector<PairImage> findPairs(const Packing<Real>& p, Real range, NeighborMethod method) {
    const ReducedCell<Real> c(p.box);
    const Wrapped<Real> w = wrap(p, c);
    std::vector<PairImage> out;
    const bool cells = method == NeighborMethod::CellList ||
                       (method == NeighborMethod::Auto && cellListApplies(p, range));
    if (cells && cellListApplies(p, range))
        cellList(p, c, w, range, out);
    else
        allImages(p, c, w, range, out);
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

template <class Real>
Mat2<Real> cellMatrix(const Box<Real>& b) {
    Mat2<Real> m;
    m << b.edge1(), b.edge2();
    return m;
}

// The smallest singular value of a 2 x 2 matrix: |det| / s_max, with s_max^2 the larger root of
// s^4 - |F|^2 s^2 + det^2 = 0 (the form without cancellation when F is near the identity).
template <class Real>
Real smallestSingularValue(const Mat2<Real>& f) {
    const Real t = f.squaredNorm(), det = f.determinant();
    const Real disc = std::sqrt(std::max(Real(0), t * t - Real(4) * det * det));
    const Real largest = std::sqrt((t + disc) / Real(2));
    return largest > 0 ? std::abs(det) / largest : Real(0);
}

} // namespace

template <class Real>
bool NeighborList<Real>::valid(const Packing<Real>& p) const {
    if (!built_ || p.positions.size() != reference_.size() || p.delta.size() != delta_.size() ||
        p.delta != delta_)
        return false;
    // The box unchanged (every step of a minimization at fixed phi): F = I, u_i = r_i - r_i,ref.
    const bool sameBox = p.box == box_;
    const Mat2<Real> F = sameBox ? Mat2<Real>::Identity()
                                 : Mat2<Real>(cellMatrix(p.box) * cellMatrix(box_).inverse());
    const Real smin = sameBox ? Real(1) : smallestSingularValue(F);
    const Real f00 = F(0, 0), f01 = F(0, 1), f10 = F(1, 0), f11 = F(1, 1);
    const Real* r = p.positions.data();
    const Real* ref = reference_.data();
    Real worst = 0;
    for (int k = 0; k < 2 * p.size(); k += 2) {
        const Real ux = r[k] - (f00 * ref[k] + f01 * ref[k + 1]);
        const Real uy = r[k + 1] - (f10 * ref[k] + f11 * ref[k + 1]);
        worst = std::max(worst, ux * ux + uy * uy);
    }
    Real grow = 0;
    if (p.eta != eta_ || p.meanDiameter != meanDiameter_)
        for (int i = 0; i < p.size(); ++i)
            grow = std::max(grow, p.diameter(i) - meanDiameter_ * (Real(1) + eta_ * p.delta[i]));
    const Real margin = smin * skin_ - std::max(Real(0), Real(1) - smin) * maxDiameter_ - grow -
                        Real(2) * std::sqrt(worst);
    return margin > 0;
}

template <class Real>
const std::vector<PairImage>& NeighborList<Real>::update(const Packing<Real>& p) {
    if (valid(p))
        return pairs_;
    pairs_ = findPairs(p, skin_);
    box_ = p.box;
    eta_ = p.eta;
    meanDiameter_ = p.meanDiameter;
    maxDiameter_ = p.maxDiameter();
    delta_ = p.delta;
    reference_ = p.positions;
    built_ = true;
    ++rebuilds_;
    return pairs_;
}

template std::vector<PairImage> findPairs(const Packing<double>&, double, NeighborMethod);
template std::vector<PairImage> findPairs(const Packing<long double>&, long double, NeighborMethod);
template bool cellListApplies(const Packing<double>&, double);
template bool cellListApplies(const Packing<long double>&, long double);
template class NeighborList<double>;
template class NeighborList<long double>;

} // namespace jamscope
