// The moduli along the quasistatic path (linear response, d2U/dq2 = d2U/dq2|a - Xi^T H^+ Xi)
// against finite strains with re-minimization, and the motion field dr/dq against the minimized
// positions.
#include "generation/JammingGenerator.hpp"
#include "minimization/LinearResponse.hpp"
#include "minimization/Minimizer.hpp"
#include "observables/Measurement.hpp"
#include <Eigen/Cholesky>
#include <QtTest>
#include <random>

using namespace jamscope;
using Real = long double;

namespace {

const Packing<Real>& jammed() {
    static const Packing<Real> p = [] {
        JammingSpec s;
        s.n = 32;
        s.pressure = 1e-3;
        s.seed = 3;
        return generateJammed<Real>(s).packing;
    }();
    return p;
}

// dU/dq of a minimized state, from the exact first-derivative observables.
Real firstDerivative(const Measurement<Real>& m, Strain s, Real A) {
    switch (s) {
    case Strain::Shear:
        return -m.shearStress * A;
    case Strain::Compression:
        return -m.pressure;
    case Strain::Polydispersity:
        return -m.polyStress * A;
    case Strain::PolydispersityFixedPhi:
        return -m.polyStressFixedPhi * A;
    }
    return 0;
}

Real secondDerivative(const Measurement<Real>& m, Strain s, Real A) {
    switch (s) {
    case Strain::Shear:
        return m.shearModulus * A;
    case Strain::Compression:
        return m.bulkModulus / A;
    case Strain::Polydispersity:
        return m.polyModulus * A;
    case Strain::PolydispersityFixedPhi:
        return m.polyModulusFixedPhi * A;
    }
    return 0;
}

struct Strained {
    Packing<Real> packing;
    Measurement<Real> m;
};

Strained strainAndRelax(Strain s, Real dq) {
    Strained out{jammed(), {}};
    applyAffineStrain(out.packing, s, dq);
    MinimizerSettings tight;
    tight.tolerance = 1e-17;
    const auto r = minimize(out.packing, tight);
    if (!r.converged())
        qFatal("re-minimization failed: %s", toString(r.status).c_str());
    out.m = measure(out.packing);
    return out;
}

Real scaleOf(Strain s) {
    return s == Strain::Compression ? jammed().box.area() : Real(1);
}

// The response at fixed phi by a dense long-double solve of the backbone Hessian, the first
// non-rattler held and the mean translation removed afterwards: the reference for the sparse
// factorization (done in double and refined in long double, LinearResponse.cpp).
StrainResponse<Real> denseResponse(const Packing<Real>& p, const ContactNetwork<Real>& net,
                                   Strain s) {
    const int n = p.size();
    std::vector<int> dof;
    for (int i = 0, held = 0; i < n; ++i)
        if (!net.isRattler(i) && held++ > 0)
            dof.insert(dof.end(), {2 * i, 2 * i + 1});
    const Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic> full(
        hessianOf(net.backbone(), p.alpha, n));
    const int m = static_cast<int>(dof.size());
    Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic> h(m, m);
    for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b)
            h(a, b) = full(dof[a], dof[b]);
    const AffineDerivatives<Real> a =
        affineDerivatives(net.backbone(), strainRates(p, s), p.alpha, n);
    Vector<Real> xi(m);
    for (int k = 0; k < m; ++k)
        xi[k] = a.xi[dof[k]];
    const Vector<Real> y = h.ldlt().solve(xi);
    StrainResponse<Real> r;
    r.affine = a.second;
    r.total = a.second - xi.dot(y);
    r.motion = Vector<Real>::Zero(2 * n);
    for (int k = 0; k < m; ++k)
        r.motion[dof[k]] = -y[k];
    Vec2<Real> mean = Vec2<Real>::Zero();
    for (int i = 0; i < n; ++i)
        if (!net.isRattler(i))
            mean += r.motion.segment<2>(2 * i);
    mean /= Real(net.nonRattlerCount());
    for (int i = 0; i < n; ++i)
        if (!net.isRattler(i))
            r.motion.segment<2>(2 * i) -= mean;
    return r;
}

} // namespace

class TestLinearResponse : public QObject {
    Q_OBJECT
private slots:
    void modulusMatchesFiniteStrain_data() {
        QTest::addColumn<int>("strain");
        QTest::newRow("shear G_gamma") << int(Strain::Shear);
        QTest::newRow("compression B") << int(Strain::Compression);
        QTest::newRow("polydispersity G_eta") << int(Strain::Polydispersity);
        QTest::newRow("polydispersity fixed phi") << int(Strain::PolydispersityFixedPhi);
    }
    // Central difference of the exact dU/dq over +-h, each strained state re-minimized: error
    // O(h^2). Halving h must cut the error about fourfold until it reaches the floor set by the
    // force balance (1e-17 / stiffness ~ 1e-16 in positions, over h).
    void modulusMatchesFiniteStrain() {
        QFETCH(int, strain);
        const Strain s = Strain(strain);
        const Real A = jammed().box.area();
        const Measurement<Real> m0 = measure(jammed());
        const Real exact = secondDerivative(m0, s, A);
        Real previous = 0;
        for (int k = 0; k < 2; ++k) {
            const Real h = (k == 0 ? 2e-6L : 1e-6L) * scaleOf(s);
            const Strained plus = strainAndRelax(s, h), minus = strainAndRelax(s, -h);
            // The same geometric family on both sides, or the difference is meaningless.
            QCOMPARE(QString::fromStdString(plus.m.network), QString::fromStdString(m0.network));
            QCOMPARE(QString::fromStdString(minus.m.network), QString::fromStdString(m0.network));
            const Real fd = (firstDerivative(plus.m, s, plus.packing.box.area()) -
                             firstDerivative(minus.m, s, minus.packing.box.area())) /
                            (2 * h);
            const Real error = std::abs(fd - exact) / std::abs(exact);
            QVERIFY2(error < 1e-6, qPrintable(QString("relative error %1").arg(double(error))));
            if (k == 1)
                QVERIFY2(error < 0.4 * previous || error < 1e-10,
                         qPrintable(QString("not O(h^2): %1 then %2")
                                        .arg(double(previous))
                                        .arg(double(error))));
            previous = error;
        }
        // Relaxation only lowers the modulus: Xi^T H^+ Xi >= 0.
        const auto response =
            LinearResponse<Real>(
                jammed(),
                ContactNetwork<Real>(jammed().size(),
                                     contactsAmong(jammed(), findPairs(jammed(), Real(0.1)))))
                .respond(s);
        QVERIFY(response.total <= response.affine);
    }

    // Positions after a strain step dq, minimized, equal the affine map plus dq * dr/dq to
    // O(dq^2): halving dq quarters the discrepancy.
    void motionFieldPredictsPositions() {
        const Packing<Real>& p = jammed();
        const ContactNetwork<Real> net(p.size(), contactsAmong(p, findPairs(p, Real(0.1))));
        const LinearResponse<Real> response(p, net);
        const auto shear = response.respond(Strain::Shear);
        Real previous = 0;
        for (int k = 0; k < 3; ++k) {
            const Real h = Real(4e-5) / Real(1 << k);
            Packing<Real> affine = p;
            applyAffineStrain(affine, Strain::Shear, h);
            const Strained relaxed = strainAndRelax(Strain::Shear, h);
            Vector<Real> dev = relaxed.packing.positions - affine.positions - h * shear.motion;
            // Remove the global translation and ignore rattlers (they are not determined).
            Vec2<Real> mean = Vec2<Real>::Zero();
            for (int i = 0; i < p.size(); ++i)
                if (!net.isRattler(i))
                    mean += dev.segment<2>(2 * i);
            mean /= Real(net.nonRattlerCount());
            Real worst = 0;
            for (int i = 0; i < p.size(); ++i)
                if (!net.isRattler(i))
                    worst = std::max(worst, (dev.segment<2>(2 * i) - mean).norm());
            const Real motionScale = h * shear.motion.cwiseAbs().maxCoeff();
            QVERIFY(worst < 1e-2 * motionScale);
            if (k > 0)
                QVERIFY2(worst < 0.3 * previous,
                         qPrintable(QString("%1 -> %2").arg(double(previous)).arg(double(worst))));
            previous = worst;
        }
    }

    // The sparse solve (a double factorization refined in long double) against a dense
    // long-double solve: the moduli and the motion field agree to 1e-16 relative, long double's
    // accuracy here (both are accurate to about kappa(H) eps_long_double; the double factor
    // alone is off by up to 4e-14), for every strain and for the same response built again with
    // the ordering taken over from the first.
    void sparseSolveMatchesDenseLongDouble_data() { modulusMatchesFiniteStrain_data(); }
    void sparseSolveMatchesDenseLongDouble() {
        QFETCH(int, strain);
        const Packing<Real>& p = jammed();
        const ContactNetwork<Real> net(p.size(), Interaction<Real>().contacts(p));
        const LinearResponse<Real> first(p, net);
        const LinearResponse<Real> again(p, net, Ensemble::FixedPhi, &first);
        QVERIFY(again.samePattern(first) && first.stable() && again.stable());
        const StrainResponse<Real> ref = denseResponse(p, net, Strain(strain));
        for (const LinearResponse<Real>* response : {&first, &again}) {
            const StrainResponse<Real> r = response->respond(Strain(strain));
            const Real scale = std::max(std::abs(ref.total), std::abs(ref.affine));
            QVERIFY2(std::abs(r.total - ref.total) <= Real(1e-16) * scale,
                     qPrintable(QString::number(double(std::abs(r.total - ref.total) / scale))));
            const Real motion = ref.motion.cwiseAbs().maxCoeff();
            QVERIFY((r.motion - ref.motion).cwiseAbs().maxCoeff() <= Real(1e-16) * motion);
        }
    }

    // The softest mode by sparse shift-and-invert (used above 200 coordinates) against the dense
    // eigen-solve: on the jammed state (lowest eigenvalue > 0) and on states compressed out of
    // force balance and displaced (lowest eigenvalue < 0, down to -0.5, which makes the shift
    // search move below zero), at fixed phi and with the box row at fixed pressure. Inverse
    // iteration stops at a change of sqrt(eps) ~ 3e-10 in the unit eigenvector, so eigenvalues
    // agree to ~1e-9 relative.
    void softestModeShiftInvertMatchesDense_data() {
        QTest::addColumn<bool>("atPressure");
        QTest::addColumn<double>("compression");
        QTest::addColumn<double>("displacement");
        for (const bool atPressure : {false, true}) {
            const char* e = atPressure ? "pressure" : "phi";
            QTest::addRow("%s, minimum", e) << atPressure << 0.0 << 0.0;
            QTest::addRow("%s, 2%% compressed", e) << atPressure << 0.02 << 0.01;
            QTest::addRow("%s, 10%% compressed", e) << atPressure << 0.1 << 0.1;
        }
    }
    void softestModeShiftInvertMatchesDense() {
        QFETCH(bool, atPressure);
        QFETCH(double, compression);
        QFETCH(double, displacement);
        Packing<Real> p = jammed();
        applyAffineStrain(p, Strain::Compression, Real(-compression) * p.box.area());
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int k = 0; k < p.positions.size(); ++k)
            p.positions[k] += Real(displacement * u(rng));
        Interaction<Real> interaction;
        const ContactNetwork<Real> network(p.size(), interaction.contacts(p));
        const LinearResponse<Real> response(
            p, network, atPressure ? Ensemble::FixedPressure : Ensemble::FixedPhi);
        Real boxDense = 0, boxSparse = 0, lambdaDense = 0, lambdaSparse = 0;
        const Vector<Real> dense =
            response.softestMode(&boxDense, &lambdaDense, SoftestModeMethod::Dense);
        const Vector<Real> sparse =
            response.softestMode(&boxSparse, &lambdaSparse, SoftestModeMethod::ShiftInvert);
        QVERIFY(dense.size() == sparse.size() && sparse.size() > 0);
        QCOMPARE(lambdaDense<0, displacement> 0);
        QVERIFY2(std::abs(lambdaSparse - lambdaDense) <= 1e-8 * std::abs(lambdaDense),
                 qPrintable(QString("%1 %2").arg(double(lambdaSparse)).arg(double(lambdaDense))));
        const Real overlap = std::abs(dense.dot(sparse) + boxDense * boxSparse);
        QVERIFY2(overlap > 1 - 1e-8, qPrintable(QString::number(double(1 - overlap))));
    }
};

QTEST_APPLESS_MAIN(TestLinearResponse)
#include "test_linear_response.moc"
