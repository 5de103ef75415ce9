// The pair potential and the interaction of a packing against finite differences: PowerLawRepulsion
// derivatives, forces = -dU/dr, the sparse Hessian = d(-f)/dr, and U = the brute-force pair sum.
// Every finite difference carries its own error bound (Fixtures.hpp): truncation estimated by
// Richardson from steps h and 2h, plus rounding noise/h with noise a bound on the error of one
// evaluation. Each check also asserts that this bound is far below the value it tests, so a wrong
// formula (a missing term, a wrong sign or factor) cannot pass.
#include "Fixtures.hpp"
#include <QtTest>

using namespace jamscope;
using namespace jamscope::fixtures;

namespace {

// Steps near the optimum for a central first difference, h ~ eps^(1/3) times the length scale.
template <class Real>
Real firstStep() {
    return std::cbrt(eps<Real>());
}

// The finite-difference bound must be below this fraction of the value's scale.
template <class Real>
Real tight() {
    return sizeof(Real) == sizeof(double) ? Real(1e-6) : Real(1e-8);
}

template <class Real>
void checkPairTerms(Real alpha, Real x, Real sigma) {
    const PowerLawRepulsion<Real> v(alpha);
    const Real r = sigma * (Real(1) - x);
    const PairTerms<Real> t = v.evaluate(r, sigma);
    const Real e = eps<Real>();
    // Closed form: r = sigma (1 - x) is rounded by eps r, which moves the overlap by eps/x
    // relative, and U by alpha times that; the power costs a few eps more.
    const Real closedTol = e * t.u * (alpha * (Real(2) / x + Real(2)) + Real(8));
    JS_VERIFY_CLOSE(t.u, std::pow(x, alpha) / alpha, closedTol);
    JS_VERIFY_CLOSE(v.energy(r, sigma), t.u, Real(16) * e * t.u);

    const Real h = firstStep<Real>() * sigma * x; // stays inside the contact, |h| << x sigma
    // One evaluation of F(r, sigma) is off by a few eps |F| plus the rounding of r + h or
    // sigma + h (eps r) times the next derivative.
    auto noise = [&](Real value, Real slope) {
        return e * (Real(8) * std::abs(value) + Real(2) * std::abs(slope) * sigma);
    };
    struct Case {
        const char* name;
        Real analytic;
        bool inR; // differentiate in r (else in sigma)
        Real PairTerms<Real>::*of;
        Real slope; // size of the derivative of the differenced quantity
    };
    const Case cases[] = {
        {"ur = dU/dr", t.ur, true, &PairTerms<Real>::u, t.ur},
        {"urr = d ur/dr", t.urr, true, &PairTerms<Real>::ur, t.urr},
        {"us = dU/dsigma", t.us, false, &PairTerms<Real>::u, t.us},
        {"uss = d us/dsigma", t.uss, false, &PairTerms<Real>::us, t.uss},
        {"urs = d ur/dsigma", t.urs, false, &PairTerms<Real>::ur, t.urs},
        {"urs = d us/dr", t.urs, true, &PairTerms<Real>::us, t.urs},
    };
    for (const Case& c : cases) {
        auto f = [&](Real dq) {
            const PairTerms<Real> s = c.inR ? v.evaluate(r + dq, sigma) : v.evaluate(r, sigma + dq);
            return s.*(c.of);
        };
        const Difference<Real> d = firstDifference<Real>(f, h, noise(t.*(c.of), c.slope));
        QVERIFY2(within(c.analytic, d.value, d.tolerance),
                 describe(c.name, c.analytic, d.value, d.tolerance).constData());
        JS_VERIFY_MEANINGFUL(d.tolerance, std::abs(c.analytic), tight<Real>());
    }
    // No interaction at and beyond contact.
    for (Real rr : {sigma, sigma * Real(1.0001), Real(2) * sigma}) {
        const PairTerms<Real> z = v.evaluate(rr, sigma);
        QVERIFY(z.u == 0 && z.ur == 0 && z.urr == 0 && z.us == 0 && z.uss == 0 && z.urs == 0);
        QCOMPARE(v.energy(rr, sigma), Real(0));
    }
}

// Random overlapping disks; minGap keeps every pair image 0.01 away from r = sigma so that steps
// of 1e-5 never change the contact set.
template <class Real>
Packing<Real> configuration() {
    QFETCH(double, alpha);
    QFETCH(double, aspect);
    QFETCH(double, gamma);
    QFETCH(int, n);
    QFETCH(int, seed);
    RandomSpec s;
    s.n = n;
    s.phi = 0.95;
    s.eta = 0.3;
    s.alpha = alpha;
    s.aspect = aspect;
    s.gamma = gamma;
    s.seed = std::uint64_t(seed);
    s.minGap = 0.01;
    return randomPacking<Real>(s);
}

template <class Real>
Vector<Real> forcesAt(const Packing<Real>& p) {
    Vector<Real> f;
    forcesOf(contactsOf(p), p.alpha, p.size(), f);
    return f;
}

template <class Real>
void checkForces() {
    const Packing<Real> p = configuration<Real>();
    Interaction<Real> interaction;
    Vector<Real> f;
    const Real u = interaction.forces(p, f);
    const auto contacts = interaction.contacts(p);
    const auto base = pairsOf(contacts);
    QVERIFY(contacts.size() >= std::size_t(p.size())); // many overlaps
    // forcesOf sums x^(alpha-1) x / alpha, energyOf x^alpha / alpha: a few eps per term apart.
    JS_VERIFY_CLOSE(u, interaction.energy(p), Real(4 * contacts.size() + 4) * eps<Real>() * u);
    const Real noise = energyNoise(p, contacts);
    const Real h = firstStep<Real>();
    bool sameContacts = true;
    for (int k = 0; k < 2 * p.size(); ++k) {
        auto energy = [&](Real dq) {
            Packing<Real> q = p;
            q.positions[k] += dq;
            sameContacts = sameContacts && pairsOf(interaction.contacts(q)) == base;
            return interaction.energy(q);
        };
        const Difference<Real> d = firstDifference<Real>(energy, h, noise);
        QVERIFY2(within(-f[k], d.value, d.tolerance),
                 (QByteArray("coordinate ") + QByteArray::number(k) + ": " +
                  describe("-f", -f[k], d.value, d.tolerance))
                     .constData());
        JS_VERIFY_MEANINGFUL(d.tolerance, f.cwiseAbs().maxCoeff(), tight<Real>());
    }
    QVERIFY(sameContacts);
    // Newton's third law: the forces sum to zero up to the rounding of the sum.
    Real scale = 0;
    for (const auto& c : contacts)
        scale += std::abs(PowerLawRepulsion<Real>(p.alpha).evaluate(c.r, c.sigma).ur);
    const Real tol = Real(4) * eps<Real>() * Real(contacts.size()) * scale;
    for (int a = 0; a < 2; ++a) {
        Real sum = 0;
        for (int i = 0; i < p.size(); ++i)
            sum += f[2 * i + a];
        JS_VERIFY_CLOSE(sum, Real(0), tol);
    }
}

template <class Real>
void checkHessian() {
    const Packing<Real> p = configuration<Real>();
    Interaction<Real> interaction;
    const Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic> H = interaction.hessian(p);
    const auto contacts = interaction.contacts(p);
    const auto base = pairsOf(contacts);
    const Real noise = forceNoise(p, contacts);
    const Real h = firstStep<Real>();
    const Real scale = H.cwiseAbs().maxCoeff();
    QVERIFY(scale > Real(0.1));
    bool sameContacts = true;
    for (int k = 0; k < 2 * p.size(); ++k) {
        auto gradient = [&](Real dq) -> Vector<Real> {
            Packing<Real> q = p;
            q.positions[k] += dq;
            sameContacts = sameContacts && pairsOf(contactsOf(q)) == base;
            return -forcesAt(q);
        };
        Vector<Real> value, tolerance;
        vectorDifference<Real>(gradient, h, noise, value, tolerance);
        for (int a = 0; a < 2 * p.size(); ++a)
            QVERIFY2(within(H(a, k), value[a], tolerance[a]),
                     (QByteArray("H(") + QByteArray::number(a) + "," + QByteArray::number(k) +
                      "): " + describe("H", H(a, k), value[a], tolerance[a]))
                         .constData());
        JS_VERIFY_MEANINGFUL(tolerance.maxCoeff(), scale, tight<Real>());
    }
    QVERIFY(sameContacts);
}

template <class Real>
void checkHessianSymmetry() {
    const Packing<Real> p = configuration<Real>();
    Interaction<Real> interaction;
    const SparseMatrix<Real> S = interaction.hessian(p);
    const Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic> H = S;
    QCOMPARE(int(H.rows()), 2 * p.size());
    // An entry is a sum of at most m contact blocks (m = most contacts of one disk); summing them
    // in another order changes it by at most m eps times the row's absolute sum. A row summed over
    // the disks for one Cartesian component vanishes (translation invariance) to the same level.
    std::vector<int> count(p.size(), 0);
    for (const auto& c : interaction.contacts(p)) {
        ++count[c.pair.i];
        ++count[c.pair.j];
    }
    const Real m = Real(*std::max_element(count.begin(), count.end()) + 1);
    for (int a = 0; a < H.rows(); ++a) {
        const Real rowScale = H.row(a).cwiseAbs().sum();
        const Real tol = Real(2) * m * eps<Real>() * rowScale;
        for (int b = 0; b < H.cols(); ++b)
            JS_VERIFY_CLOSE(H(a, b), H(b, a), tol);
        for (int comp = 0; comp < 2; ++comp) {
            Real sum = 0;
            for (int j = 0; j < p.size(); ++j)
                sum += H(a, 2 * j + comp);
            JS_VERIFY_CLOSE(sum, Real(0), tol);
        }
    }
}

template <class Real>
void checkBruteForceEnergy() {
    const Packing<Real> p = configuration<Real>();
    Interaction<Real> interaction;
    const auto contacts = interaction.contacts(p);
    const auto brute = bruteForcePairs(p, Real(0));
    QVERIFY(pairsOf(contacts) == brute);
    const Real u = interaction.energy(p);
    QVERIFY(u > 0);
    // Same terms, summed in another order: at most Nc eps U apart.
    JS_VERIFY_CLOSE(u, bruteForceEnergy(p), Real(contacts.size() + 4) * eps<Real>() * u);
}

} // namespace

class TestInteraction : public QObject {
    Q_OBJECT

    static void configurations(bool withLarge) {
        QTest::addColumn<double>("alpha");
        QTest::addColumn<double>("aspect");
        QTest::addColumn<double>("gamma");
        QTest::addColumn<int>("n");
        QTest::addColumn<int>("seed");
        QTest::addColumn<bool>("longDouble");
        struct Row {
            const char* name;
            double alpha, aspect, gamma;
            int n, seed;
        };
        const Row rows[] = {
            {"alpha2 square gamma0.23", 2, 1, 0.23, 10, 11},
            {"alpha2.5 square gamma0.23", 2.5, 1, 0.23, 10, 12},
            {"alpha2 wide gamma1.7", 2, 0.6, 1.7, 10, 13},
            {"alpha2.5 tall gamma1.7", 2.5, 1.7, 1.7, 10, 14},
            {"alpha3 wide gamma-0.4", 3, 0.7, -0.4, 10, 15},
            {"alpha2.5 N64 gamma1.7", 2.5, 1.3, 1.7, 64, 16},
        };
        for (const Row& r : rows) {
            if (r.n > 10 && !withLarge)
                continue;
            for (bool ld : {false, true})
                QTest::newRow(QByteArray(r.name) + (ld ? " long double" : " double"))
                    << r.alpha << r.aspect << r.gamma << r.n << r.seed << ld;
        }
    }

    // The force call's resolved pair table (PairTable, forcesResolved) gives the same digits as the
    // contact list (forcesOf(contactsAmong(...))) and the pair-image loop (forcesAmong), energy and
    // virial included, also after the box and the diameters change under a kept neighbour list (the
    // table is resolved again) and after a rebuild.
    template <class Real>
    void checkResolvedForcesBitForBit() {
        Packing<Real> p = configuration<Real>();
        Interaction<Real> interaction;
        for (int change = 0; change < 4; ++change) {
            if (change == 1)
                p.box.gamma += Real(1e-7); // kept list, new image shifts
            if (change == 2)
                p.eta += Real(1e-7); // kept list, new diameters
            if (change == 3)
                p.positions[0] += Real(0.2); // beyond the skin: rebuilt
            Vector<Real> f, g, h;
            Real pressure = 0, virial = 0;
            const Real u = interaction.forces(p, f, pressure);
            const auto& candidates = interaction.neighbors().pairs();
            const Real v = forcesOf(contactsAmong(p, candidates), p.alpha, p.size(), g);
            const Real w = forcesAmong(p, candidates, h, &virial);
            QVERIFY(f == g && f == h);
            QCOMPARE(u, v);
            QCOMPARE(u, w);
            QCOMPARE(pressure, virialPressure(contactsAmong(p, candidates), p.alpha, p.box.area()));
            QCOMPARE(pressure, virial / (Real(2) * p.box.area()));
        }
        QCOMPARE(interaction.neighbors().rebuilds(), 2);
    }

private slots:
    void resolvedForcesBitForBit_data() { configurations(true); }
    void resolvedForcesBitForBit() {
        QFETCH(bool, longDouble);
        longDouble ? checkResolvedForcesBitForBit<long double>()
                   : checkResolvedForcesBitForBit<double>();
    }

    void pairTerms_data() {
        QTest::addColumn<double>("alpha");
        QTest::addColumn<double>("overlap");
        QTest::addColumn<double>("sigma");
        for (double alpha : {1.5, 2.0, 2.5, 3.0})
            for (double x : {0.02, 0.15, 0.4})
                for (double sigma : {0.8, 1.15})
                    QTest::addRow("alpha=%g x=%g sigma=%g", alpha, x, sigma) << alpha << x << sigma;
    }
    void pairTerms() {
        QFETCH(double, alpha);
        QFETCH(double, overlap);
        QFETCH(double, sigma);
        checkPairTerms<double>(alpha, overlap, sigma);
        if (QTest::currentTestFailed())
            return;
        checkPairTerms<long double>(alpha, overlap, sigma);
    }

    void forcesAreMinusGradient_data() { configurations(true); }
    void forcesAreMinusGradient() {
        QFETCH(bool, longDouble);
        longDouble ? checkForces<long double>() : checkForces<double>();
    }

    void hessianMatchesForceDifferences_data() { configurations(false); }
    void hessianMatchesForceDifferences() {
        QFETCH(bool, longDouble);
        longDouble ? checkHessian<long double>() : checkHessian<double>();
    }

    void hessianIsSymmetric_data() { configurations(true); }
    void hessianIsSymmetric() {
        QFETCH(bool, longDouble);
        longDouble ? checkHessianSymmetry<long double>() : checkHessianSymmetry<double>();
    }

    void energyIsBruteForcePairSum_data() { configurations(true); }
    void energyIsBruteForcePairSum() {
        QFETCH(bool, longDouble);
        longDouble ? checkBruteForceEnergy<long double>() : checkBruteForceEnergy<double>();
    }
};

QTEST_APPLESS_MAIN(TestInteraction)
#include "test_interaction.moc"
