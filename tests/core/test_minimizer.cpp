// Minimization and the jamming generator: the paper's stopping rule sum_i |f_i| < 1e-14 (Sec. II),
// the precision floors of DESIGN.md section 2, and every failure reported as a status.
#include "Error.hpp"
#include "RandomStart.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "generation/JammingGenerator.hpp"
#include "minimization/Minimizer.hpp"
#include "minimization/NewtonPolish.hpp"
#include "observables/Measurement.hpp"
#include "packing/ContactNetwork.hpp"
#include <QtTest>
#include <random>

using namespace jamscope;
using jamscope::fixtures::randomBidisperse;

namespace {
QString name(MinimizationStatus s) {
    return QString::fromStdString(toString(s));
}

JammingSpec pressureSpec(int n, double p, std::uint64_t seed) {
    JammingSpec s;
    s.n = n;
    s.pressure = p;
    s.seed = seed;
    return s;
}
// Every coordinate displaced by a uniform amount in [-amplitude, amplitude] (fixed seed).
Packing<double> displaced(Packing<double> p, double amplitude, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    for (int k = 0; k < p.positions.size(); ++k)
        p.positions[k] += u(rng);
    return p;
}

// minimize() to the paper's tolerance, which double cannot reach at N >= 256.
MinimizationReport minimizeToPaperTolerance(Packing<double>& p) {
    MinimizerSettings s;
    s.tolerance = 1e-14;
    return minimize(p, s);
}

} // namespace

class TestMinimizer : public QObject {
    Q_OBJECT
private slots:
    // A packing generated at p = 1e-4 is jammed (N_c >= N_c^iso), in force balance below the
    // tolerance, and at the target pressure within the generator's relative tolerance of 1e-3.
    void jammedAtTargetPressure_data() {
        QTest::addColumn<int>("n");
        QTest::addColumn<bool>("extended");
        QTest::newRow("N=16 double") << 16 << false;
        QTest::newRow("N=64 long") << 64 << true;
        QTest::newRow("N=128 long") << 128 << true;
    }
    void jammedAtTargetPressure() {
        QFETCH(int, n);
        QFETCH(bool, extended);
        auto check = [&](auto zero) {
            using Real = decltype(zero);
            const JammingResult<Real> r = generateJammed<Real>(pressureSpec(n, 1e-4, 11));
            QCOMPARE(name(r.report.status), name(MinimizationStatus::Converged));
            const Measurement<Real> m = measure(r.packing);
            QVERIFY2(m.forceBalance < 1e-14, std::to_string(double(m.forceBalance)).c_str());
            QVERIFY(m.contacts >= m.contactsIso);
            QVERIFY(m.contactsIso > 0);
            QVERIFY(m.jamming != Jamming::Unjammed);
            QVERIFY(std::abs(double(m.pressure) / 1e-4 - 1) < 1e-3);
            QVERIFY(m.stable);
            // Disordered packings jam near phi_J = 0.81-0.84 (paper Sec. II).
            QVERIFY(m.phi > 0.78 && m.phi < 0.87);
        };
        if (extended)
            check(0.0L);
        else
            check(0.0);
    }

    // The paper's tolerance at N = 256 needs the extended type (DESIGN.md section 2): long double
    // reaches it, double stops at its floor N L eps / 2 with the status saying so.
    void extendedPrecisionReachesPaperToleranceAt256() {
        const auto lr = generateJammed<long double>(pressureSpec(256, 1e-4, 7));
        QCOMPARE(name(lr.report.status), name(MinimizationStatus::Converged));
        const auto m = measure(lr.packing);
        QVERIFY2(m.forceBalance < 1e-14, std::to_string(double(m.forceBalance)).c_str());

        const auto dr = generateJammed<double>(pressureSpec(256, 1e-4, 7));
        QCOMPARE(name(dr.report.status), name(MinimizationStatus::PrecisionFloor));
        QVERIFY(dr.report.forceBalance > 1e-14);
        QVERIFY(dr.report.forceBalance < 100 * dr.report.floorEstimate);
    }

    // In double the paper's 1e-14 is below the floor at N = 256: re-minimizing a slightly
    // displaced packing stops at the floor in a few Newton steps, with the status saying so,
    // rather than after FIRE has waited out its stall rule (20 000 steps).
    void doubleStopsAtItsFloorWithoutStalling() {
        Packing<double> p =
            displaced(generateJammed<double>(pressureSpec(256, 1e-4, 7)).packing, 1e-6, 3);
        const MinimizationReport r = minimizeToPaperTolerance(p);
        QCOMPARE(name(r.status), name(MinimizationStatus::PrecisionFloor));
        QVERIFY(r.forceBalance < 100 * r.floorEstimate);
        QVERIFY2(r.fireSteps < 2000, qPrintable(QString::number(r.fireSteps)));
        // The polish alone, from states at its floor: rounding makes its progress slow, which
        // is the floor, not a saddle or a ghost ("unstable" would send FIRE on).
        for (const double shift : {0.0, 1e-13, 1e-12}) {
            Packing<double> q = displaced(p, shift, 4);
            Interaction<double> interaction;
            const MinimizationReport polish =
                NewtonPolish<double>(Ensemble::FixedPhi, 0).run(q, interaction, 1e-14, 50);
            QCOMPARE(name(polish.status), name(MinimizationStatus::PrecisionFloor));
        }
    }

    // From a perturbed N = 1024 packing the polish fails at FIRE's hand-over (the contact set is
    // not yet the minimum's), and FIRE must simply go on: a saddle escape there (a push along
    // the softest mode of an unbalanced state) undid its progress, 43 000 FIRE steps instead of
    // about 1 000.
    void perturbedLargePackingNeedsNoSaddleEscape() {
        Packing<double> p =
            displaced(generateJammed<double>(pressureSpec(1024, 1e-4, 1)).packing, 1e-3, 12345);
        const MinimizationReport r = minimizeToPaperTolerance(p);
        QCOMPARE(name(r.status), name(MinimizationStatus::PrecisionFloor));
        QVERIFY2(r.fireSteps < 3000, qPrintable(QString::number(r.fireSteps)));
    }

    // The Newton polish converges quadratically near a minimum: from a FIRE state at
    // sum|f| ~ 1e-7 N, a handful of steps reach the long-double floor.
    void newtonPolishConvergesQuadratically() {
        auto r = generateJammed<long double>(pressureSpec(64, 1e-3, 5));
        Packing<long double> p = r.packing;
        // Perturb the minimum slightly, then FIRE back to a coarse level.
        std::mt19937_64 rng(3);
        for (int i = 0; i < p.positions.size(); ++i)
            p.positions[i] += 1e-6L * ((rng() >> 11) * 0x1.0p-53L - 0.5L);
        Interaction<long double> interaction;
        const auto coarse = FireMinimizer<long double>().run(p, interaction, 64 * 1e-7, 1000000);
        QCOMPARE(name(coarse.status), name(MinimizationStatus::Converged));
        const auto fine = NewtonPolish<long double>().run(p, interaction, 1e-15, 8);
        QCOMPARE(name(fine.status), name(MinimizationStatus::Converged));
        QVERIFY(fine.newtonSteps <= 4);
        QVERIFY(fine.forceBalance < 1e-15);
        // It returns to the same minimum, the same contact network.
        QCOMPARE(QString::fromStdString(measure(p).network),
                 QString::fromStdString(measure(r.packing).network));
    }

    // From a random start (overlaps up to complete), minimize() reaches the paper's 1e-14 in
    // long double and stops at the floor in double (N L eps / 2 = 5.7e-14 at N = 64), each with
    // the status that says so, in a stable jammed minimum; with the FIRE of 2006 and the default
    // hand-over, and with FIRE 2.0 (Guenole et al. 2020) and a hand-over 1e4 times earlier.
    void randomStartReachesTheToleranceInBothPrecisions_data() {
        QTest::addColumn<bool>("fire2");
        QTest::newRow("FIRE") << false;
        QTest::newRow("FIRE 2.0, early Newton") << true;
    }
    void randomStartReachesTheToleranceInBothPrecisions() {
        QFETCH(bool, fire2);
        auto check = [fire2](auto zero, MinimizationStatus expected) {
            using Real = decltype(zero);
            Packing<Real> p = randomBidisperse<Real>(64, 5);
            MinimizerSettings s;
            s.tolerance = 1e-14;
            if (fire2) {
                s.fire = FireParameters::fire2();
                s.newtonSwitch = 1e-3;
            }
            const MinimizationReport r = minimize(p, s);
            QCOMPARE(name(r.status), name(expected));
            const Measurement<Real> m = measure(p);
            QVERIFY(m.stable && m.jamming != Jamming::Unjammed);
            if (expected == MinimizationStatus::Converged)
                QVERIFY(m.forceBalance < 1e-14);
            else
                QVERIFY(m.forceBalance < 100 * r.floorEstimate && r.forceBalance > 1e-14);
        };
        check(0.0L, MinimizationStatus::Converged);
        check(0.0, MinimizationStatus::PrecisionFloor);
    }

    // FIRE alone and FIRE + Newton find the same minimum from the same start.
    void fireAloneAgreesWithPolish() {
        auto r = generateJammed<double>(pressureSpec(32, 1e-3, 9));
        Packing<double> a = r.packing, b = r.packing;
        applyShift(a);
        applyShift(b);
        MinimizerSettings fireOnly;
        fireOnly.useNewton = false;
        fireOnly.tolerance = 1e-12;
        const auto ra = minimize(a, fireOnly);
        MinimizerSettings polished;
        polished.tolerance = 1e-13; // double's floor at N = 32 is ~2e-14 (DESIGN.md section 2)
        const auto rb = minimize(b, polished);
        QCOMPARE(name(ra.status), name(MinimizationStatus::Converged));
        QCOMPARE(name(rb.status), name(MinimizationStatus::Converged));
        QVERIFY(rb.fireSteps < ra.fireSteps);
        // Same minimum up to a global translation (Newton holds one disk, FIRE does not), and
        // rattlers, which are free: the positions agree to about sum|f| / lowest stiffness.
        const ContactNetwork<double> net(b.size(), Interaction<double>().contacts(b));
        QCOMPARE(
            QString::fromStdString(net.identity()),
            QString::fromStdString(
                ContactNetwork<double>(a.size(), Interaction<double>().contacts(a)).identity()));
        Vector<double> dev = a.positions - b.positions;
        Vec2<double> mean = Vec2<double>::Zero();
        for (int i = 0; i < b.size(); ++i)
            if (!net.isRattler(i))
                mean += dev.segment<2>(2 * i) / net.nonRattlerCount();
        double worst = 0;
        for (int i = 0; i < b.size(); ++i)
            if (!net.isRattler(i))
                worst = std::max(worst, (dev.segment<2>(2 * i) - mean).norm());
        QVERIFY2(worst < 1e-8, std::to_string(worst).c_str());
    }

    void statusIsNeverSilent() {
        CrystalSpec c;
        auto p = hexagonalCrystal<double>(c);
        std::mt19937_64 rng(1);
        for (int i = 0; i < p.positions.size(); ++i)
            p.positions[i] += 0.05 * ((rng() >> 11) * 0x1.0p-53 - 0.5);
        MinimizerSettings s;
        s.maxFireSteps = 3;
        s.useNewton = false;
        Packing<double> q = p;
        QCOMPARE(name(minimize(q, s).status), name(MinimizationStatus::IterationLimit));
        std::atomic<bool> cancel{true};
        s = {};
        s.cancel = &cancel;
        q = p;
        QCOMPARE(name(minimize(q, s).status), name(MinimizationStatus::Cancelled));
    }

    void generatorIsReproducibleAndSeeded() {
        const auto a = generateJammed<double>(pressureSpec(32, 1e-3, 21));
        const auto b = generateJammed<double>(pressureSpec(32, 1e-3, 21));
        const auto c = generateJammed<double>(pressureSpec(32, 1e-3, 22));
        QVERIFY(a.packing.positions == b.packing.positions);
        QVERIFY(a.packing.delta == b.packing.delta);
        QVERIFY(a.packing.positions != c.packing.positions);
        // Sum delta = 0 and delta in [-1/2, 1/2] (DESIGN.md section 1).
        QVERIFY(std::abs(a.packing.delta.sum()) < 1e-14);
        QVERIFY(a.packing.delta.cwiseAbs().maxCoeff() <= 0.5 + 1e-15);
        QCOMPARE(a.packing.seed, std::uint64_t(21));
    }

    void targetPackingFraction() {
        JammingSpec s;
        s.n = 32;
        s.phi = 0.86;
        s.seed = 4;
        const auto r = generateJammed<long double>(s);
        QVERIFY(std::abs(r.packing.packingFraction() - 0.86L) < 1e-12L);
        QVERIFY(r.report.converged());
        QVERIFY(r.pressure > 0);
    }

    void badSpecsAreRejected() {
        JammingSpec s;
        s.phi = 0.85;
        s.n = 0;
        QVERIFY_THROWS_EXCEPTION(BadInput, generateJammed<double>(s));
        s.n = 16;
        s.eta = std::nan("");
        QVERIFY_THROWS_EXCEPTION(BadInput, generateJammed<double>(s));
        s.eta = 2.5; // makes 1 + eta delta <= 0 for delta near -1/2
        QVERIFY_THROWS_EXCEPTION(BadInput, generateJammed<double>(s));
        s.eta = 0.2;
        s.pressure = 1e-4; // both targets
        QVERIFY_THROWS_EXCEPTION(BadInput, generateJammed<double>(s));
    }

private:
    static void applyShift(Packing<double>& p) {
        std::mt19937_64 rng(17);
        for (int i = 0; i < p.positions.size(); ++i)
            p.positions[i] += 1e-4 * ((rng() >> 11) * 0x1.0p-53 - 0.5);
    }
};

QTEST_APPLESS_MAIN(TestMinimizer)
#include "test_minimizer.moc"
