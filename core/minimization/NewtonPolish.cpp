#include "minimization/NewtonPolish.hpp"
#include "packing/ContactNetwork.hpp"
#include "minimization/LinearResponse.hpp"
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

} // namespace

template <class Real>
MinimizationReport NewtonPolish<Real>::run(Packing<Real>& p, Interaction<Real>& interaction,
                                           double tolerance, int maxSteps,
                                           const std::atomic<bool>* cancel) const {
    MinimizationReport rep;
    rep.floorEstimate = forceBalanceFloor(p);
    Real energy = 0;
    Real current = gradientMeasure(p, interaction.contacts(p), ensemble_, targetPressure_, &energy);
    int slowSteps = 0;
    for (;;) {
        rep.forceBalance = static_cast<double>(current);
        rep.energy = static_cast<double>(energy);
        if (current < Real(tolerance)) {
            rep.status = MinimizationStatus::Converged;
            return rep;
        }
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
        const LinearResponse<Real> response(p, network, ensemble_);
        if (!response.stable()) {
            rep.status = MinimizationStatus::Unstable;
            return rep;
        }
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
            // one of them. Two passes, since a rattler can touch two disks.
            for (int pass = 0; pass < 2; ++pass) {
                Vector<Real> f, moved = Vector<Real>::Zero(p.positions.size());
                const ContactNetwork<Real> now(p.size(), interaction.contacts(p));
                forcesOf(now.contacts(), p.alpha, p.size(), f);
                addRattlerSteps(p, network, now, f, moved);
                p.positions += moved;
            }
            Real e = 0;
            const Real trial =
                gradientMeasure(p, interaction.contacts(p), ensemble_, targetPressure_, &e);
            if (trial < current) {
                current = trial;
                energy = e;
                accepted = true;
            }
        }
        // Near a minimum Newton's method converges quadratically. Steady slow progress means the
        // quadratic model does not hold here: near a saddle-node (a jump change about to happen)
        // or past it, where the state creeps along the ghost of a vanished minimum. FIRE decides.
        // At the rounding floor the same slow progress is only noise: that is as converged as
        // this precision gets (the same 100x floor rule as for a step that does not help).
        slowSteps = accepted && current > Real(0.5) * startMeasure ? slowSteps + 1 : 0;
        if (slowSteps >= 4) {
            rep.forceBalance = static_cast<double>(current);
            rep.status = current < Real(100 * rep.floorEstimate)
                             ? MinimizationStatus::PrecisionFloor
                             : MinimizationStatus::Unstable;
            return rep;
        }
        if (!accepted) {
            p = start;
            // No step lowers the gradient: either rounding dominates, or the quadratic model is
            // wrong here (a contact about to change) and FIRE should continue.
            rep.status = current < Real(100 * rep.floorEstimate)
                             ? MinimizationStatus::PrecisionFloor
                             : MinimizationStatus::Unstable;
            return rep;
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
