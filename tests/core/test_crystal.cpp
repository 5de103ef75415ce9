// The hexagonal crystal (paper Sec. III F) against its exact results. Spacing a = sqrt(phi_x/phi),
// phi_x = pi/(2 sqrt 3), overlap d = 1 - a, six contacts per disk; units eps/<sigma>^2:
//   p = sqrt3 d^(alpha-1)/(1-d),  B = (sqrt3/2)[(alpha-1) d^(alpha-2) + d^(alpha-1)/(1-d)],
//   G = (sqrt3/4)[(alpha-1) d^(alpha-2) - 3 d^(alpha-1)/(1-d)] (Lx/Ly)^2,  U/N = 3 d^alpha/alpha.
// G carries (Lx/Ly)^2 because the shear strain is the paper's x -> x + gamma (Lx/Ly) y.
// A Bravais lattice has no non-affine relaxation: each disk is a centre of inversion, so Xi = 0
// and the total moduli equal the affine ones.
//
// Accuracy: measure() computes each overlap 1 - r/sigma from separations of positions of size up to
// L ~ 8a, rounded to eps L, so an overlap d ~ 0.007 is off by up to 2 eps L / d ~ 3e-13 relative
// (times alpha in U); the closed forms are exact to a few eps / d. 1e-12 relative is the bound.
#include "Error.hpp"
#include "Fixtures.hpp"
#include "observables/Measurement.hpp"
#include "packing/Strain.hpp"
#include <QtTest>

using namespace jamscope;
using namespace jamscope::fixtures;

namespace {

template <class Real>
Packing<Real> crystal(int nx, int ny, double phi, double alpha) {
    CrystalSpec spec;
    spec.nx = nx;
    spec.ny = ny;
    spec.phi = phi;
    spec.alpha = alpha;
    spec.seed = 5;
    return hexagonalCrystal<Real>(spec);
}

struct Exact {
    long double p, B, G, UperN;
};

template <class Real>
Exact exact(Real phi, Real alpha, Real aspectRatioSquared) {
    const Real s3 = std::sqrt(Real(3));
    const Real pi = Real(3.141592653589793238462643383279502884L);
    const Real d = Real(1) - std::sqrt(pi / (Real(2) * s3) / phi);
    const Real da2 = std::pow(d, alpha - Real(2)), da1 = da2 * d;
    Exact e;
    e.p = s3 * da1 / (Real(1) - d);
    e.B = s3 / Real(2) * ((alpha - Real(1)) * da2 + da1 / (Real(1) - d));
    e.G = s3 / Real(4) * ((alpha - Real(1)) * da2 - Real(3) * da1 / (Real(1) - d)) *
          aspectRatioSquared;
    e.UperN = Real(3) * da1 * d / alpha;
    return e;
}

template <class Real>
void checkExact(int nx, int ny, double phi, double alpha) {
    const Packing<Real> p = crystal<Real>(nx, ny, phi, alpha);
    const int n = nx * ny;
    QCOMPARE(p.size(), n);
    JS_VERIFY_CLOSE(p.packingFraction(), Real(phi), Real(8) * eps<Real>());
    const Real ratio = p.box.Lx / p.box.Ly;
    const Exact e = exact<Real>(Real(phi), Real(alpha), ratio * ratio);
    const Measurement<Real> m = measure(p);
    const Real rel = Real(1e-12);
    QVERIFY(m.stable);
    JS_VERIFY_CLOSE(m.pressure, Real(e.p), rel * Real(e.p));
    JS_VERIFY_CLOSE(m.bulkModulus, Real(e.B), rel * Real(e.B));
    JS_VERIFY_CLOSE(m.bulkModulusAffine, Real(e.B), rel * Real(e.B));
    JS_VERIFY_CLOSE(m.shearModulus, Real(e.G), rel * Real(e.G));
    JS_VERIFY_CLOSE(m.shearModulusAffine, Real(e.G), rel * Real(e.G));
    JS_VERIFY_CLOSE(m.energy / Real(n), Real(e.UperN), rel * Real(e.UperN));
    JS_VERIFY_CLOSE(m.enthalpy, m.energy + m.pressure * p.box.area(), rel * m.enthalpy);
    // No non-affine relaxation in a Bravais lattice (Xi = 0 up to rounding).
    JS_VERIFY_CLOSE(m.shearModulus, m.shearModulusAffine, rel * m.shearModulusAffine);
    JS_VERIFY_CLOSE(m.bulkModulus, m.bulkModulusAffine, rel * m.bulkModulusAffine);
}

template <class Real>
void checkNetwork(int nx, int ny, double phi, double alpha) {
    const Packing<Real> p = crystal<Real>(nx, ny, phi, alpha);
    const int n = nx * ny;
    const Measurement<Real> m = measure(p);
    QCOMPARE(m.contacts, 3 * n);
    QCOMPARE(m.contactsIso, 2 * n - 1);
    QCOMPARE(m.rattlers, 0);
    QCOMPARE(m.z, 6.0);
    QCOMPARE(toString(m.jamming), toString(Jamming::Hyperstatic));
    // Force balance is floored by the rounding of the positions: each of the N disks feels six
    // forces whose stiffness (|u_rr| <= (alpha-1) d^(alpha-2) <= 1 here) multiplies separation
    // errors of about 2 eps L (DESIGN.md section 2: about N L eps / 2 in practice).
    const Real L = std::max(p.box.Lx, p.box.Ly);
    const Real floor = Real(12) * Real(n) * L * eps<Real>();
    QVERIFY2(m.forceBalance <= floor,
             describe("force balance", m.forceBalance, Real(0), floor).constData());
    if (sizeof(Real) == sizeof(double))
        QVERIFY(m.forceBalance < Real(1e-13));
    // Isotropic stress: P_xx = P_yy = p and P_xy = P_yx = 0, to the rounding of a sum of 3N terms
    // of size p A / (3N) each.
    const Real tol = Real(8) * Real(3 * n) * eps<Real>() * m.pressure;
    JS_VERIFY_CLOSE(m.stress(0, 0), m.stress(1, 1), tol);
    JS_VERIFY_CLOSE(m.stress(0, 0), m.pressure, tol);
    JS_VERIFY_CLOSE(m.stress(0, 1), Real(0), tol);
    JS_VERIFY_CLOSE(m.stress(1, 0), Real(0), tol);
    JS_VERIFY_CLOSE(m.shearStress, Real(0), tol * p.box.Lx / p.box.Ly);
}

} // namespace

class TestCrystal : public QObject {
    Q_OBJECT

    static void rows() {
        QTest::addColumn<int>("nx");
        QTest::addColumn<int>("ny");
        QTest::addColumn<double>("phi");
        QTest::addColumn<double>("alpha");
        const std::pair<int, int> sizes[] = {{4, 4}, {6, 4}, {8, 8}};
        for (auto [nx, ny] : sizes)
            for (double phi : {0.92, 0.95, 1.0})
                for (double alpha : {2.0, 2.5})
                    QTest::addRow("%dx%d phi=%g alpha=%g", nx, ny, phi, alpha)
                        << nx << ny << phi << alpha;
    }

private slots:
    void exactResults_data() { rows(); }
    void exactResults() {
        QFETCH(int, nx);
        QFETCH(int, ny);
        QFETCH(double, phi);
        QFETCH(double, alpha);
        checkExact<double>(nx, ny, phi, alpha);
        if (QTest::currentTestFailed())
            return;
        checkExact<long double>(nx, ny, phi, alpha);
    }

    void network_data() { rows(); }
    void network() {
        QFETCH(int, nx);
        QFETCH(int, ny);
        QFETCH(double, phi);
        QFETCH(double, alpha);
        checkNetwork<double>(nx, ny, phi, alpha);
        if (QTest::currentTestFailed())
            return;
        checkNetwork<long double>(nx, ny, phi, alpha);
    }

    void referenceNumbers() {
        // alpha = 2, phi = 0.92, 4 x 4, quoted to 10 decimal places: the exact values lie within
        // half a unit of the last place (5e-11). p = 0.0124650286 has only 9 significant digits,
        // so that is 4e-9 relative for p (the exact p = 0.01246502862416 is 1.9e-9 away).
        const Measurement<double> m = measure(crystal<double>(4, 4, 0.92, 2));
        const Measurement<long double> l = measure(crystal<long double>(4, 4, 0.92, 2));
        const double half = 5e-11;
        JS_VERIFY_CLOSE(m.pressure, 0.0124650286, half);
        JS_VERIFY_CLOSE(m.bulkModulus, 0.8722579181, half);
        JS_VERIFY_CLOSE(m.shearModulus, 0.5648852406, half);
        JS_VERIFY_CLOSE(double(l.pressure), 0.0124650286, half);
        JS_VERIFY_CLOSE(double(l.bulkModulus), 0.8722579181, half);
        JS_VERIFY_CLOSE(double(l.shearModulus), 0.5648852406, half);
        // And to 1e-9 relative wherever 10 digits are significant.
        JS_VERIFY_CLOSE(m.bulkModulus, 0.8722579181, 1e-9 * 0.8722579181);
        JS_VERIFY_CLOSE(m.shearModulus, 0.5648852406, 1e-9 * 0.5648852406);
    }

    void phiOneIsAccepted() {
        // Soft disks at phi >= 1 are physical (here only the six nearest neighbours overlap, up to
        // phi = 3 phi_x), and the crystal of the exact results above exists at phi = 1.
        CrystalSpec spec;
        spec.phi = 1.0;
        QVERIFY_THROWS_NO_EXCEPTION(hexagonalCrystal<double>(spec));
    }
};

QTEST_APPLESS_MAIN(TestCrystal)
#include "test_crystal.moc"
