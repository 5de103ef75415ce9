// FIRE 2.0 (Guenole et al., Comput. Mater. Sci. 175, 109584 (2020), Algorithm 2) against a
// literal transcription of the algorithm, and minimization with it from a random start in both
// precisions.
#include "RandomStart.hpp"
#include "minimization/FireMinimizer.hpp"
#include "minimization/Minimizer.hpp"
#include "observables/Measurement.hpp"
#include <QtTest>
#include <random>

using namespace jamscope;
using jamscope::fixtures::randomBidisperse;

namespace {

// Forces without the engine's neighbour list: every pair image among all of them.
Vector<double> referenceForces(const Packing<double>& p) {
    Vector<double> f;
    forcesOf(contactsAmong(p, findPairs(p, 0.0, NeighborMethod::AllImages)), p.alpha, p.size(), f);
    return f;
}

struct Branches {
    int uphill = 0;  ///< P <= 0 after the initial delay: dt decreased, half step back
    int delayed = 0; ///< P <= 0 during the initial delay: dt kept
    int grown = 0;   ///< dt increased
    int atFloor = 0; ///< P <= 0 with dt f_dec below dt_min: dt kept
};

// Algorithm 2 of Guenole et al. with the semi-implicit Euler integrator, written out step by
// step from the paper (the mixing after the velocity update uses |v| and |F| of the step's
// start, as LAMMPS's min_style fire does), for `steps` steps at fixed box.
Packing<double> fire2Reference(Packing<double> p, const FireParameters& par, int steps,
                               Branches& b) {
    Vector<double> v = Vector<double>::Zero(p.positions.size());
    double dt = par.dt, alpha = par.alphaStart;
    int nPositive = 0;
    for (int i = 0; i < steps; ++i) {
        const Vector<double> F = referenceForces(p);
        const double P = F.dot(v);
        double c1 = 1, c2 = 0;
        if (P > 0) {
            c1 = 1 - alpha;
            c2 = alpha * v.norm() / F.norm();
            ++nPositive;
            if (nPositive > par.nMin) {
                if (dt * par.fInc < par.dtMax)
                    ++b.grown;
                dt = std::min(dt * par.fInc, par.dtMax);
                alpha *= par.fAlpha;
            }
        } else {
            nPositive = 0;
            if (i < par.nMin) {
                ++b.delayed;
            } else if (dt * par.fDec >= par.dtMin) {
                dt *= par.fDec;
                alpha = par.alphaStart;
                ++b.uphill;
            } else {
                ++b.atFloor;
            }
            p.positions -= 0.5 * dt * v;
            v.setZero();
        }
        v += dt * F;
        v = c1 * v + c2 * F;
        p.positions += dt * v;
    }
    return p;
}

} // namespace

class TestFire : public QObject {
    Q_OBJECT
private slots:
    // The minimizer's FIRE 2.0 steps are the paper's: after 400 steps from a random start of 32
    // disks (every branch of the algorithm taken: the initial delay, growing dt, uphill steps with
    // the half step back), the positions agree with the transcription to rounding. Both use the
    // same force arithmetic; the only differences are the order of the vector reductions, so the
    // agreement is at the level of eps times the growth of such differences over the run.
    void fire2StepsAreGuenolesAlgorithm() {
        const Packing<double> start = randomBidisperse<double>(32, 7);
        const FireParameters par = FireParameters::fire2();
        for (const int steps : {1, 25, 400}) {
            Branches b;
            const Packing<double> expected = fire2Reference(start, par, steps, b);
            Packing<double> p = start;
            Interaction<double> interaction;
            const MinimizationReport r = FireMinimizer<double>(par).run(p, interaction, 0.0, steps);
            QCOMPARE(QString::fromStdString(toString(r.status)), QString("iteration-limit"));
            QCOMPARE(r.fireSteps, long(steps));
            const double worst = (p.positions - expected.positions).cwiseAbs().maxCoeff();
            QVERIFY2(worst < 1e-9, std::to_string(worst).c_str());
            if (steps == 400)
                QVERIFY(b.uphill > 0 && b.delayed > 0 && b.grown > 0);
        }
        // The classic FIRE of Bitzek et al. takes other steps from the same start.
        Packing<double> classic = start;
        Interaction<double> interaction;
        FireMinimizer<double>(FireParameters{}).run(classic, interaction, 0.0, 25);
        Branches b;
        const Packing<double> fire2 = fire2Reference(start, par, 25, b);
        QVERIFY((classic.positions - fire2.positions).cwiseAbs().maxCoeff() > 1e-6);
    }

    // The dt floor: with dt_min above dt_max / 2 no uphill step may halve dt (the transcription
    // counts them), and the minimizer agrees with it.
    void fire2KeepsDtAboveItsFloor() {
        const Packing<double> start = randomBidisperse<double>(32, 8);
        FireParameters par = FireParameters::fire2();
        par.dtMin = 0.9 * par.dtMax;
        par.nMin = 2;
        Branches b;
        const Packing<double> expected = fire2Reference(start, par, 200, b);
        QVERIFY(b.atFloor > 0 && b.uphill == 0);
        Packing<double> p = start;
        Interaction<double> interaction;
        FireMinimizer<double>(par).run(p, interaction, 0.0, 200);
        QVERIFY((p.positions - expected.positions).cwiseAbs().maxCoeff() < 1e-9);
    }

    // At fixed pressure FIRE 2.0 carries the box as one more coordinate and ends at p = p_t.
    void fire2AtFixedPressure() {
        Packing<double> p = randomBidisperse<double>(64, 6);
        MinimizerSettings s;
        s.tolerance = 1e-11;
        s.fire = FireParameters::fire2();
        s.ensemble = Ensemble::FixedPressure;
        s.targetPressure = 1e-2;
        const MinimizationReport r = minimize(p, s);
        QCOMPARE(QString::fromStdString(toString(r.status)), QString("converged"));
        const Measurement<double> m = measure(p);
        QVERIFY2(std::abs(m.pressure / 1e-2 - 1) < 1e-8, std::to_string(m.pressure).c_str());
    }
};

QTEST_APPLESS_MAIN(TestFire)
#include "test_fire.moc"
