// The jamming generator against its promise (core/generation/JammingGenerator.hpp): for a target
// pressure the final state, after its last minimization and in its own precision, has
// |p - p_t| <= 1e-3 p_t and is jammed, down to p_t = 1e-8 and for every exponent alpha > 1.
//
// Every check measures the returned packing independently (observables/Measurement.hpp), not the
// generator's own report. The cases are those of issue 11: before the fix, N = 64 at p_t = 1e-7
// came back with p = 0 and every disk a rattler for seeds 1-3, at 1e-8 for all four seeds;
// N = 64, seed 2 at 1e-6 gave 7.4e-7 and N = 256, seed 1 at 1e-5 gave 9.1e-6, each with status
// "converged"; alpha = 1.5 never finished.
#include "Error.hpp"
#include "generation/JammingGenerator.hpp"
#include "observables/Measurement.hpp"
#include <QtTest>

using namespace jamscope;

namespace {

JammingSpec pressureSpec(int n, double pressure, std::uint64_t seed, double alpha = 2) {
    JammingSpec s;
    s.n = n;
    s.pressure = pressure;
    s.seed = seed;
    s.alpha = alpha;
    return s;
}

QString text(MinimizationStatus s) {
    return QString::fromStdString(toString(s));
}

// The measured pressure is within the generator's relative tolerance, the packing jammed (a
// backbone of N_c >= N_c^iso contacts, not N rattlers) and stable; the generator says so too.
template <class Real>
void checkOnTarget(const JammingResult<Real>& r, double target) {
    const Measurement<Real> m = measure(r.packing);
    const double p = static_cast<double>(m.pressure);
    QVERIFY2(std::abs(p / target - 1) <= 1e-3,
             qPrintable(QString("p = %1 for p_t = %2").arg(p, 0, 'g', 10).arg(target)));
    QVERIFY2(m.jamming != Jamming::Unjammed,
             qPrintable(QString("%1 rattlers of %2").arg(m.rattlers).arg(m.N)));
    QVERIFY(m.rattlers < m.N);
    QVERIFY(m.contacts >= m.contactsIso);
    QVERIFY(m.stable);
    QVERIFY(std::abs(r.pressure / p - 1) < 1e-9);
}

} // namespace

class TestGeneration : public QObject {
    Q_OBJECT
private slots:
    void lowPressuresAreReached_data() {
        QTest::addColumn<int>("n");
        QTest::addColumn<int>("seed");
        QTest::addColumn<double>("pressure");
        for (int seed = 1; seed <= 4; ++seed)
            for (double p : {1e-7, 1e-8})
                QTest::addRow("N=64 seed %d p=%g", seed, p) << 64 << seed << p;
        QTest::newRow("N=64 seed 2 p=1e-6") << 64 << 2 << 1e-6;
        QTest::newRow("N=256 seed 1 p=1e-5") << 256 << 1 << 1e-5;
    }
    // The final polish converges (long double reaches 1e-14 at these N) without moving p off the
    // target: intermediate states are relaxed to 1e-4 p_t per disk and the enthalpy at p_t ends
    // the compression.
    void lowPressuresAreReached() {
        QFETCH(int, n);
        QFETCH(int, seed);
        QFETCH(double, pressure);
        const auto r = generateJammed<long double>(pressureSpec(n, pressure, seed));
        QCOMPARE(text(r.report.status), text(MinimizationStatus::Converged));
        QVERIFY(measure(r.packing).forceBalance < 1e-14L);
        checkOnTarget(r, pressure);
    }

    // Double as well: the check is made in the final precision.
    void targetHoldsInDouble() {
        const auto r = generateJammed<double>(pressureSpec(64, 1e-7, 1));
        checkOnTarget(r, 1e-7);
    }

    // A target the precision cannot resolve is reported as missed, not as reached: at p = 1e-14
    // the overlaps of N = 16 (about p <sigma> for alpha = 2) are a few rounding units eps L ~
    // 1e-15 of double positions, so the enthalpy relaxation at p_t ends a few per cent off
    // (targetReached false: the CLI's exit 3). Long double, 2048 times finer, meets 1e-3.
    void unresolvedTargetIsReportedMissed() {
        const auto d = generateJammed<double>(pressureSpec(16, 1e-14, 1));
        QVERIFY(!d.targetReached);
        const double miss = std::abs(d.pressure / 1e-14 - 1);
        QVERIFY2(miss > 1e-3 && miss < 0.2, qPrintable(QString::number(d.pressure)));
        const auto l = generateJammed<long double>(pressureSpec(16, 1e-14, 1));
        QVERIFY(l.targetReached);
        checkOnTarget(l, 1e-14);
    }

    void everyExponentAboveOne_data() {
        QTest::addColumn<int>("n");
        QTest::addColumn<double>("alpha");
        QTest::newRow("N=16 alpha=1.5") << 16 << 1.5;
        QTest::newRow("N=64 alpha=1.5") << 64 << 1.5;
        QTest::newRow("N=16 alpha=1.8") << 16 << 1.8;
        QTest::newRow("N=16 alpha=2") << 16 << 2.0;
        QTest::newRow("N=16 alpha=2.5") << 16 << 2.5;
        QTest::newRow("N=16 alpha=3") << 16 << 3.0;
        QTest::newRow("N=64 alpha=3") << 64 << 3.0;
    }
    // alpha < 2 (x^(alpha-2) diverges at zero overlap) used to hang in the compression. Every
    // exponent now ends on target, with the force balance converged or at the rounding floor the
    // stiffness of weak contacts sets for alpha < 2 (reported, and far below p_t).
    void everyExponentAboveOne() {
        QFETCH(int, n);
        QFETCH(double, alpha);
        const auto r = generateJammed<long double>(pressureSpec(n, 1e-4, 1, alpha));
        checkOnTarget(r, 1e-4);
        QCOMPARE(double(r.packing.alpha), alpha);
        const double balance = static_cast<double>(measure(r.packing).forceBalance);
        if (alpha >= 2) {
            QCOMPARE(text(r.report.status), text(MinimizationStatus::Converged));
            QVERIFY(balance < 1e-14);
        } else {
            QVERIFY(r.report.converged() || r.report.status == MinimizationStatus::PrecisionFloor);
            QVERIFY2(balance <= r.report.floorEstimate && balance < 1e-10 * n,
                     qPrintable(QString("%1 > %2").arg(balance).arg(r.report.floorEstimate)));
        }
    }

    // A pressure whose overlaps p^(1/(alpha-1)) the positions cannot resolve is refused with the
    // reason; one a little higher works.
    void unresolvableOverlapsAreRefused() {
        try {
            generateJammed<long double>(pressureSpec(16, 1e-4, 1, 1.2));
            QFAIL("alpha = 1.2 at p = 1e-4 (overlaps 1e-20) was accepted");
        } catch (const BadInput& e) {
            QVERIFY2(QString(e.what()).contains("overlaps"), e.what());
        }
        const auto r = generateJammed<long double>(pressureSpec(16, 1e-2, 1, 1.2));
        checkOnTarget(r, 1e-2);
    }
};

QTEST_APPLESS_MAIN(TestGeneration)
#include "test_generation.moc"
