#include "minimization/LinearResponse.hpp"
#include <Eigen/Eigenvalues>
#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace jamscope {

template <class Real>
AffineDerivatives<Real> affineDerivatives(const std::vector<Contact<Real>>& contacts,
                                          const StrainRates<Real>& rates, Real alpha, int n) {
    const PowerLawRepulsion<Real> v(alpha);
    AffineDerivatives<Real> a;
    a.xi.setZero(2 * n);
    for (const auto& c : contacts) {
        const PairTerms<Real> t = v.evaluate(c.r, c.sigma);
        const Vec2<Real> nhat = c.d / c.r;
        const Vec2<Real> g = t.ur * nhat;
        const Mat2<Real> K = contactStiffness(c, t);
        const Vec2<Real> d1 = rates.M1 * c.d, d2 = rates.M2 * c.d;
        const Real s1 = (rates.sigma1[c.pair.i] + rates.sigma1[c.pair.j]) / Real(2);
        const Real s2 = (rates.sigma2[c.pair.i] + rates.sigma2[c.pair.j]) / Real(2);
        a.first += g.dot(d1) + t.us * s1;
        a.second += d1.dot(K * d1) + g.dot(d2) + Real(2) * t.urs * nhat.dot(d1) * s1 +
                    t.uss * s1 * s1 + t.us * s2;
        // d/dd of dU/dq; d = r_j - r_i + image, so it enters j with + and i with -.
        const Vec2<Real> x = K * d1 + rates.M1.transpose() * g + t.urs * s1 * nhat;
        a.xi.template segment<2>(2 * c.pair.j) += x;
        a.xi.template segment<2>(2 * c.pair.i) -= x;
    }
    return a;
}

template <class Real>
Real mixedAffineSecond(const std::vector<Contact<Real>>& contacts, const StrainRates<Real>& a,
                       const StrainRates<Real>& b, Real alpha) {
    const PowerLawRepulsion<Real> v(alpha);
    Real sum = 0;
    for (const auto& c : contacts) {
        const PairTerms<Real> t = v.evaluate(c.r, c.sigma);
        const Vec2<Real> nhat = c.d / c.r;
        const Mat2<Real> K = contactStiffness(c, t);
        const Vec2<Real> da = a.M1 * c.d, db = b.M1 * c.d, dab = a.M1 * (b.M1 * c.d);
        const Real sa = (a.sigma1[c.pair.i] + a.sigma1[c.pair.j]) / Real(2);
        const Real sb = (b.sigma1[c.pair.i] + b.sigma1[c.pair.j]) / Real(2);
        sum += da.dot(K * db) + t.ur * nhat.dot(dab) +
               t.urs * (nhat.dot(da) * sb + nhat.dot(db) * sa) + t.uss * sa * sb;
    }
    return sum;
}

namespace {

// The symbolic analysis of the sparse LDL^T of one (permuted) sparsity pattern: the elimination
// tree and the number of nonzeros of each column of L (Davis, Direct Methods for Sparse Linear
// Systems, 2006, ch. 4). Like the ordering it depends only on the pattern.
struct SymbolicAnalysis {
    Eigen::VectorXi parent, columnCounts, outer;
};

// Eigen's simplicial LDL^T (upper triangle, the ordering applied by the caller), able to take
// over the symbolic analysis of an earlier factor of the same pattern, so that a new factor of
// that pattern is only the numeric factorization (Eigen's analyzePattern once, factorize many;
// the factors themselves must stay apart, since every state keeps its own).
template <class T>
class PatternLDLT
    : public Eigen::SimplicialLDLT<SparseMatrix<T>, Eigen::Upper, Eigen::NaturalOrdering<int>> {
public:
    /// Analyses the pattern of a and factors it; the analysis is then analysis().
    void factorizeNew(const SparseMatrix<T>& a) {
        this->analyzePattern(a);
        this->factorize(a);
    }
    /// Factors a matrix of an analysed pattern with that analysis.
    void factorizeAnalysed(const SparseMatrix<T>& a, const SymbolicAnalysis& s) {
        const int n = static_cast<int>(a.rows());
        // The analysis of an empty matrix marks the solver initialized (that flag is private
        // to Eigen's base class); the analysis of a's pattern is then put in its place.
        this->analyzePattern_preordered(SparseMatrix<T>(0, 0), true);
        this->m_matrix.resize(n, n);
        std::copy(s.outer.data(), s.outer.data() + n + 1, this->m_matrix.outerIndexPtr());
        this->m_matrix.resizeNonZeros(s.outer[n]);
        this->m_parent = s.parent;
        this->m_nonZerosPerCol = s.columnCounts;
        this->factorize(a);
    }
    SymbolicAnalysis analysis() const {
        const int n = static_cast<int>(this->m_matrix.rows());
        const Eigen::Map<const Eigen::VectorXi> outer(this->m_matrix.outerIndexPtr(), n + 1);
        return {this->m_parent, this->m_nonZerosPerCol, outer};
    }
};

} // namespace

// The fill-reducing ordering of one sparsity pattern, P (the factor is that of P H P^T), its
// inverse, and the symbolic analysis of P H P^T. Approximate minimum degree depends only on the
// pattern, so a state whose backbone has the pairs of an earlier one gets the very same
// permutation and elimination tree without computing them again.
template <class Real>
struct LinearResponse<Real>::Ordering {
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p, pinv;
    SymbolicAnalysis symbolic;
};

// Long double is x87 arithmetic, three to four times slower than double (SSE2) in the sparse
// factorization, which dominates a quasistatic state. Its Hessian is therefore factored in double
// and every solve refined in long double (iterative refinement: Wilkinson 1963; Higham, Accuracy
// and Stability of Numerical Algorithms, 2nd ed., ch. 12): the residual b - H x is formed in long
// double and corrected with the double factor until the correction is at long double's rounding
// level. Each pass shrinks the error by about kappa(H) eps_double, so two or three passes reach
// what a long-double factor gives. Where the double pivots cannot decide positive definiteness
// (the smallest within double's rounding floor of zero), the matrix is factored in long double as
// it always was, so the stability of a state is decided as before.
template <class Real>
struct LinearResponse<Real>::Solver {
    template <class T>
    using Factor = PatternLDLT<T>;
    static constexpr bool refine = !std::is_same_v<Real, double>;

    SparseMatrix<Real> matrix; // the backbone Hessian (with the box row), both triangles
    // Factors of the permuted matrix, whose upper triangle is factored as it is stored.
    Factor<double> fast; // used when refined is set
    Factor<Real> exact;  // used otherwise
    bool refined = false;
};

namespace {

/// The upper triangle of P H P^T. The symmetric permutation leaves each column's row indices
/// unsorted, which Eigen's sparse assignments (the cast to double) and factorizations assume
/// sorted (an assertion fails in a build with assertions on); transposing twice sorts them.
template <class Real>
SparseMatrix<Real>
permutedUpper(const SparseMatrix<Real>& h,
              const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>& p) {
    SparseMatrix<Real> twisted(h.rows(), h.cols());
    twisted.template selfadjointView<Eigen::Upper>() =
        h.template selfadjointView<Eigen::Upper>().twistedBy(p);
    return SparseMatrix<Real>(SparseMatrix<Real>(twisted.transpose()).transpose());
}

// Whether LDL^T pivots D show a positive definite matrix: every pivot positive beyond the rounding
// floor of the factorization (a pivot at rounding level means a floppy mode: unjammed, or a
// mechanism). +1 positive definite, -1 not, 0 undecided at this precision.
template <class T>
int definiteness(const Vector<T>& D, int m) {
    const T largest = D.cwiseAbs().maxCoeff();
    const T floor = largest * T(m) * std::numeric_limits<T>::epsilon() * T(16);
    const T lowest = D.minCoeff();
    return lowest > floor ? 1 : lowest < -floor ? -1 : 0;
}

} // namespace

template <class Real>
LinearResponse<Real>::~LinearResponse() = default;
template <class Real>
LinearResponse<Real>::LinearResponse(LinearResponse&&) noexcept = default;

template <class Real>
LinearResponse<Real>::LinearResponse(const Packing<Real>& p, const ContactNetwork<Real>& network,
                                     Ensemble ensemble, const LinearResponse* orderingFrom)
    : packing_(p), network_(network), ensemble_(ensemble), solver_(std::make_unique<Solver>()) {
    const int n = p.size();
    // Backbone coordinates: non-rattlers, less the first one (held to remove translations).
    std::vector<int> index(2 * n, -1);
    bool held = false;
    for (int i = 0; i < n; ++i) {
        if (network.isRattler(i))
            continue;
        if (!held) {
            held = true;
            continue;
        }
        for (int a = 0; a < 2; ++a) {
            index[2 * i + a] = static_cast<int>(dof_.size());
            dof_.push_back(2 * i + a);
        }
    }
    if (dof_.empty()) {
        stable_ = network.nonRattlerCount() == 0; // no backbone: nothing to relax
        return;
    }
    // The Hessian of the backbone contacts, assembled straight into the backbone coordinates
    // (the held disk's rows and columns dropped), contact by contact in the order hessianOf uses.
    const PowerLawRepulsion<Real> v(p.alpha);
    std::vector<Eigen::Triplet<Real>> t;
    t.reserve(16 * network.backbone().size() + 2 * dof_.size() + 1);
    for (const auto& c : network.backbone()) {
        const Mat2<Real> k = contactStiffness(c, v.evaluate(c.r, c.sigma));
        const int i = 2 * c.pair.i, j = 2 * c.pair.j;
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) {
                const int ia = index[i + a], ib = index[i + b], ja = index[j + a],
                          jb = index[j + b];
                if (ia >= 0 && ib >= 0)
                    t.emplace_back(ia, ib, k(a, b));
                if (ja >= 0 && jb >= 0)
                    t.emplace_back(ja, jb, k(a, b));
                if (ia >= 0 && jb >= 0)
                    t.emplace_back(ia, jb, -k(a, b));
                if (ja >= 0 && ib >= 0)
                    t.emplace_back(ja, ib, -k(a, b));
            }
        blocks_.emplace_back(c.pair.i, c.pair.j);
    }
    std::sort(blocks_.begin(), blocks_.end());
    blocks_.erase(std::unique(blocks_.begin(), blocks_.end()), blocks_.end());
    int m = static_cast<int>(dof_.size());
    if (ensemble == Ensemble::FixedPressure) {
        // The box row: Xi_A = d2U/dr dA and d2U/dA2, both over the backbone.
        const AffineDerivatives<Real> box =
            affineDerivatives(network.backbone(), strainRates(p, Strain::Compression), p.alpha, n);
        boxRow_ = m++;
        for (int k = 0; k < boxRow_; ++k) {
            t.emplace_back(k, boxRow_, box.xi[dof_[k]]);
            t.emplace_back(boxRow_, k, box.xi[dof_[k]]);
        }
        t.emplace_back(boxRow_, boxRow_, box.second);
    }
    SparseMatrix<Real>& h = solver_->matrix;
    h.resize(m, m);
    h.setFromTriplets(t.begin(), t.end());
    std::shared_ptr<Ordering> fresh; // a new pattern's: analysed by its first factorization
    if (orderingFrom && orderingFrom->samePattern(*this)) {
        ordering_ = orderingFrom->ordering_;
    } else {
        fresh = std::make_shared<Ordering>();
        Eigen::AMDOrdering<int>()(h, fresh->pinv);
        fresh->p = fresh->pinv.inverse();
        ordering_ = fresh;
    }
    const SparseMatrix<Real> permuted = permutedUpper(h, ordering_->p);
    // The first factorization of a pattern analyses it; every later one takes that over.
    auto factor = [&](auto& f, const auto& matrix) {
        if (fresh && fresh->symbolic.outer.size() == 0) {
            f.factorizeNew(matrix);
            fresh->symbolic = f.analysis();
        } else {
            f.factorizeAnalysed(matrix, ordering_->symbolic);
        }
    };
    // A stable minimum has a positive definite backbone Hessian.
    if constexpr (Solver::refine) {
        factor(solver_->fast, SparseMatrix<double>(permuted.template cast<double>()));
        const int sign = solver_->fast.info() == Eigen::Success
                             ? definiteness(Vector<double>(solver_->fast.vectorD()), m)
                             : 0;
        if (sign != 0) {
            stable_ = sign > 0;
            solver_->refined = stable_;
            return;
        }
    }
    factor(solver_->exact, permuted);
    stable_ = solver_->exact.info() == Eigen::Success &&
              definiteness(Vector<Real>(solver_->exact.vectorD()), m) > 0;
}

template <class Real>
Vector<Real> LinearResponse<Real>::solveBackbone(const Vector<Real>& rhs) const {
    const auto& P = ordering_->p;
    const auto& Pinv = ordering_->pinv;
    if (!solver_->refined)
        return Pinv * Vector<Real>(solver_->exact.solve(Vector<Real>(P * rhs)));
    // The error shrinks by about rho = kappa eps_double per pass down to the rounding floor of
    // the long-double residual, about kappa eps_long_double |x|, which is also the accuracy of a
    // long-double factor. A correction that stops shrinking far below the first is that floor;
    // one that stops shrinking early means rho is not small (kappa near 1 / eps_double).
    const Real eps = std::numeric_limits<Real>::epsilon();
    Vector<Real> x = Vector<Real>::Zero(rhs.size()), r = rhs;
    Real first = 0, previous = 0;
    for (int pass = 0; pass < 12; ++pass) {
        const Vector<double> c =
            solver_->fast.solve(Vector<double>((P * r).template cast<double>()));
        const Vector<Real> dx = Pinv * Vector<Real>(c.template cast<Real>());
        x += dx;
        const Real size = dx.cwiseAbs().maxCoeff();
        if (pass == 0)
            first = size;
        const Real floor = Real(8) * eps * x.cwiseAbs().maxCoeff();
        if (size <= floor)
            return x;
        // The passes shrink the error geometrically, by rho = size / previous each: the next
        // correction would be about size rho. Below the floor, that pass (a residual and a
        // solve) would not change x beyond its rounding and is left out.
        if (pass > 0 && size < Real(1e-2) * previous && size * (size / previous) <= floor)
            return x;
        if (pass > 0 && !(size < Real(0.5) * previous)) {
            if (previous <= Real(1e-6) * first)
                return x; // at the floor
            break;        // not converging
        }
        previous = size;
        r = rhs - solver_->matrix * x;
    }
    // Refinement does not converge (kappa(H) near 1/eps_double): the long-double factor.
    const SparseMatrix<Real> permuted = permutedUpper(solver_->matrix, P);
    typename Solver::template Factor<Real> exact;
    exact.factorizeAnalysed(permuted, ordering_->symbolic);
    return Pinv * Vector<Real>(exact.solve(Vector<Real>(P * rhs)));
}

template <class Real>
bool LinearResponse<Real>::samePattern(const LinearResponse& o) const {
    return o.boxRow_ == boxRow_ && o.dof_ == dof_ && o.blocks_ == blocks_;
}

template <class Real>
bool LinearResponse<Real>::sameCoordinates(const ContactNetwork<Real>& network) const {
    if (network.size() != network_.size())
        return false;
    for (int i = 0; i < network.size(); ++i)
        if (network.isRattler(i) != network_.isRattler(i))
            return false;
    return true;
}

template <class Real>
Vector<Real> LinearResponse<Real>::solve(const Vector<Real>& b, Real bBox, Real* xBox) const {
    const int n = packing_.size();
    Vector<Real> x = Vector<Real>::Zero(2 * n);
    if (xBox)
        *xBox = 0;
    if (dof_.empty())
        return x;
    if (!stable_) {
        x.setConstant(std::numeric_limits<Real>::quiet_NaN());
        if (xBox)
            *xBox = std::numeric_limits<Real>::quiet_NaN();
        return x;
    }
    const int m = static_cast<int>(dof_.size()) + (boxRow_ >= 0 ? 1 : 0);
    Vector<Real> rhs(m);
    for (std::size_t k = 0; k < dof_.size(); ++k)
        rhs[k] = b[dof_[k]];
    if (boxRow_ >= 0)
        rhs[boxRow_] = bBox;
    const Vector<Real> y = solveBackbone(rhs);
    for (std::size_t k = 0; k < dof_.size(); ++k)
        x[dof_[k]] = y[k];
    if (xBox && boxRow_ >= 0)
        *xBox = y[boxRow_];
    // Remove the mean translation of the backbone (the held disk fixed it arbitrarily).
    Vec2<Real> mean = Vec2<Real>::Zero();
    for (int i = 0; i < n; ++i)
        if (!network_.isRattler(i))
            mean += x.template segment<2>(2 * i);
    mean /= Real(network_.nonRattlerCount());
    for (int i = 0; i < n; ++i)
        if (!network_.isRattler(i))
            x.template segment<2>(2 * i) -= mean;
    return x;
}

namespace {

template <class Real>
using DenseMatrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;

// The lowest eigenpair of a symmetric sparse matrix by shift-and-invert: factor H - s I with a
// shift s below the lowest eigenvalue (Sylvester's law of inertia: H - s I has as many negative
// LDL^T pivots as H has eigenvalues below s), then inverse iteration converges to the eigenvalue
// nearest s, the lowest, at the rate (l1 - s) / (l2 - s). The shift starts just below zero (the
// states asked about are at or past a loss of stability) and moves down until no pivot is
// negative, then back up by bisection on the inertia so that l1 - s is small. Returns false if
// no shift could be factored.
template <class Real>
bool lowestEigenpair(const SparseMatrix<Real>& h, Real& lambda, Vector<Real>& v) {
    const int m = static_cast<int>(h.rows());
    const Real scale = h.diagonal().cwiseAbs().maxCoeff();
    if (!(scale > 0))
        return false;
    SparseMatrix<Real> identity(m, m);
    identity.setIdentity();
    Eigen::SimplicialLDLT<SparseMatrix<Real>> ldlt;
    ldlt.analyzePattern(h);
    // Factors h - s I; the number of negative pivots, or -1 if the factorization failed.
    auto below = [&](Real shift) {
        ldlt.factorize(h - shift * identity);
        if (ldlt.info() != Eigen::Success)
            return -1;
        const auto& d = ldlt.vectorD();
        return static_cast<int>((d.array() < Real(0)).count() + (d.array() == Real(0)).count());
    };
    Real lo = -Real(1e-6) * scale, hi = 0;
    int tries = 0;
    for (int count = below(lo); count != 0; count = below(lo)) {
        if (++tries > 60)
            return false;
        hi = lo;
        lo *= 4;
    }
    // l1 in [lo, hi]: bisect towards it while hi is a known upper bound (or zero).
    for (int k = 0; k < 6 && hi < 0; ++k) {
        const Real mid = (lo + hi) / 2;
        if (below(mid) == 0)
            lo = mid;
        else
            hi = mid;
    }
    if (below(lo) != 0)
        return false;
    // A fixed start (the same answer every run), not orthogonal to any mode in practice.
    v.resize(m);
    for (int k = 0; k < m; ++k)
        v[k] = Real(1) + Real(0.5) * std::sin(Real(1.3) * Real(k) + Real(0.7));
    v.normalize();
    const Real tolerance = std::sqrt(std::numeric_limits<Real>::epsilon());
    for (int it = 0; it < 500; ++it) {
        Vector<Real> w = ldlt.solve(v);
        w.normalize();
        if (w.dot(v) < 0)
            w = -w;
        const Real change = (w - v).norm();
        v = std::move(w);
        if (change < tolerance)
            break;
    }
    lambda = v.dot(h * v);
    return true;
}

} // namespace

template <class Real>
Real LinearResponse<Real>::softestEigenvalue(int maxIterations) const {
    if (!stable_ || dof_.empty())
        return std::numeric_limits<Real>::quiet_NaN();
    const SparseMatrix<Real>& h = solver_->matrix;
    // A fixed start (the same answer every run), not orthogonal to any mode in practice.
    Vector<Real> v(h.rows());
    for (int k = 0; k < v.size(); ++k)
        v[k] = Real(1) + Real(0.5) * std::sin(Real(1.3) * Real(k) + Real(0.7));
    v.normalize();
    Real lambda = v.dot(h * v);
    for (int it = 0; it < maxIterations; ++it) {
        v = solveBackbone(v);
        v.normalize();
        const Real next = v.dot(h * v); // the Rayleigh quotient
        const bool settled = std::abs(next - lambda) <= Real(1e-8) * next;
        lambda = next;
        if (settled)
            break;
    }
    return lambda;
}

template <class Real>
Vector<Real> LinearResponse<Real>::softestMode(Real* boxEntry, Real* eigenvalue,
                                               SoftestModeMethod method) const {
    const SparseMatrix<Real>& h = solver_->matrix;
    const int m = static_cast<int>(h.rows());
    if (m == 0)
        return {};
    if (method == SoftestModeMethod::Automatic)
        method = m <= 200 ? SoftestModeMethod::Dense : SoftestModeMethod::ShiftInvert;
    Vector<Real> v;
    Real lambda = 0;
    if (method == SoftestModeMethod::Dense) {
        const Eigen::SelfAdjointEigenSolver<DenseMatrix<Real>> es{DenseMatrix<Real>(h)};
        v = es.eigenvectors().col(0);
        lambda = es.eigenvalues()[0];
    } else if (!lowestEigenpair(h, lambda, v)) {
        return {};
    }
    Vector<Real> x = Vector<Real>::Zero(2 * packing_.size());
    for (std::size_t k = 0; k < dof_.size(); ++k)
        x[dof_[k]] = v[k];
    if (boxEntry)
        *boxEntry = boxRow_ >= 0 ? v[boxRow_] : Real(0);
    if (eigenvalue)
        *eigenvalue = lambda;
    return x;
}

template <class Real>
StrainResponse<Real> LinearResponse<Real>::respond(Strain s) const {
    return respond(strainRates(packing_, s));
}

template <class Real>
StrainResponse<Real> LinearResponse<Real>::respond(const StrainRates<Real>& rates) const {
    const int n = packing_.size();
    StrainResponse<Real> out;
    out.first = affineDerivatives(network_.contacts(), rates, packing_.alpha, n).first;
    const AffineDerivatives<Real> a =
        affineDerivatives(network_.backbone(), rates, packing_.alpha, n);
    out.affine = a.second;
    Real mixed = 0, xBox = 0;
    if (boxRow_ >= 0)
        mixed = mixedAffineSecond(network_.backbone(), rates,
                                  strainRates(packing_, Strain::Compression), packing_.alpha);
    const Vector<Real> x = solve(a.xi, mixed, &xBox);
    // Xi has no component along a translation, so Xi.x does not depend on the removed mean.
    out.total = a.second - a.xi.dot(x) - mixed * xBox;
    out.motion = -x;
    out.boxRate = -xBox;
    return out;
}

template AffineDerivatives<double> affineDerivatives(const std::vector<Contact<double>>&,
                                                     const StrainRates<double>&, double, int);
template AffineDerivatives<long double> affineDerivatives(const std::vector<Contact<long double>>&,
                                                          const StrainRates<long double>&,
                                                          long double, int);
template double mixedAffineSecond(const std::vector<Contact<double>>&, const StrainRates<double>&,
                                  const StrainRates<double>&, double);
template long double mixedAffineSecond(const std::vector<Contact<long double>>&,
                                       const StrainRates<long double>&,
                                       const StrainRates<long double>&, long double);
template class LinearResponse<double>;
template class LinearResponse<long double>;

} // namespace jamscope
