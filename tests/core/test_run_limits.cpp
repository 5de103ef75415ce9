// The limits of a strain run (protocols/StrainRun.hpp; issue 11, item 17): a step that cannot
// change the strain at the precision in use is refused before the first step, and a run ends at
// its target, not a step before, however small the step.
#include "ProtocolFixtures.hpp"
#include <QtTest>
#include <cfloat>
#include <limits>

using namespace jamscope;
using fixtures::Real;

class TestRunLimits : public QObject {
    Q_OBJECT
private slots:
    // At |q| = 100 doubles are 2^-46 = 1.42e-14 apart and long doubles 2^-57 = 6.9e-18: a step
    // must exceed half of that, whichever of the start and the target is larger.
    void aStepMustChangeTheStrain() {
        const int dbl = std::numeric_limits<double>::digits;
        const int ld = std::numeric_limits<long double>::digits;
        RunSettings r = fixtures::run(100.001, 1e-15);
        QVERIFY_THROWS_EXCEPTION(BadInput, r.validate(100, dbl));
        QVERIFY_THROWS_NO_EXCEPTION(r.validate(100, ld));
        r.step = std::ldexp(1.0, -47); // exactly half the spacing: q + step rounds back to q
        QVERIFY_THROWS_EXCEPTION(BadInput, r.validate(100, dbl));
        r.step = std::nextafter(std::ldexp(1.0, -47), 1.0);
        QVERIFY_THROWS_NO_EXCEPTION(r.validate(100, dbl));
        r.target = -200; // the larger |q| decides
        QVERIFY_THROWS_EXCEPTION(BadInput, r.validate(0, dbl));
        r = fixtures::run(1e-290, 1e-300); // tiny strains resolve tiny steps
        QVERIFY_THROWS_NO_EXCEPTION(r.validate(0, dbl));
        r.target = 1e-11; // but not at 1e-11, where doubles are 1.6e-27 apart
        QVERIFY_THROWS_EXCEPTION(BadInput, r.validate(0, dbl));
        r.step = 0;
        QVERIFY_THROWS_EXCEPTION(BadInput, r.validate(0, dbl));
    }

    // The last step goes to the target: 100 steps of 1e-15 end at 1e-13 (the old end tolerance
    // of 1e-15 stopped a step short, at 9.9e-14), forwards and backwards.
    void theRunEndsAtTheTarget_data() {
        QTest::addColumn<double>("to");
        QTest::newRow("forwards") << 1e-13;
        QTest::newRow("backwards") << -1e-13;
    }
    void theRunEndsAtTheTarget() {
        QFETCH(double, to);
        QuasistaticProtocol<Real> protocol(fixtures::jammed(1e-3),
                                           fixtures::spec(Protocol::Shear, Ensemble::FixedPhi));
        const RunResult<Real> r = runStrain(protocol, fixtures::run(to, 1e-15));
        QVERIFY(r.stopReason.empty());
        QCOMPARE(r.records.size(), std::size_t(101));
        QVERIFY(std::abs(r.records.back().strain - to) <= DBL_EPSILON * std::abs(to));
    }

    // Runs through the run's own check: a step below the resolution never starts.
    void runStrainRefusesAStepThatCannotChangeTheStrain() {
        Packing<Real> p = fixtures::jammed(1e-3);
        p.box.gamma = 1e6;
        QuasistaticProtocol<double> protocol(convertPacking<double>(p),
                                             fixtures::spec(Protocol::Shear, Ensemble::FixedPhi));
        QVERIFY_THROWS_EXCEPTION(BadInput, runStrain(protocol, fixtures::run(1e6 + 1, 1e-11)));
    }
};

QTEST_APPLESS_MAIN(TestRunLimits)
#include "test_run_limits.moc"
