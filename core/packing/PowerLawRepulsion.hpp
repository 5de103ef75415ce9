#pragma once
// The paper's pair potential, Eq. (1): U(r) = (eps/alpha) (1 - r/sigma)^alpha for r < sigma, with
// eps = 1. All derivatives in r and in the pair diameter sigma up to second order, which the
// polydispersity strain needs (sigma_ij depends on eta). alpha = 2: linear springs; 5/2:
// "Hertzian".
#include <cmath>

namespace jamscope {

template <class Real>
struct PairTerms {
    Real u = 0;   ///< energy
    Real ur = 0;  ///< dU/dr
    Real urr = 0; ///< d2U/dr2
    Real us = 0;  ///< dU/dsigma
    Real uss = 0; ///< d2U/dsigma2
    Real urs = 0; ///< d2U/dr dsigma
};

template <class Real>
class PowerLawRepulsion {
public:
    explicit PowerLawRepulsion(Real alpha) : alpha_(alpha), linear_(alpha == Real(2)) {}
    Real alpha() const { return alpha_; }

    /// x^(alpha - 1) of the overlap x. For alpha = 2 it is x itself: std::pow(x, 1) returns x
    /// exactly, so the shortcut changes no digit, and it saves the call that took 30 % of a force
    /// evaluation (docs/benchmarks.md).
    Real forceFactor(Real x) const {
        using std::pow;
        return linear_ ? x : pow(x, alpha_ - Real(1));
    }

    /// Only valid for r < sigma (a contact); zero otherwise.
    PairTerms<Real> evaluate(Real r, Real sigma) const {
        PairTerms<Real> t;
        if (!(r < sigma))
            return t;
        using std::pow;
        const Real x = Real(1) - r / sigma; // the overlap
        const Real xa1 = forceFactor(x);
        // x^(alpha-2) diverges as x -> 0 for alpha < 2; it is finite for alpha >= 2.
        const Real xa2 = linear_ ? Real(1) : pow(x, alpha_ - Real(2));
        const Real s2 = sigma * sigma;
        t.u = xa1 * x / alpha_;
        t.ur = -xa1 / sigma;
        t.urr = (alpha_ - Real(1)) * xa2 / s2;
        t.us = xa1 * r / s2;
        t.uss = (alpha_ - Real(1)) * xa2 * r * r / (s2 * s2) - Real(2) * xa1 * r / (s2 * sigma);
        t.urs = -(alpha_ - Real(1)) * xa2 * r / (s2 * sigma) + xa1 / s2;
        return t;
    }

    /// The energy and dU/dr alone, for the force loop: the same arithmetic as evaluate(), so the
    /// same digits. Only valid for r < sigma; zero otherwise.
    /// If factor is given it receives forceFactor(1 - r/sigma), for the virial.
    void forceTerms(Real r, Real sigma, Real& u, Real& ur, Real* factor = nullptr) const {
        u = ur = 0;
        if (!(r < sigma))
            return;
        const Real x = Real(1) - r / sigma;
        const Real xa1 = forceFactor(x);
        // x / 2 and x * 0.5 are the same number (a power of two): the multiplication spares the
        // division of the linear springs.
        u = linear_ ? xa1 * x * Real(0.5) : xa1 * x / alpha_;
        ur = -xa1 / sigma;
        if (factor)
            *factor = xa1;
    }

    Real energy(Real r, Real sigma) const {
        if (!(r < sigma))
            return 0;
        using std::pow;
        return pow(Real(1) - r / sigma, alpha_) / alpha_;
    }

private:
    Real alpha_;
    bool linear_; ///< alpha = 2, linear springs
};

} // namespace jamscope
