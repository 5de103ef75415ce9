// Derivatives along the strain coordinates (Strain.hpp) against finite differences of U under
// applyAffineStrain: affineDerivatives' first, second and xi, and the stresses and affine moduli of
// measure(). The contacts are recomputed at every step (findPairs + contactsAmong) and must stay
// the same set: the fixtures keep every pair image 0.01 from r = sigma, far beyond the steps used.
// Error bounds as in Fixtures.hpp (Richardson truncation estimate plus rounding noise / h^k).
#include "Fixtures.hpp"
#include "minimization/LinearResponse.hpp"
#include "observables/Measurement.hpp"
#include "packing/Strain.hpp"
#include <QtTest>

using namespace jamscope;
using namespace jamscope::fixtures;

Q_DECLARE_METATYPE(jamscope::Strain)

namespace {

/// Natural unit of q: the area for compression, 1 for gamma and eta.
template <class Real>
Real qScale(const Packing<Real>& p, Strain s) {
    return s == Strain::Compression ? p.box.area() : Real(1);
}

/// Evaluates U and the forces along the affine path q0 + dq, checking that the contact set stays.
template <class Real>
struct Path {
    Packing<Real> p;
    Strain s;
    std::vector<PairImage> base = pairsOf(contactsOf(p));
    std::vector<PairImage> only = {}; ///< if not empty, U sums over these pair images only
    bool sameContacts = true;

    Packing<Real> at(Real dq) {
        Packing<Real> q = p;
        applyAffineStrain(q, s, dq);
        return q;
    }
    std::vector<Contact<Real>> contactsAt(const Packing<Real>& q) {
        auto cs = contactsOf(q);
        sameContacts = sameContacts && pairsOf(cs) == base;
        if (!only.empty())
            cs.erase(std::remove_if(cs.begin(), cs.end(),
                                    [&](const Contact<Real>& c) {
                                        return !std::binary_search(only.begin(), only.end(),
                                                                   c.pair);
                                    }),
                     cs.end());
        return cs;
    }
    Real energy(Real dq) {
        const Packing<Real> q = at(dq);
        return energyOf(contactsAt(q), q.alpha);
    }
    Vector<Real> forces(Real dq) {
        const Packing<Real> q = at(dq);
        Vector<Real> f;
        forcesOf(contactsAt(q), q.alpha, q.size(), f);
        return f;
    }
};

template <class Real>
Packing<Real> configuration(int n = 16) {
    QFETCH(double, alpha);
    QFETCH(double, aspect);
    QFETCH(double, gamma);
    QFETCH(int, seed);
    RandomSpec s;
    s.n = n;
    s.phi = 0.97;
    s.eta = 0.3;
    s.alpha = alpha;
    s.aspect = aspect;
    s.gamma = gamma;
    s.seed = std::uint64_t(seed);
    s.minGap = 0.01;
    return randomPacking<Real>(s);
}

// Central first difference: h ~ eps^(1/3); second difference: h ~ 4 eps^(1/4) (balancing the
// truncation h^2 against the rounding eps/h resp. eps/h^2; the rounding bound is a worst case, so
// the second step sits a little above the balance point). Bounds must then be below these
// fractions (tight1, tight2) of the scale of the terms summed (termScale).
template <class Real>
struct Acc {
    static bool isDouble() { return sizeof(Real) == sizeof(double); }
    static Real step1() { return std::cbrt(eps<Real>()); }
    static Real step2() { return Real(4) * std::sqrt(std::sqrt(eps<Real>())); }
    static Real tight1() { return isDouble() ? Real(1e-6) : Real(1e-8); }
    static Real tight2() { return isDouble() ? Real(3e-5) : Real(1e-6); }
};

/// Sum over contacts of |first| and of |second| contact by contact: the size of what a wrong term
/// in the per-contact formula would change, even where the total cancels.
template <class Real>
std::pair<Real, Real> termScale(const std::vector<Contact<Real>>& cs,
                                const StrainRates<Real>& rates, Real alpha, int n) {
    Real s1 = 0, s2 = 0;
    for (const auto& c : cs) {
        const auto a = affineDerivatives(std::vector<Contact<Real>>{c}, rates, alpha, n);
        s1 += std::abs(a.first);
        s2 += std::abs(a.second);
    }
    return {s1, s2};
}

/// Rounding bound of affineDerivatives(...).first near p: the Nc terms g.d' + u_s s' are summed
/// (Nc eps times their absolute sum), and each moves by its derivative in d,
/// |K d' + M1^T g + u_rs s' n|, times the rounding of the separation (eps times r_i, r_j, image).
template <class Real>
Real firstNoise(const Packing<Real>& p, const std::vector<Contact<Real>>& cs,
                const StrainRates<Real>& rates) {
    const PowerLawRepulsion<Real> v(p.alpha);
    const Real m1 = rates.M1.norm();
    Real sum = 0, moved = 0;
    for (const auto& c : cs) {
        const PairTerms<Real> t = v.evaluate(c.r, c.sigma);
        const Real d1 = (rates.M1 * c.d).norm();
        const Real s1 = std::abs(rates.sigma1[c.pair.i] + rates.sigma1[c.pair.j]) / Real(2);
        const Real reach = p.position(c.pair.i).norm() + p.position(c.pair.j).norm() +
                           p.box.image(c.pair.n1, c.pair.n2).norm() + c.r;
        sum += std::abs(t.ur) * d1 + std::abs(t.us) * s1;
        moved += reach * ((std::abs(t.urr) + std::abs(t.ur) / c.r) * d1 + m1 * std::abs(t.ur) +
                          std::abs(t.urs) * s1);
    }
    return eps<Real>() * (Real(cs.size() + 8) * sum + Real(2) * moved);
}

template <class Real>
void checkFirstAndSecond(Strain s) {
    Path<Real> path{configuration<Real>(), s};
    const auto contacts = contactsOf(path.p);
    const int n = path.p.size();
    const StrainRates<Real> rates = strainRates(path.p, s);
    const auto a = affineDerivatives(contacts, rates, path.p.alpha, n);
    const auto scale = termScale(contacts, rates, path.p.alpha, n);
    const Real noise = energyNoise(path.p, contacts);
    const Real q = qScale(path.p, s);
    auto U = [&](Real dq) { return path.energy(dq); };
    const Difference<Real> d1 = firstDifference<Real>(U, Acc<Real>::step1() * q, noise);
    JS_VERIFY_CLOSE(a.first, d1.value, d1.tolerance);
    JS_VERIFY_MEANINGFUL(d1.tolerance, scale.first, Acc<Real>::tight1());
    const Difference<Real> d2 = secondDifference<Real>(U, Acc<Real>::step2() * q, noise);
    JS_VERIFY_CLOSE(a.second, d2.value, d2.tolerance);
    JS_VERIFY_MEANINGFUL(d2.tolerance, scale.second, Acc<Real>::tight2());
    QVERIFY(path.sameContacts);
}

template <class Real>
void checkXi(Strain s) {
    Path<Real> path{configuration<Real>(), s};
    const Packing<Real>& p = path.p;
    const auto contacts = contactsOf(p);
    const int n = p.size();
    const StrainRates<Real> rates = strainRates(p, s);
    const auto a = affineDerivatives(contacts, rates, p.alpha, n);
    const Real scale = a.xi.cwiseAbs().maxCoeff();
    QVERIFY(scale > 0);

    // (1) xi_k = d/dr_k (dU/dq): difference the affine first derivative in each coordinate.
    const Real noise1 = firstNoise(p, contacts, rates);
    for (int k = 0; k < 2 * n; ++k) {
        auto first = [&](Real dr) {
            Packing<Real> q = p;
            q.positions[k] += dr;
            const auto cs = path.contactsAt(q);
            return affineDerivatives(cs, strainRates(q, s), q.alpha, n).first;
        };
        const Difference<Real> d = firstDifference<Real>(first, Acc<Real>::step1(), noise1);
        QVERIFY2(within(a.xi[k], d.value, d.tolerance),
                 (QByteArray("xi[") + QByteArray::number(k) +
                  "] vs d first/dr: " + describe("xi", a.xi[k], d.value, d.tolerance))
                     .constData());
        JS_VERIFY_MEANINGFUL(d.tolerance, scale, Acc<Real>::tight1());
    }

    // (2) The same mixed derivative taken in the other order: d/dq of the gradient along the
    // affine path. The path carries positions as r = T(q) s, so d/ds dU/dq = d/dq (T^T grad U)
    // = -(df/dq) - M1^T f per disk; the transport term vanishes only at force balance.
    Vector<Real> f0, value, tolerance;
    forcesOf(contacts, p.alpha, n, f0);
    auto forces = [&](Real dq) { return path.forces(dq); };
    vectorDifference<Real>(forces, Acc<Real>::step1() * qScale(p, s), forceNoise(p, contacts),
                           value, tolerance);
    for (int i = 0; i < n; ++i) {
        const Vec2<Real> expected = -value.template segment<2>(2 * i) -
                                    rates.M1.transpose() * f0.template segment<2>(2 * i);
        for (int c = 0; c < 2; ++c)
            QVERIFY2(within(a.xi[2 * i + c], expected[c], tolerance[2 * i + c]),
                     (QByteArray("xi[") + QByteArray::number(2 * i + c) + "] vs -df/dq - M1^T f: " +
                      describe("xi", a.xi[2 * i + c], expected[c], tolerance[2 * i + c]))
                         .constData());
    }
    JS_VERIFY_MEANINGFUL(tolerance.maxCoeff(), scale, Acc<Real>::tight1());
    QVERIFY(path.sameContacts);
}

template <class Real>
void checkMeasurement() {
    // N = 32 random disks have rattlers (fewer than 3 contacts) and a backbone: the stresses must
    // sum over every contact and the affine moduli over the backbone only (Measurement.hpp).
    const Packing<Real> p = configuration<Real>(32);
    const Measurement<Real> m = measure(p);
    const Real A = p.box.area();
    const auto contacts = contactsOf(p);
    const ContactNetwork<Real> network(p.size(), contacts);
    QVERIFY(network.rattlerCount() > 0);
    QVERIFY(network.contactCount() >= p.size() / 2);
    QCOMPARE(m.rattlers, network.rattlerCount());
    QCOMPARE(m.contacts, network.contactCount());
    const Real noise = energyNoise(p, contacts);

    struct Case {
        Strain s;
        const char* stress;
        Real measured;     // stress from measure()
        Real stressFactor; // stress = factor * dU/dq
        const char* modulus;
        Real measuredModulus;
        Real modulusFactor; // affine modulus = factor * d2U_backbone/dq2
    };
    const Case cases[] = {
        {Strain::Compression, "pressure = -dU/dA", m.pressure, Real(-1), "B^a = A d2U/dA2",
         m.bulkModulusAffine, A},
        {Strain::Shear, "Sigma_gamma = -(1/A) dU/dgamma", m.shearStress, Real(-1) / A,
         "G^a = (1/A) d2U/dgamma2", m.shearModulusAffine, Real(1) / A},
        {Strain::Polydispersity, "Sigma_eta = -(1/A) dU/deta", m.polyStress, Real(-1) / A,
         "G_eta^a = (1/A) d2U/deta2", m.polyModulusAffine, Real(1) / A},
        {Strain::PolydispersityFixedPhi, "Sigma_eta (fixed phi)", m.polyStressFixedPhi,
         Real(-1) / A, "G_eta^a (fixed phi)", m.polyModulusFixedPhiAffine, Real(1) / A},
    };
    for (const Case& c : cases) {
        const StrainRates<Real> rates = strainRates(p, c.s);
        const Real q = qScale(p, c.s);
        Path<Real> all{p, c.s};
        auto U = [&](Real dq) { return all.energy(dq); };
        const Difference<Real> d1 = firstDifference<Real>(U, Acc<Real>::step1() * q, noise);
        const Real expected = c.stressFactor * d1.value;
        const Real tol = std::abs(c.stressFactor) * d1.tolerance;
        QVERIFY2(within(c.measured, expected, tol),
                 describe(c.stress, c.measured, expected, tol).constData());
        const Real scale1 = termScale(contacts, rates, p.alpha, p.size()).first;
        JS_VERIFY_MEANINGFUL(tol, std::abs(c.stressFactor) * scale1, Acc<Real>::tight1());
        Path<Real> backbone{p, c.s};
        backbone.only = network.pairs();
        auto Ub = [&](Real dq) { return backbone.energy(dq); };
        const Difference<Real> d2 = secondDifference<Real>(Ub, Acc<Real>::step2() * q, noise);
        const Real expected2 = c.modulusFactor * d2.value;
        const Real tol2 = std::abs(c.modulusFactor) * d2.tolerance;
        QVERIFY2(within(c.measuredModulus, expected2, tol2),
                 describe(c.modulus, c.measuredModulus, expected2, tol2).constData());
        const Real scale2 = termScale(network.backbone(), rates, p.alpha, p.size()).second;
        JS_VERIFY_MEANINGFUL(tol2, std::abs(c.modulusFactor) * scale2, Acc<Real>::tight2());
        QVERIFY(all.sameContacts && backbone.sameContacts);
    }

    // The stress tensor: p = tr P / 2, and Sigma_gamma = (Lx/Ly) P_xy (the strain rate of the
    // paper's shear map), both sums of the same Nc terms up to rounding.
    Real sxy = 0;
    for (const auto& c : contacts)
        sxy += std::abs(PowerLawRepulsion<Real>(p.alpha).evaluate(c.r, c.sigma).ur * c.d.x() *
                        c.d.y() / c.r) /
               A;
    const Real tol = Real(4) * Real(contacts.size()) * eps<Real>() * sxy;
    JS_VERIFY_CLOSE(m.pressure, (m.stress(0, 0) + m.stress(1, 1)) / Real(2),
                    Real(4) * eps<Real>() * m.pressure);
    JS_VERIFY_CLOSE(m.shearStress, (p.box.Lx / p.box.Ly) * m.stress(0, 1),
                    (p.box.Lx / p.box.Ly) * tol);
    JS_VERIFY_CLOSE(m.stress(0, 1), m.stress(1, 0), tol);
}

template <class Real>
void checkShearRoundTrip(Real g) {
    const Packing<Real> p = configuration<Real>();
    Packing<Real> q = p;
    applyAffineStrain(q, Strain::Shear, g);
    QVERIFY(q.box.gamma != p.box.gamma);
    applyAffineStrain(q, Strain::Shear, -g);
    // x -> fl(fl(x + t) - t) with the same t = fl(k y) both ways (k changes sign exactly): off by
    // at most eps (|x| + |t|). y, Lx, Ly are never touched.
    QVERIFY(q.box.Lx == p.box.Lx && q.box.Ly == p.box.Ly);
    JS_VERIFY_CLOSE(q.box.gamma, p.box.gamma, eps<Real>() * (std::abs(p.box.gamma) + std::abs(g)));
    const Real k = g * p.box.Lx / p.box.Ly;
    for (int i = 0; i < p.size(); ++i) {
        QCOMPARE(q.positions[2 * i + 1], p.positions[2 * i + 1]);
        const Real x = p.positions[2 * i], t = k * p.positions[2 * i + 1];
        JS_VERIFY_CLOSE(q.positions[2 * i], x, eps<Real>() * (std::abs(x) + std::abs(t)));
    }
    QVERIFY(pairsOf(contactsOf(q)) == pairsOf(contactsOf(p)));
}

template <class Real>
void checkFixedPhi() {
    Packing<Real> p = configuration<Real>();
    const Real phi0 = p.packingFraction(), A0 = p.box.area();
    Real eta = p.eta;
    // phi = (pi/4) <sigma>^2 S(eta) / (Lx Ly): S is a sum of N squares (N eps at worst), the scale
    // factor a square root, then Lx, Ly and the positions are scaled once each. The drift after a
    // few steps stays at a few tens of eps, below 1e-14 in double.
    const Real bound = Real(1e-14) * eps<Real>() / eps<double>(); // 1e-14 in double
    for (Real deta : {Real(0.01), Real(0.1), Real(-0.05), Real(0.2), Real(-0.25)}) {
        applyAffineStrain(p, Strain::PolydispersityFixedPhi, deta);
        eta += deta;
        JS_VERIFY_CLOSE(p.eta, eta, Real(8) * eps<Real>());
        JS_VERIFY_CLOSE(p.packingFraction(), phi0, bound * phi0);
        // The same eta change at fixed box does change phi (by 1e-4 or more here).
        Packing<Real> fixedBox = p;
        fixedBox.box.Lx = std::sqrt(A0);
        fixedBox.box.Ly = A0 / fixedBox.box.Lx;
        QVERIFY(std::abs(fixedBox.packingFraction() - phi0) > Real(1e-5) * phi0);
    }
}

void addConfigurations() {
    QTest::addColumn<double>("alpha");
    QTest::addColumn<double>("aspect");
    QTest::addColumn<double>("gamma");
    QTest::addColumn<int>("seed");
}

struct Config {
    const char* name;
    double alpha, aspect, gamma;
    int seed;
};
const Config configs[] = {
    {"alpha2 square gamma0.23", 2, 1, 0.23, 21},
    {"alpha2.5 wide gamma1.7", 2.5, 0.65, 1.7, 22},
    {"alpha2 tall gamma-2.2", 2, 1.5, -2.2, 23},
};

} // namespace

class TestStrainDerivatives : public QObject {
    Q_OBJECT

    static void strainRows() {
        addConfigurations();
        QTest::addColumn<Strain>("strain");
        QTest::addColumn<bool>("longDouble");
        for (const Config& c : configs)
            for (Strain s : {Strain::Shear, Strain::Compression, Strain::Polydispersity,
                             Strain::PolydispersityFixedPhi})
                for (bool ld : {false, true})
                    QTest::newRow((QByteArray(c.name) + " " + toString(s).c_str() +
                                   (ld ? " long double" : " double"))
                                      .constData())
                        << c.alpha << c.aspect << c.gamma << c.seed << s << ld;
    }
    static void configRows() {
        addConfigurations();
        QTest::addColumn<bool>("longDouble");
        for (const Config& c : configs)
            for (bool ld : {false, true})
                QTest::newRow((QByteArray(c.name) + (ld ? " long double" : " double")).constData())
                    << c.alpha << c.aspect << c.gamma << c.seed << ld;
    }

private slots:
    void firstAndSecond_data() { strainRows(); }
    void firstAndSecond() {
        QFETCH(Strain, strain);
        QFETCH(bool, longDouble);
        longDouble ? checkFirstAndSecond<long double>(strain) : checkFirstAndSecond<double>(strain);
    }

    void xi_data() { strainRows(); }
    void xi() {
        QFETCH(Strain, strain);
        QFETCH(bool, longDouble);
        longDouble ? checkXi<long double>(strain) : checkXi<double>(strain);
    }

    void measuredStressesAndAffineModuli_data() { configRows(); }
    void measuredStressesAndAffineModuli() {
        QFETCH(bool, longDouble);
        longDouble ? checkMeasurement<long double>() : checkMeasurement<double>();
    }

    void shearRoundTrip_data() { configRows(); }
    void shearRoundTrip() {
        QFETCH(bool, longDouble);
        for (double g : {0.23, 1.7, -2.2, 1e-7}) {
            longDouble ? checkShearRoundTrip<long double>(g) : checkShearRoundTrip<double>(g);
            if (QTest::currentTestFailed())
                return;
        }
    }

    void fixedPhiKeepsPackingFraction_data() { configRows(); }
    void fixedPhiKeepsPackingFraction() {
        QFETCH(bool, longDouble);
        longDouble ? checkFixedPhi<long double>() : checkFixedPhi<double>();
    }
};

QTEST_APPLESS_MAIN(TestStrainDerivatives)
#include "test_strain_derivatives.moc"
