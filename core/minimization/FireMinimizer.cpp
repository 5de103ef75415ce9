#include "minimization/FireMinimizer.hpp"
#include "minimization/NewtonPolish.hpp"
#include "packing/Strain.hpp"
#include <cmath>
#include <limits>

namespace jamscope {

namespace {

// Sets the linear size L = sqrt(A) of the box to max(L + dL, L/2), carrying the disks affinely.
template <class Real>
void changeSize(Packing<Real>& p, Real A, Real dL) {
    const Real L = std::sqrt(A), next = std::max(L + dL, Real(0.5) * L);
    applyAffineStrain(p, Strain::Compression, next * next - A);
}

} // namespace

template <class Real>
MinimizationReport FireMinimizer<Real>::run(Packing<Real>& p, Interaction<Real>& interaction,
                                            double tolerance, long maxSteps,
                                            const std::atomic<bool>* cancel) const {
    MinimizationReport rep;
    const bool boxMoves = ensemble_ == Ensemble::FixedPressure;
    const Real pt = Real(targetPressure_);
    Vector<Real> f, v = Vector<Real>::Zero(p.positions.size());
    Real vBox = 0; // velocity of L = sqrt(A)
    Real dt = Real(par_.dt), a = Real(par_.alphaStart);
    int positive = 0;
    const double floor = forceBalanceFloor(p);
    rep.floorEstimate = floor;
    double best = std::numeric_limits<double>::infinity();
    long bestStep = 0;
    for (long step = 0;; ++step) {
        Real pr = 0;
        const Real u = boxMoves ? interaction.forces(p, f, pr) : interaction.forces(p, f);
        const Real A = p.box.area();
        Real fBox = 0;
        rep.forceBalance = static_cast<double>(forceBalance(f));
        rep.energy = static_cast<double>(u);
        if (boxMoves) {
            fBox = Real(2) * std::sqrt(A) * (pr - pt);
            rep.energy = static_cast<double>(u + pt * A);
            // The paper's measure: sum |f_i| + |dH/dLx| (dA/dLx = 2A/Lx at fixed aspect).
            rep.forceBalance += static_cast<double>(std::abs((pt - pr) * Real(2) * A / p.box.Lx));
        }
        rep.fireSteps = step;
        if (rep.forceBalance < tolerance) {
            rep.status = MinimizationStatus::Converged;
            return rep;
        }
        if (rep.forceBalance < 0.9 * best) {
            best = rep.forceBalance;
            bestStep = step;
        } else if (best < 100 * floor && step - bestStep > par_.stallSteps) {
            rep.status = MinimizationStatus::PrecisionFloor;
            return rep;
        }
        if (step >= maxSteps) {
            rep.status = MinimizationStatus::IterationLimit;
            return rep;
        }
        if (cancel && (step & 63) == 0 && cancel->load(std::memory_order_relaxed)) {
            rep.status = MinimizationStatus::Cancelled;
            return rep;
        }
        const Real power = f.dot(v) + fBox * vBox;
        if (par_.version2) {
            step2(p, f, fBox, v, vBox, dt, a, positive, step, power, A);
            continue;
        }
        if (power > 0) {
            const Real vn = std::sqrt(v.squaredNorm() + vBox * vBox);
            const Real fn = std::sqrt(f.squaredNorm() + fBox * fBox);
            if (fn > 0) {
                v = (Real(1) - a) * v + (a * vn / fn) * f;
                vBox = (Real(1) - a) * vBox + (a * vn / fn) * fBox;
            }
            if (++positive > par_.nMin) {
                dt = std::min(dt * Real(par_.fInc), Real(par_.dtMax));
                a *= Real(par_.fAlpha);
            }
        } else {
            v.setZero();
            vBox = 0;
            dt *= Real(par_.fDec);
            a = Real(par_.alphaStart);
            positive = 0;
        }
        // Semi-implicit Euler with unit masses, as in Bitzek et al.
        v += dt * f;
        p.positions += dt * v;
        if (boxMoves) {
            vBox += dt * fBox;
            changeSize(p, A, dt * vBox);
        }
    }
}

template <class Real>
void FireMinimizer<Real>::step2(Packing<Real>& p, const Vector<Real>& f, Real fBox, Vector<Real>& v,
                                Real& vBox, Real& dt, Real& a, int& positive, long step, Real power,
                                Real A) const {
    const bool boxMoves = ensemble_ == Ensemble::FixedPressure;
    Real keep = 1, mix = 0; // v <- keep v + mix f after the velocity update
    if (power > 0) {
        const Real vn = std::sqrt(v.squaredNorm() + vBox * vBox);
        const Real fn = std::sqrt(f.squaredNorm() + fBox * fBox);
        if (fn > 0) {
            keep = Real(1) - a;
            mix = a * vn / fn;
        }
        if (++positive > par_.nMin) {
            dt = std::min(dt * Real(par_.fInc), Real(par_.dtMax));
            a *= Real(par_.fAlpha);
        }
    } else {
        positive = 0;
        if (step >= par_.nMin && dt * Real(par_.fDec) >= Real(par_.dtMin)) {
            dt *= Real(par_.fDec);
            a = Real(par_.alphaStart);
        }
        // The inertia correction: half a step back from where the power turned negative.
        p.positions -= (dt / Real(2)) * v;
        if (boxMoves && vBox != Real(0)) {
            changeSize(p, A, -(dt / Real(2)) * vBox);
            A = p.box.area();
        }
        v.setZero();
        vBox = 0;
    }
    v += dt * f;
    if (mix != Real(0))
        v = keep * v + mix * f;
    p.positions += dt * v;
    if (boxMoves) {
        vBox += dt * fBox;
        vBox = keep * vBox + mix * fBox;
        changeSize(p, A, dt * vBox);
    }
}

template class FireMinimizer<double>;
template class FireMinimizer<long double>;

} // namespace jamscope
