#include "minimization/NewtonPolish.hpp"
#include "minimization/LinearResponse.hpp"
#include "packing/ContactNetwork.hpp"
#include <Eigen/Eigenvalues>
#include <cmath>

namespace jamscope {

template <class Real>
Real gradientMeasure(const Packing<Real>& p, const std::vector<Contact<Real>>& contacts,
                     Ensemble ensemble, double targetPressure, Real* energy) {
    Vector<Real> f;
    const Real u = forcesOf(contacts, p.alpha, p.size(), f);
    Real g = forceBalance(f);
    if (energy)
        *energy = u;
    if (ensemble == Ensemble::FixedPressure) {
        const Real A = p.box.area();
        const Real pr = virialPressure(contacts, p.alpha, A);
        if (energy)
            *energy = u + Real(targetPressure) * A; // the enthalpy
        // dH/dLx at fixed aspect ratio: dA/dLx = 2A/Lx.
        g += std::abs((Real(targetPressure) - pr) * Real(2) * A / p.box.Lx);
    }
    return g;
}

namespace {

// A rattler in contact steps along the positive-stiffness directions of its few contacts, with
// its neighbours held.
// `rattlers` says who the rattlers are; `now` holds the current contacts.
template <class Real>
void addRattlerSteps(const Packing<Real>& p, const ContactNetwork<Real>& rattlers,
                     const ContactNetwork<Real>& now, const Vector<Real>& f, Vector<Real>& step) {
    const ContactNetwork<Real>& network = rattlers;
    std::vector<Mat2<Real>> K(p.size(), Mat2<Real>::Zero());
    const PowerLawRepulsion<Real> v(p.alpha);
    for (const auto& c : now.contacts()) {
        const Mat2<Real> k = contactStiffness(c, v.evaluate(c.r, c.sigma));
        K[c.pair.i] += k;
        K[c.pair.j] += k;
    }
    for (int i = 0; i < p.size(); ++i) {
        if (!network.isRattler(i) || K[i].isZero())
            continue;
        Eigen::SelfAdjointEigenSolver<Mat2<Real>> es(K[i]);
        const Vec2<Real> fi = f.template segment<2>(2 * i);
        Vec2<Real> s = Vec2<Real>::Zero();
        for (int a = 0; a < 2; ++a)
            if (es.eigenvalues()[a] > Real(0))
                s += (es.eigenvectors().col(a).dot(fi) / es.eigenvalues()[a]) *
                     es.eigenvectors().col(a);
        step.template segment<2>(2 * i) = s;
    }
}

// Whether a rattler of `network` is in one of the contacts.
template <class Real>
bool rattlerTouches(const ContactNetwork<Real>& network,
                    const std::vector<Contact<Real>>& contacts) {
    for (const auto& c : contacts)
        if (network.isRattler(c.pair.i) || network.isRattler(c.pair.j))
            return true;
    return false;
}

} // namespace

template <class Real>
MinimizationReport NewtonPolish<Real>::run(Packing<Real>& p, Interaction<Real>& interaction,
                                           double tolerance, int maxSteps,
                                           const std::atomic<bool>* cancel) const {
    return runNear(p, interaction, tolerance, maxSteps, nullptr, nullptr, cancel);
}

template <class Real>
MinimizationReport NewtonPolish<Real>::runNear(Packing<Real>& p, Interaction<Real>& interaction,
                                               double tolerance, int maxSteps,
                                               const LinearResponse<Real>* nearby,
                                               std::shared_ptr<const LinearResponse<Real>>* final,
                                               const std::atomic<bool>* cancel) const {
    MinimizationReport rep;
    rep.floorEstimate = forceBalanceFloor(p);
    Real energy = 0;
    Real current = gradientMeasure(p, interaction.contacts(p), ensemble_, targetPressure_, &energy);
    int slowSteps = 0;
    // Chord steps: solved with the factorization of the nearby minimum.
    const LinearResponse<Real>* chord = nearby && nearby->stable() ? nearby : nullptr;
    std::shared_ptr<const LinearResponse<Real>> factored; // of the latest Newton step
    // The response of the final state, for a state that the polish leaves converged or at the
    // floor: one factorization of its Hessian.
    auto finish = [&](MinimizationStatus status) {
        rep.status = status;
        rep.forceBalance = static_cast<double>(current);
        rep.energy = static_cast<double>(energy);
        if (final) {
            const ContactNetwork<Real> network(p.size(), interaction.contacts(p));
            const LinearResponse<Real>* like = factored ? factored.get() : nearby;
            *final = std::make_shared<const LinearResponse<Real>>(p, network, ensemble_, like);
        }
        return rep;
    };
    // A polish that stops without progress: at the floor that is as converged as this precision
    // gets; above it the quadratic model does not hold here and FIRE should decide.
    auto stalled = [&] {
        if (current < Real(100 * rep.floorEstimate))
            return finish(MinimizationStatus::PrecisionFloor);
        rep.forceBalance = static_cast<double>(current);
        rep.status = MinimizationStatus::Unstable;
        return rep;
    };
    for (;;) {
        rep.forceBalance = static_cast<double>(current);
        rep.energy = static_cast<double>(energy);
        if (current < Real(tolerance))
            return finish(MinimizationStatus::Converged);
        if (rep.newtonSteps >= maxSteps) {
            rep.status = MinimizationStatus::IterationLimit;
            return rep;
        }
        if (cancel && cancel->load(std::memory_order_relaxed)) {
            rep.status = MinimizationStatus::Cancelled;
            return rep;
        }
        const ContactNetwork<Real> network(p.size(), interaction.contacts(p));
        // The backbone solve uses the backbone's own forces: every rattler steps out of its
        // contacts, so the backbone must not lean on them.
        Vector<Real> fBackbone;
        forcesOf(network.backbone(), p.alpha, p.size(), fBackbone);
        const bool chordStep = chord && chord->sameCoordinates(network);
        if (!chordStep) {
            factored = std::make_shared<const LinearResponse<Real>>(
                p, network, ensemble_, factored ? factored.get() : nearby);
            if (!factored->stable()) {
                rep.status = MinimizationStatus::Unstable;
                return rep;
            }
        }
        const LinearResponse<Real>& response = chordStep ? *chord : *factored;
        Real boxStep = 0;
        const Real A = p.box.area();
        const Real pressureExcess =
            ensemble_ == Ensemble::FixedPressure
                ? virialPressure(network.contacts(), p.alpha, A) - Real(targetPressure_)
                : Real(0);
        const Vector<Real> step = response.solve(fBackbone, pressureExcess, &boxStep);
        ++rep.newtonSteps;
        const Packing<Real> start = p;
        const Real startMeasure = current;
        bool accepted = false;
        Real scale = 1;
        for (int halving = 0; halving < 8 && !accepted; ++halving, scale /= 2) {
            p = start;
            if (boxStep != Real(0))
                applyAffineStrain(p, Strain::Compression, scale * boxStep);
            p.positions += scale * step;
            // Rattlers step after the backbone has moved: a backbone disk may have moved into
            // one of them. Two passes, since a rattler can touch two disks. A pass in which no
            // rattler touches anything moves nothing and is skipped.
            std::vector<Contact<Real>> contacts = interaction.contacts(p);
            for (int pass = 0; pass < 2 && rattlerTouches(network, contacts); ++pass) {
                Vector<Real> f, moved = Vector<Real>::Zero(p.positions.size());
                const ContactNetwork<Real> now(p.size(), contacts);
                forcesOf(now.contacts(), p.alpha, p.size(), f);
                addRattlerSteps(p, network, now, f, moved);
                p.positions += moved;
                contacts = interaction.contacts(p);
            }
            Real e = 0;
            const Real trial = gradientMeasure(p, contacts, ensemble_, targetPressure_, &e);
            if (trial < current) {
                current = trial;
                energy = e;
                accepted = true;
            }
        }
        if (chordStep) {
            // A chord step converges linearly, at the rate of the difference between the nearby
            // factorization and the Hessian here: fast only while the state stays on the branch
            // of the nearby minimum. A slow or rejected one means it does not (past a fold, or
            // across a contact change): the polish stops, and the full minimization decides
            // where the state goes (after a jump, where FIRE takes it).
            if (!accepted) {
                p = start;
                if (current < Real(100 * rep.floorEstimate))
                    return finish(MinimizationStatus::PrecisionFloor);
            }
            if (!accepted || current > Real(chordRate) * startMeasure) {
                rep.forceBalance = static_cast<double>(current);
                rep.status = MinimizationStatus::Unstable;
                return rep;
            }
            continue;
        }
        // Near a minimum Newton's method converges quadratically. Steady slow progress means the
        // quadratic model does not hold here: near a saddle-node (a jump change about to happen)
        // or past it, where the state creeps along the ghost of a vanished minimum. FIRE decides.
        // At the rounding floor the same slow progress is only noise: that is as converged as
        // this precision gets (the same 100x floor rule as for a step that does not help).
        slowSteps = accepted && current > Real(0.5) * startMeasure ? slowSteps + 1 : 0;
        if (slowSteps >= 4)
            return stalled();
        if (!accepted) {
            p = start;
            // No step lowers the gradient: either rounding dominates, or the quadratic model is
            // wrong here (a contact about to change) and FIRE should continue.
            return stalled();
        }
    }
}

template double gradientMeasure(const Packing<double>&, const std::vector<Contact<double>>&,
                                Ensemble, double, double*);
template long double gradientMeasure(const Packing<long double>&,
                                     const std::vector<Contact<long double>>&, Ensemble, double,
                                     long double*);
template class NewtonPolish<double>;
template class NewtonPolish<long double>;

} // namespace jamscope
