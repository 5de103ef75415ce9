// The five quasistatic deformations keep their constraints, follow linear response between contact
// changes, and retrace their path on reversal exactly when no jump change was crossed (paper
// Secs. II A-E and the "future directions" of Sec. IV).
#include "ProtocolFixtures.hpp"
#include <QtTest>
#include <map>

using namespace jamscope;
using fixtures::Real;

namespace {

// Largest per-disk distance between two states of the same disks, global translation removed,
// over disks that are rattlers in neither.
Real maxDeviation(const Packing<Real>& a, const Packing<Real>& b, const StateRecord<Real>& ra,
                  const StateRecord<Real>& rb) {
    Vec2<Real> mean = Vec2<Real>::Zero();
    int used = 0;
    for (int i = 0; i < a.size(); ++i)
        if (!ra.rattler[i] && !rb.rattler[i]) {
            mean += b.position(i) - a.position(i);
            ++used;
        }
    mean /= Real(used);
    Real worst = 0;
    for (int i = 0; i < a.size(); ++i)
        if (!ra.rattler[i] && !rb.rattler[i])
            worst = std::max(worst, (b.position(i) - a.position(i) - mean).norm());
    return worst;
}

// The spec of a data row of constraintsAreKept (protocol, ensemble), at p_t = 1e-3 at fixed
// pressure.
ProtocolSpec fetchedSpec() {
    QFETCH(int, protocol);
    QFETCH(int, ensemble);
    return fixtures::spec(Protocol(protocol), Ensemble(ensemble),
                          Ensemble(ensemble) == Ensemble::FixedPressure ? 1e-3 : 0);
}

} // namespace

class TestProtocols : public QObject {
    Q_OBJECT
private slots:
    void constraintsAreKept_data() {
        QTest::addColumn<int>("protocol");
        QTest::addColumn<int>("ensemble");
        QTest::addColumn<double>("to");
        QTest::newRow("shear, fixed phi")
            << int(Protocol::Shear) << int(Ensemble::FixedPhi) << 0.01;
        QTest::newRow("shear, fixed p")
            << int(Protocol::Shear) << int(Ensemble::FixedPressure) << 0.01;
        QTest::newRow("poly, fixed phi")
            << int(Protocol::Polydispersity) << int(Ensemble::FixedPhi) << 0.21;
        QTest::newRow("poly, fixed p")
            << int(Protocol::Polydispersity) << int(Ensemble::FixedPressure) << 0.21;
        QTest::newRow("compression")
            << int(Protocol::Compression) << int(Ensemble::FixedPhi) << 0.0;
    }
    // Fixed phi: phi constant to 1e-12 at every step. Fixed p: p = p_t to 1e-8 relative (the
    // enthalpy gradient 1e-13 bounds |p - p_t| 2A/Lx, far below that). Compression: phi follows
    // the steps exactly.
    void constraintsAreKept() {
        QFETCH(int, protocol);
        QFETCH(int, ensemble);
        QFETCH(double, to);
        const Packing<Real>& p0 = fixtures::jammed(1e-3);
        const double pt = 1e-3;
        QuasistaticProtocol<Real> proto(
            p0, fixtures::spec(Protocol(protocol), Ensemble(ensemble),
                               Ensemble(ensemble) == Ensemble::FixedPressure ? pt : 0));
        const double start = proto.strain();
        const double target = Protocol(protocol) == Protocol::Compression ? start + 0.004 : to;
        const RunResult<Real> r = runStrain(proto, fixtures::run(target, (target - start) / 8));
        QVERIFY2(r.stopReason.empty(), r.stopReason.c_str());
        QCOMPARE(int(r.records.size()), 9);
        for (std::size_t k = 0; k < r.records.size(); ++k) {
            const auto& rec = r.records[k];
            if (Ensemble(ensemble) == Ensemble::FixedPressure) {
                QVERIFY2(std::abs(double(rec.pressure) / pt - 1) < 1e-8,
                         qPrintable(QString::number(double(rec.pressure), 'g', 17)));
            } else if (Protocol(protocol) == Protocol::Compression) {
                QVERIFY(std::abs(rec.strain - (start + k * (target - start) / 8)) < 1e-12);
                QVERIFY(std::abs(double(rec.phi) - rec.strain) < 1e-15);
            } else {
                QVERIFY(std::abs(double(rec.phi - r.records[0].phi)) < 1e-12);
            }
            QVERIFY(rec.gradient < (Ensemble(ensemble) == Ensemble::FixedPressure ? 1e-13 : 1e-14));
        }
        QVERIFY(std::abs(r.records.back().strain - target) < 1e-15);
    }

    // The overlap rate dg/dq that the event locator extrapolates (QuasistaticProtocol::
    // overlapRate) against the central difference of g along predict()'s path, for every pair
    // within 0.05 <sigma> (contacts and gaps), in all five deformations. The path is smooth in
    // dq, so with h = 1e-6 the difference errs by O(h^2 g''') ~ 1e-12 relative to the rate.
    void overlapRateMatchesFiniteDifferences_data() { constraintsAreKept_data(); }
    void overlapRateMatchesFiniteDifferences() {
        const ProtocolSpec spec = fetchedSpec();
        const QuasistaticProtocol<Real> proto(fixtures::jammed(1e-3), spec);
        const Packing<Real>& p = proto.state();
        const double h = 1e-6;
        const Packing<Real> ahead = proto.predict(p, proto.record(), h);
        const Packing<Real> behind = proto.predict(p, proto.record(), -h);
        const std::vector<PairImage> pairs = findPairs(p, Real(0.05) * p.meanDiameter);
        QVERIFY(pairs.size() > proto.record().contactSet.size());
        Real scale = 0;
        for (const PairImage& q : pairs)
            scale = std::max(scale, std::abs(proto.overlapRate(p, proto.record(), q).second));
        QVERIFY(scale > 0);
        for (const PairImage& q : pairs) {
            const Real rate = proto.overlapRate(p, proto.record(), q).second;
            const Real fd = (proto.overlapRate(ahead, proto.record(), q).first -
                             proto.overlapRate(behind, proto.record(), q).first) /
                            Real(2 * h);
            QVERIFY2(std::abs(rate - fd) <= Real(1e-8) * scale,
                     qPrintable(QString("%1 %2").arg(double(rate)).arg(double(fd))));
        }
    }

    // A state reached by a step is observed with the factorization its minimization ended with
    // (chord steps on the previous state's factorization, then one factorization at the final
    // state, kept by the protocol). Its record equals that of the same state analysed by a new
    // protocol, which searches the contacts and factors again: the moduli, stress and motion
    // field to 1e-12 relative, in all five deformations.
    void reusedFactorizationGivesTheSameRecord_data() { constraintsAreKept_data(); }
    void reusedFactorizationGivesTheSameRecord() {
        const ProtocolSpec spec = fetchedSpec();
        QuasistaticProtocol<Real> proto(fixtures::jammed(1e-3), spec);
        for (int k = 0; k < 3; ++k) {
            const StateRecord<Real> r = proto.step(1e-5);
            QVERIFY(proto.knownResponse(proto.state()) != nullptr);
            const QuasistaticProtocol<Real> fresh(proto.state(), r, spec);
            QVERIFY(fresh.knownResponse(proto.state()) == nullptr);
            MinimizationReport report;
            report.status = r.status;
            const StateRecord<Real> again = fresh.analyze(proto.state(), report);
            QCOMPARE(QString::fromStdString(again.network), QString::fromStdString(r.network));
            QCOMPARE(again.stable, r.stable);
            const auto close = [](Real a, Real b) {
                return std::abs(a - b) <= Real(1e-12) * std::max(std::abs(a), std::abs(b));
            };
            QVERIFY(close(again.modulus, r.modulus));
            QVERIFY(close(again.modulusAffine, r.modulusAffine));
            QVERIFY(close(again.stress, r.stress));
            QVERIFY(close(again.boxRate, r.boxRate));
            QVERIFY((again.motion - r.motion).cwiseAbs().maxCoeff() <=
                    Real(1e-12) * r.motion.cwiseAbs().maxCoeff());
        }
    }

    // Lees-Edwards consistency: the affine shear map by +g then -g returns the state, and the
    // packing's energy does not depend on where the box is cut.
    void shearMapIsLeesEdwardsConsistent() {
        Packing<Real> p = fixtures::jammed(1e-3);
        const Vector<Real> before = p.positions;
        const Real u0 = Interaction<Real>().energy(p);
        applyAffineStrain(p, Strain::Shear, Real(0.37));
        applyAffineStrain(p, Strain::Shear, Real(-0.37));
        QVERIFY((p.positions - before).cwiseAbs().maxCoeff() < 1e-17);
        QCOMPARE(p.box.gamma, Real(0));
        // A full unit of Lees-Edwards strain maps the lattice onto itself.
        Packing<Real> q = fixtures::jammed(1e-3);
        applyAffineStrain(q, Strain::Shear, Real(1));
        const Real u1 = Interaction<Real>().energy(q);
        QVERIFY(std::abs(u1 / u0 - 1) > 1e-6); // the disks moved affinely: not the same state
        Packing<Real> r = fixtures::jammed(1e-3);
        r.box.gamma = 1; // same disks, lattice vector a2 shifted by a1: the same periodic system
        QVERIFY(std::abs(Interaction<Real>().energy(r) / u0 - 1) < 1e-15);
    }

    // Between contact changes the minimized state after a step dq is the linear-response
    // prediction (affine map + dq dr/dq, and dq dA/dq at fixed p) up to O(dq^2): halving dq
    // quarters the deviation.
    void linearResponsePredictsTheNextStep_data() { constraintsAreKept_data(); }
    void linearResponsePredictsTheNextStep() {
        QFETCH(int, protocol);
        QFETCH(int, ensemble);
        const ProtocolSpec s =
            fixtures::spec(Protocol(protocol), Ensemble(ensemble),
                           Ensemble(ensemble) == Ensemble::FixedPressure ? 1e-3 : 0);
        QuasistaticProtocol<Real> proto(fixtures::jammed(1e-3), s);
        Real previous = 0;
        for (int k = 0; k < 3; ++k) {
            const double dq = 4e-5 / (1 << k);
            MinimizationReport rep;
            const Packing<Real> next = proto.stepFrom(proto.state(), dq, &rep);
            QVERIFY(rep.converged());
            const StateRecord<Real> rn = proto.analyze(next, rep);
            QCOMPARE(QString::fromStdString(rn.network),
                     QString::fromStdString(proto.record().network));
            const Packing<Real> guess = proto.predict(proto.state(), proto.record(), dq);
            const Real dev = maxDeviation(guess, next, proto.record(), rn);
            const Real moved = Real(dq) * proto.record().motion.cwiseAbs().maxCoeff();
            QVERIFY2(dev < 1e-2 * moved,
                     qPrintable(QString("%1 vs %2").arg(double(dev)).arg(double(moved))));
            if (k > 0)
                QVERIFY2(dev < 0.3 * previous,
                         qPrintable(QString("%1 -> %2").arg(double(previous)).arg(double(dev))));
            previous = dev;
        }
    }

    // Point changes only: the crystal under polydispersity strain (paper Sec. III F) loses
    // contacts one by one; reversing the strain retraces the path and returns to the start.
    void reversalAcrossPointChangesRetraces() {
        CrystalSpec c;
        c.phi = 0.92;
        const Packing<Real> crystal = hexagonalCrystal<Real>(c);
        QuasistaticProtocol<Real> proto(
            crystal, fixtures::spec(Protocol::Polydispersity, Ensemble::FixedPhi));
        const Packing<Real> start = proto.state();
        const StateRecord<Real> r0 = proto.record();
        const RunResult<Real> forward = runStrain(proto, fixtures::run(0.05, 1e-3));
        QVERIFY(forward.events.size() >= 3);
        for (const auto& e : forward.events)
            QCOMPARE(QString::fromStdString(toString(e.type)), QString("point"));
        const RunResult<Real> back = runStrain(proto, fixtures::run(0.0, 1e-3));
        QCOMPARE(back.events.size(), forward.events.size());
        QCOMPARE(QString::fromStdString(proto.record().network),
                 QString::fromStdString(r0.network));
        QVERIFY(maxDeviation(start, proto.state(), r0, proto.record()) < 1e-12);
    }

    // Every accepted state keeps its factorization at hand for the next step, whose chord steps
    // start from it (without it the step falls back to FIRE): the trials that locate the changes
    // of a step, each with its own factorization, must not push the step's end out of the cache.
    // Steps of 1e-2 on the crystal hold several point changes each.
    void acceptedStatesKeepTheirFactorization() {
        CrystalSpec c;
        c.phi = 0.92;
        QuasistaticProtocol<Real> proto(
            hexagonalCrystal<Real>(c),
            fixtures::spec(Protocol::Polydispersity, Ensemble::FixedPhi));
        int missing = 0;
        RunCallbacks<Real> callbacks;
        callbacks.onStep = [&](const StateRecord<Real>&, const Packing<Real>& state) {
            missing += proto.knownResponse(state) ? 0 : 1;
        };
        const RunResult<Real> r = runStrain(proto, fixtures::run(0.05, 1e-2), callbacks);
        std::map<int, int> perStep;
        for (const auto& e : r.events)
            ++perStep[e.stepIndex];
        int most = 0;
        for (const auto& [step, count] : perStep)
            most = std::max(most, count);
        QVERIFY2(most >= 2, qPrintable(QString::number(most)));
        QCOMPARE(missing, 0);
    }

    // Across a jump change the path is not retraced: back at the start the disks are elsewhere.
    void reversalAcrossAJumpDoesNotRetrace() {
        QuasistaticProtocol<Real> proto(fixtures::jammed(1e-3),
                                        fixtures::spec(Protocol::Shear, Ensemble::FixedPhi));
        const Packing<Real> start = proto.state();
        const StateRecord<Real> r0 = proto.record();
        const RunResult<Real> forward = runStrain(proto, fixtures::run(0.006, 2e-4));
        QCOMPARE(int(forward.events.size()), 1);
        QCOMPARE(QString::fromStdString(toString(forward.events[0].type)), QString("jump"));
        runStrain(proto, fixtures::run(0.0, 2e-4));
        QVERIFY(proto.record().network != r0.network);
        QVERIFY(maxDeviation(start, proto.state(), r0, proto.record()) > 1e-3);
        // The energy after the round trip is lower: the jump went to a deeper minimum.
        QVERIFY(proto.record().energy < r0.energy);
    }

    void badProtocolsAreRejected() {
        const Packing<Real>& p = fixtures::jammed(1e-3);
        QVERIFY_THROWS_EXCEPTION(
            BadInput, QuasistaticProtocol<Real>(
                          p, fixtures::spec(Protocol::Compression, Ensemble::FixedPressure, 1e-3)));
        QVERIFY_THROWS_EXCEPTION(
            BadInput, QuasistaticProtocol<Real>(
                          p, fixtures::spec(Protocol::Shear, Ensemble::FixedPressure, 0)));
        // A polydispersity step that makes a diameter negative is a clear error, not a crash.
        QuasistaticProtocol<Real> poly(
            p, fixtures::spec(Protocol::Polydispersity, Ensemble::FixedPhi));
        QVERIFY_THROWS_EXCEPTION(BadInput, poly.step(3.0));
        QVERIFY_THROWS_EXCEPTION(BadInput, parseProtocol("twist"));
    }
};

QTEST_APPLESS_MAIN(TestProtocols)
#include "test_protocols.moc"
