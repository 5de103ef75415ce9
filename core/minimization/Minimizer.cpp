#include "minimization/Minimizer.hpp"
#include "minimization/LinearResponse.hpp"
#include "packing/ContactNetwork.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>

namespace jamscope {

std::string toString(MinimizationStatus s) {
    switch (s) {
    case MinimizationStatus::Converged:
        return "converged";
    case MinimizationStatus::PrecisionFloor:
        return "precision-floor";
    case MinimizationStatus::IterationLimit:
        return "iteration-limit";
    case MinimizationStatus::Cancelled:
        return "cancelled";
    case MinimizationStatus::Unstable:
        return "unstable";
    }
    return "unknown";
}

std::string toString(Ensemble e) {
    return e == Ensemble::FixedPhi ? "phi" : "pressure";
}

namespace {

// The energy (fixed phi) or enthalpy (fixed pressure) of the current positions.
template <class Real>
Real energyOf(Packing<Real>& p, Interaction<Real>& interaction, const MinimizerSettings& s) {
    Real e = 0;
    gradientMeasure(p, interaction.contacts(p), s.ensemble, s.targetPressure, &e);
    return e;
}

// Whether the backbone's contact forces are far above its residual net forces: sum_c |f_c| =
// 2 A p / <sigma> (the virial, paper Sec. II E) against sum_i |f_i|. A state relaxed into
// unjamming has both at the level of the tolerance; a stressed network has a ratio of 1e8 or more.
template <class Real>
bool carriesLoad(const Packing<Real>& p, const ContactNetwork<Real>& network) {
    if (network.nonRattlerCount() == 0 || network.backbone().empty())
        return false;
    Vector<Real> f;
    forcesOf(network.backbone(), p.alpha, p.size(), f);
    const Real area = p.box.area();
    const Real load = 2 * area * virialPressure(network.backbone(), p.alpha, area) / p.meanDiameter;
    return load > Real(1e3) * forceBalance(f);
}

// A state in force balance need not be a minimum: at a saddle, or just past a saddle-node (where a
// jump change starts), the forces can be below any tolerance while the Hessian (extended by the
// box at fixed pressure) is not positive definite. If p is such a state, this displaces it by
// 1e-3 <sigma> along the softest mode, in the direction of lower energy, and returns true.
template <class Real>
bool leaveSaddle(Packing<Real>& p, Interaction<Real>& interaction, const MinimizerSettings& s) {
    if (!s.requireMinimum)
        return false;
    const ContactNetwork<Real> network(p.size(), interaction.contacts(p));
    // An unjammed network is floppy by construction: that is not a saddle. A hypostatic backbone
    // that still carries load is one: it balances only at the isolated strain where a contact has
    // just opened and the rest must rearrange (a jump change starts there), and just past it the
    // forces along its floppy mode are below any tolerance (the ghost of the vanished minimum).
    if (network.jamming() == Jamming::Unjammed && !carriesLoad(p, network))
        return false;
    const LinearResponse<Real> response(p, network, s.ensemble);
    if (response.stable())
        return false;
    Real box = 0, lambda = 0;
    const Vector<Real> mode = response.softestMode(&box, &lambda);
    if (mode.size() == 0)
        return false;
    const Real scale = Real(1e-3) * p.meanDiameter / mode.cwiseAbs().maxCoeff();
    Packing<Real> best;
    Real bestEnergy = 0;
    for (const Real sign : {Real(1), Real(-1)}) {
        Packing<Real> q = p;
        // The box entry is an area, the disk entries lengths: one scale keeps the direction an
        // eigenvector of the extended Hessian.
        if (box != Real(0))
            applyAffineStrain(q, Strain::Compression, sign * scale * box);
        q.positions += sign * scale * mode;
        Interaction<Real> fresh;
        const Real e = energyOf(q, fresh, s);
        if (best.size() == 0 || e < bestEnergy) {
            best = std::move(q);
            bestEnergy = e;
        }
    }
    p = std::move(best);
    interaction.neighbors().invalidate();
    return true;
}

// FIRE until the gradient is small, then the Newton polish, in the ensemble of s (at fixed
// pressure both carry the box). If the polish meets a contact change, a saddle of the enthalpy or
// an unstable Hessian, FIRE goes on to a tighter hand-over level and the polish is tried again.
template <class Real>
MinimizationReport minimizeInEnsemble(Packing<Real>& p, Interaction<Real>& interaction,
                                      const MinimizerSettings& s) {
    const auto t0 = std::chrono::steady_clock::now();
    const FireMinimizer<Real> fire(s.fire, s.ensemble, s.targetPressure);
    const NewtonPolish<Real> newton(s.ensemble, s.targetPressure);
    MinimizationReport total;
    double handOver = s.newtonSwitch * p.size();
    auto finish = [&](MinimizationReport r) {
        r.fireSteps = total.fireSteps;
        r.newtonSteps = total.newtonSteps;
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    };
    for (int round = 0;; ++round) {
        const bool last = !s.useNewton || round >= 8;
        const double target = last ? s.tolerance : std::max(s.tolerance, handOver);
        MinimizationReport r =
            fire.run(p, interaction, target, s.maxFireSteps - total.fireSteps, s.cancel);
        total.fireSteps += r.fireSteps;
        if (r.status != MinimizationStatus::Converged || r.forceBalance < s.tolerance || last)
            return finish(r);
        r = newton.run(p, interaction, s.tolerance, s.maxNewtonSteps - total.newtonSteps, s.cancel);
        total.newtonSteps += r.newtonSteps;
        if (r.status != MinimizationStatus::Unstable)
            return finish(r);
        // A saddle: leave it downhill along its softest mode. Otherwise the quadratic model
        // failed here (a contact changing, or the ghost of a vanished minimum): relax further
        // with FIRE before the next polish.
        // Only a balanced state can be a saddle: far above the tolerance (at the hand-over the
        // contact set is often not yet the minimum's, and the Hessian not yet positive definite)
        // a push along the softest mode only undoes FIRE's progress.
        const double balanced = 1e3 * std::max(s.tolerance, r.floorEstimate);
        if (!(r.forceBalance < balanced && leaveSaddle(p, interaction, s)))
            handOver = std::min(handOver, r.forceBalance) * 1e-2;
    }
}

} // namespace

template <class Real>
MinimizationReport minimize(Packing<Real>& p, Interaction<Real>& interaction,
                            const MinimizerSettings& s) {
    MinimizationReport r = minimizeInEnsemble(p, interaction, s);
    // "Converged" promises a minimum: a balanced saddle is left and relaxed again.
    for (int attempt = 0; attempt < 3; ++attempt) {
        if (r.status != MinimizationStatus::Converged &&
            r.status != MinimizationStatus::PrecisionFloor)
            return r;
        if (!leaveSaddle(p, interaction, s))
            return r;
        const MinimizationReport again = minimizeInEnsemble(p, interaction, s);
        r.status = again.status;
        r.forceBalance = again.forceBalance;
        r.energy = again.energy;
        r.fireSteps += again.fireSteps;
        r.newtonSteps += again.newtonSteps;
        r.seconds += again.seconds;
    }
    r.status = MinimizationStatus::Unstable;
    return r;
}

template <class Real>
MinimizationReport minimizeNear(Packing<Real>& p, Interaction<Real>& interaction,
                                const MinimizerSettings& s, const LinearResponse<Real>* nearby,
                                std::shared_ptr<const LinearResponse<Real>>& response) {
    const auto t0 = std::chrono::steady_clock::now();
    auto since = [&t0] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    response.reset();
    if (nearby && nearby->stable() && s.useNewton) {
        // The linear-response prediction of a step has residual forces O(dq^2), which near
        // jamming can reach the hand-over of a start from far away (FIRE's sum |f| < 1e-7 N at
        // dq = 1e-5, N = 1024) while the minimum is within a chord step or two; the chord steps'
        // own convergence is the test that it is (NewtonPolish::runNear), the gate only sends a
        // start that is far off to FIRE.
        const Real g = gradientMeasure(p, interaction.contacts(p), s.ensemble, s.targetPressure);
        if (g < Real(nearHandOver * s.newtonSwitch * p.size())) {
            Packing<Real> start = p;
            MinimizationReport r = NewtonPolish<Real>(s.ensemble, s.targetPressure)
                                       .runNear(p, interaction, s.tolerance, s.maxNewtonSteps,
                                                nearby, &response, s.cancel);
            const bool balanced = r.status == MinimizationStatus::Converged ||
                                  r.status == MinimizationStatus::PrecisionFloor;
            if (r.status == MinimizationStatus::Cancelled ||
                (balanced && (response->stable() || !s.requireMinimum))) {
                r.seconds = since();
                return r;
            }
            // Not a minimum, or no convergence: the full minimization decides, from the start.
            p = std::move(start);
            response.reset();
        }
    }
    MinimizationReport r = minimize(p, interaction, s);
    r.seconds = since();
    return r;
}

template MinimizationReport minimize(Packing<double>&, Interaction<double>&,
                                     const MinimizerSettings&);
template MinimizationReport minimize(Packing<long double>&, Interaction<long double>&,
                                     const MinimizerSettings&);
template MinimizationReport minimizeNear(Packing<double>&, Interaction<double>&,
                                         const MinimizerSettings&, const LinearResponse<double>*,
                                         std::shared_ptr<const LinearResponse<double>>&);
template MinimizationReport minimizeNear(Packing<long double>&, Interaction<long double>&,
                                         const MinimizerSettings&,
                                         const LinearResponse<long double>*,
                                         std::shared_ptr<const LinearResponse<long double>>&);

} // namespace jamscope
