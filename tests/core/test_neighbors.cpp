// Neighbour search: cell lists against all images and against an independent brute force, pairs
// touching through two images in small boxes, self-image rejection, the Verlet skin, and the
// invariance of U, forces, contacts and measure() under translation, relabelling and lattice
// shifts.
#include "Error.hpp"
#include "Fixtures.hpp"
#include "observables/Measurement.hpp"
#include "packing/ContactNetwork.hpp"
#include "packing/Strain.hpp"
#include <QtTest>
#include <map>

using namespace jamscope;
using namespace jamscope::fixtures;

namespace {

/// Pair images of q relabelled by perm (old disk i is new disk perm[i]) and with disk `moved`
/// shifted by the lattice vector (m1, m2): the list the engine must return for the new state.
std::vector<PairImage> mapPairs(std::vector<PairImage> pairs, const std::vector<int>& perm,
                                int moved = -1, int m1 = 0, int m2 = 0) {
    for (PairImage& q : pairs) {
        // d = r_j - r_i + n.a; r_i -> r_i + m.a needs n + m, r_j -> r_j + m.a needs n - m.
        if (q.i == moved)
            q.n1 += m1, q.n2 += m2;
        if (q.j == moved)
            q.n1 -= m1, q.n2 -= m2;
        q.i = perm[q.i], q.j = perm[q.j];
        if (q.i > q.j)
            q = {q.j, q.i, -q.n1, -q.n2};
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

template <class Real>
void compareMeasurements(const Measurement<Real>& a, const Measurement<Real>& b, Real rel) {
    QCOMPARE(a.contacts, b.contacts);
    QCOMPARE(a.rattlers, b.rattlers);
    QCOMPARE(a.contactsIso, b.contactsIso);
    QCOMPARE(a.stable, b.stable);
    const Real stress = std::abs(a.pressure) + a.stress.cwiseAbs().maxCoeff();
    JS_VERIFY_CLOSE(b.energy, a.energy, rel * a.energy);
    JS_VERIFY_CLOSE(b.pressure, a.pressure, rel * stress);
    for (int k = 0; k < 4; ++k)
        JS_VERIFY_CLOSE(b.stress(k), a.stress(k), rel * stress);
    JS_VERIFY_CLOSE(b.shearStress, a.shearStress, rel * stress);
    JS_VERIFY_CLOSE(b.polyStress, a.polyStress, rel * stress);
    JS_VERIFY_CLOSE(b.polyStressFixedPhi, a.polyStressFixedPhi, rel * stress);
    const Real moduli = std::max({std::abs(a.bulkModulusAffine), std::abs(a.shearModulusAffine),
                                  std::abs(a.polyModulusAffine)});
    JS_VERIFY_CLOSE(b.bulkModulusAffine, a.bulkModulusAffine, rel * moduli);
    JS_VERIFY_CLOSE(b.shearModulusAffine, a.shearModulusAffine, rel * moduli);
    JS_VERIFY_CLOSE(b.polyModulusAffine, a.polyModulusAffine, rel * moduli);
    JS_VERIFY_CLOSE(b.polyModulusFixedPhiAffine, a.polyModulusFixedPhiAffine, rel * moduli);
}

RandomSpec spec(int n, double aspect, double gamma, std::uint64_t seed) {
    RandomSpec s;
    s.n = n;
    s.phi = 0.95;
    s.eta = 0.3;
    s.aspect = aspect;
    s.gamma = gamma;
    s.seed = seed;
    return s;
}

template <class Real>
void checkInvariance(const RandomSpec& s) {
    const Packing<Real> p = randomPacking<Real>(s);
    const int n = p.size();
    Interaction<Real> interaction;
    Vector<Real> f;
    const Real u = interaction.forces(p, f);
    const auto pairs = findPairs(p, Real(0.1));
    const Measurement<Real> m = measure(p);
    const Real fmax = f.cwiseAbs().maxCoeff();
    const Real rel = Real(1e-12);
    QVERIFY(u > 0 && m.contacts > 0);
    std::vector<int> identity(n);
    for (int i = 0; i < n; ++i)
        identity[i] = i;

    // Translation by a non-lattice vector: same pair images (positions are not wrapped).
    Packing<Real> t = p;
    for (int i = 0; i < n; ++i)
        t.positions.template segment<2>(2 * i) +=
            Vec2<Real>(Real(0.3183098861837907) * p.box.Lx, Real(-0.5772156649015329) * p.box.Ly);
    Vector<Real> ft;
    JS_VERIFY_CLOSE(Interaction<Real>().forces(t, ft), u, rel * u);
    for (int k = 0; k < 2 * n; ++k)
        JS_VERIFY_CLOSE(ft[k], f[k], rel * fmax);
    QVERIFY(findPairs(t, Real(0.1)) == pairs);
    const Measurement<Real> mt = measure(t);
    compareMeasurements(m, mt, rel);
    QCOMPARE(mt.network, m.network);

    // Relabelling: a random permutation of the disks with their delta.
    std::vector<int> perm = identity;
    std::mt19937_64 rng(s.seed + 7);
    for (int i = n - 1; i > 0; --i)
        std::swap(perm[i], perm[int(uniform01(rng) * (i + 1))]);
    Packing<Real> r = p;
    for (int i = 0; i < n; ++i) {
        r.positions.template segment<2>(2 * perm[i]) = p.positions.template segment<2>(2 * i);
        r.delta[perm[i]] = p.delta[i];
    }
    Vector<Real> fr;
    JS_VERIFY_CLOSE(Interaction<Real>().forces(r, fr), u, rel * u);
    for (int i = 0; i < n; ++i)
        for (int c = 0; c < 2; ++c)
            JS_VERIFY_CLOSE(fr[2 * perm[i] + c], f[2 * i + c], rel * fmax);
    QVERIFY(findPairs(r, Real(0.1)) == mapPairs(pairs, perm));
    compareMeasurements(m, measure(r), rel);

    // One disk moved by the lattice vector 2 a1 - a2: same physics, shifted image offsets.
    const int k = n / 2;
    Packing<Real> l = p;
    l.positions.template segment<2>(2 * k) += p.box.image(2, -1);
    Vector<Real> fl;
    JS_VERIFY_CLOSE(Interaction<Real>().forces(l, fl), u, rel * u);
    for (int c = 0; c < 2 * n; ++c)
        JS_VERIFY_CLOSE(fl[c], f[c], rel * fmax);
    QVERIFY(findPairs(l, Real(0.1)) == mapPairs(pairs, identity, k, 2, -1));
    const Measurement<Real> ml = measure(l);
    compareMeasurements(m, ml, rel);
    const ContactNetwork<Real> before(n, contactsOf(p));
    QCOMPARE(ml.network, networkIdentity(mapPairs(before.pairs(), identity, k, 2, -1)));
}

/// A packing of one disk of diameter sigma in the given box.
Packing<double> oneDisk(double Lx, double Ly, double gamma, double sigma) {
    Packing<double> p;
    p.box = {Lx, Ly, gamma};
    p.positions = Vector<double>::Zero(2);
    p.delta = Vector<double>::Zero(1);
    p.meanDiameter = sigma;
    return p;
}

} // namespace

class TestNeighbors : public QObject {
    Q_OBJECT

private slots:
    void cellListMatchesAllImages_data() {
        QTest::addColumn<int>("n");
        QTest::addColumn<double>("gamma");
        QTest::addColumn<double>("aspect");
        QTest::addColumn<bool>("scattered");
        for (int n : {64, 256, 1000})
            for (double gamma : {0.0, 0.3, -0.49, 0.5, 1.7, -2.2})
                for (double aspect : {1.0, 0.55})
                    for (bool scattered : {false, true})
                        QTest::addRow("N=%d gamma=%g Ly/Lx=%g%s", n, gamma, aspect,
                                      scattered ? " scattered" : "")
                            << n << gamma << aspect << scattered;
    }
    void cellListMatchesAllImages() {
        QFETCH(int, n);
        QFETCH(double, gamma);
        QFETCH(double, aspect);
        QFETCH(bool, scattered);
        Packing<double> p = randomPacking(spec(n, aspect, gamma, std::uint64_t(n * 1000 + 7)));
        if (scattered) { // unwrapped positions: every disk moved by a lattice vector in [-2, 2]^2
            std::mt19937_64 rng{std::uint64_t(n)};
            for (int i = 0; i < n; ++i)
                p.positions.segment<2>(2 * i) +=
                    p.box.image(int(uniform01(rng) * 5) - 2, int(uniform01(rng) * 5) - 2);
        }
        for (double range : {0.0, 0.1}) {
            QVERIFY(cellListApplies(p, range));
            const auto cells = findPairs(p, range, NeighborMethod::CellList);
            const auto all = findPairs(p, range, NeighborMethod::AllImages);
            QVERIFY(cells.size() > std::size_t(n)); // many overlaps
            QVERIFY(cells == all);
            QVERIFY(findPairs(p, range) == cells);
            QVERIFY(bruteForcePairs(p, range) == cells);
        }
    }

    void smallBoxTwoImages_data() {
        QTest::addColumn<double>("gamma");
        QTest::addColumn<int>("seed");
        QTest::newRow("gamma=0.23") << 0.23 << 7;
        QTest::newRow("gamma=-0.4") << -0.4 << 5;
    }
    void smallBoxTwoImages() {
        QFETCH(double, gamma);
        QFETCH(int, seed);
        RandomSpec s = spec(6, 1.6, gamma, std::uint64_t(seed));
        s.phi = 1.0;
        const Packing<double> p = randomPacking(s);
        QVERIFY(std::min(p.box.Lx, p.box.Ly) < 2 * p.maxDiameter());
        QVERIFY(!cellListApplies(p, 0.1));
        // Independent brute force over the images -3..3, which must not be needed at the edge.
        std::vector<PairImage> brute;
        double u = 0;
        for (int i = 0; i < p.size(); ++i)
            for (int j = i + 1; j < p.size(); ++j)
                for (int n1 = -3; n1 <= 3; ++n1)
                    for (int n2 = -3; n2 <= 3; ++n2) {
                        const Vec2<double> d = p.position(j) - p.position(i) + p.box.image(n1, n2);
                        const double sigma = p.pairDiameter(i, j);
                        if (d.norm() >= sigma)
                            continue;
                        QVERIFY(std::abs(n1) < 3 && std::abs(n2) < 3);
                        brute.push_back({i, j, n1, n2});
                        u += std::pow(1 - d.norm() / sigma, p.alpha) / p.alpha;
                    }
        std::sort(brute.begin(), brute.end());
        const auto contacts = contactsOf(p);
        QVERIFY(pairsOf(contacts) == brute);
        QVERIFY(findPairs(p, 0.1, NeighborMethod::CellList) ==
                findPairs(p, 0.1, NeighborMethod::AllImages));
        // A pair touching through two images: both are contacts and both carry energy.
        std::map<std::pair<int, int>, std::vector<double>> energies;
        const PowerLawRepulsion<double> v(p.alpha);
        for (const auto& c : contacts)
            energies[{c.pair.i, c.pair.j}].push_back(v.energy(c.r, c.sigma));
        double nearestOnly = 0;
        int twice = 0;
        for (const auto& [pair, e] : energies) {
            twice += e.size() >= 2;
            for (double x : e)
                QVERIFY(x > 0);
            nearestOnly += *std::max_element(e.begin(), e.end());
        }
        QVERIFY(twice >= 1);
        Interaction<double> interaction;
        const double energy = interaction.energy(p);
        JS_VERIFY_CLOSE(energy, u, 32 * eps<double>() * u);
        QVERIFY(energy > nearestOnly * (1 + 1e-6)); // a nearest-image code would miss energy
        const ContactNetwork<double> network(p.size(), contacts);
        QCOMPARE(int(network.contacts().size()), int(brute.size()));
    }

    void findPairsNearCellBoundary_data() {
        QTest::addColumn<double>("gamma");
        QTest::addColumn<double>("x0");
        QTest::addColumn<double>("y0");
        QTest::newRow("y = 0") << 0.0 << 2.0 << 0.0;
        QTest::newRow("y = -1e-20") << 0.0 << 2.0 << -1e-20;
        QTest::newRow("x = -1e-20") << 0.0 << -1e-20 << 2.0;
        QTest::newRow("x = -1e-20, gamma 0.3") << 0.3 << -1e-20 << 0.0;
    }
    void findPairsNearCellBoundary() {
        // Disk 0 just below a cell face: its fractional coordinate s - floor(s) rounds to 1.
        QFETCH(double, gamma);
        QFETCH(double, x0);
        QFETCH(double, y0);
        Packing<double> p;
        p.box = {5, 5, gamma};
        p.positions.resize(4);
        p.positions << x0, y0, x0 + 0.3, y0 + 0.8;
        p.delta = Vector<double>::Zero(2);
        p.validate();
        const std::vector<PairImage> expected{{0, 1, 0, 0}};
        QVERIFY(bruteForcePairs(p, 0.1) == expected);
        for (auto method : {NeighborMethod::CellList, NeighborMethod::AllImages}) {
            const auto pairs = findPairs(p, 0.1, method);
            QVERIFY2(pairs == expected,
                     pairs.empty() ? "no pair"
                                   : QByteArray("got image (" + QByteArray::number(pairs[0].n1) +
                                                "," + QByteArray::number(pairs[0].n2) + ")")
                                         .constData());
            QCOMPARE(int(contactsAmong(p, pairs).size()), 1);
        }
    }

    void validateRejectsSelfOverlap_data() {
        QTest::addColumn<double>("Lx");
        QTest::addColumn<double>("Ly");
        QTest::addColumn<double>("gamma");
        QTest::addColumn<double>("sigma");
        QTest::addColumn<bool>("reject");
        QTest::newRow("through a1") << 1.05 << 3.0 << 0.0 << 1.1 << true;
        QTest::newRow("through a2") << 3.0 << 1.05 << 0.0 << 1.1 << true;
        QTest::newRow("through a2 - a1, gamma 1") << 3.0 << 1.2 << 1.0 << 1.25 << true;
        QTest::newRow("through a2 - 2a1, gamma 2") << 3.0 << 1.2 << 2.0 << 1.25 << true;
        QTest::newRow("through a2 + a1, gamma -1") << 3.0 << 1.2 << -1.0 << 1.25 << true;
        QTest::newRow("gamma 0.5 fits") << 3.0 << 1.2 << 0.5 << 1.25 << false;
        QTest::newRow("gamma 1.5 fits") << 3.0 << 1.2 << 1.5 << 1.25 << false;
        QTest::newRow("square fits") << 1.2 << 1.2 << 0.0 << 1.15 << false;
        QTest::newRow("thin sheared box, through 10 a2 - 3 a1")
            << 10.0 << 0.1 << 0.3 << 1.02 << true;
    }
    void validateRejectsSelfOverlap() {
        QFETCH(double, Lx);
        QFETCH(double, Ly);
        QFETCH(double, gamma);
        QFETCH(double, sigma);
        QFETCH(bool, reject);
        const Packing<double> p = oneDisk(Lx, Ly, gamma, sigma);
        // The shortest lattice vector by brute force over |n| <= 20.
        double shortest = 1e300;
        for (int n1 = -20; n1 <= 20; ++n1)
            for (int n2 = -20; n2 <= 20; ++n2)
                if (n1 != 0 || n2 != 0)
                    shortest = std::min(shortest, p.box.image(n1, n2).norm());
        JS_VERIFY_CLOSE(p.box.shortestImage(), shortest, 4 * eps<double>() * shortest);
        QCOMPARE(sigma >= shortest, reject);
        if (reject)
            QVERIFY_THROWS_EXCEPTION(jamscope::BadInput, p.validate());
        else
            QVERIFY_THROWS_NO_EXCEPTION(p.validate());
    }

    void neighborListSkin() {
        const Packing<double> p = randomPacking(spec(64, 1.0, 0.23, 5));
        NeighborList<double> list(0.1);
        auto freshContacts = [](const Packing<double>& q) {
            return pairsOf(contactsAmong(q, findPairs(q, 0.0, NeighborMethod::AllImages)));
        };
        auto check = [&](const Packing<double>& q, int rebuilds) {
            list.update(q);
            QCOMPARE(list.rebuilds(), rebuilds);
            QVERIFY(pairsOf(contactsAmong(q, list.pairs())) == freshContacts(q));
        };
        check(p, 1);
        check(p, 1);
        // Every disk moved by just under skin/2, in random directions: the list is kept, and the
        // contacts from it equal a fresh search.
        std::mt19937_64 rng(3);
        Packing<double> q = p;
        for (int i = 0; i < q.size(); ++i) {
            const double a = 6.283185307179586 * uniform01(rng);
            q.positions.segment<2>(2 * i) += 0.0499 * Vec2<double>(std::cos(a), std::sin(a));
        }
        QVERIFY(freshContacts(q) != freshContacts(p)); // the moves do change the contacts
        check(q, 1);
        Interaction<double> interaction;
        interaction.energy(p);
        JS_VERIFY_CLOSE(interaction.energy(q), energyOf(contactsOf(q), q.alpha), 0.0);
        QCOMPARE(interaction.neighbors().rebuilds(), 1);
        // One disk just over skin/2 from where the list was built: rebuild.
        q = p;
        q.positions[0] += 0.0501;
        check(q, 2);
        // Small steps add up against the reference of the last build, not of the last call.
        Packing<double> s = q;
        s.positions[1] += 0.03;
        check(s, 2);
        s.positions[1] += 0.03;
        check(s, 3);
        // Box and diameters: a small change of gamma, Lx, eta or <sigma> with the disks where
        // they are keeps the list (the cell moves the disks' images by far less than the skin),
        // and its contacts still equal a fresh search.
        for (int change = 0; change < 4; ++change) {
            Packing<double> c = s;
            (change == 0   ? c.box.gamma
             : change == 1 ? c.box.Lx
             : change == 2 ? c.eta
                           : c.meanDiameter) += 1e-9;
            check(c, 3);
        }
        // Changes that use up the skin rebuild it: the cell sheared under disks that stay put
        // (their images across the top move by 0.05 Lx), diameters grown by 0.1.
        Packing<double> sheared = s;
        sheared.box.gamma += 0.05;
        check(sheared, 4);
        Packing<double> grown = sheared;
        grown.meanDiameter *= 1.1;
        check(grown, 5);
    }

    // Strain steps carry the disks with the cell (the quasistatic protocols' affine maps, with a
    // little non-affine motion): the list survives many of them, and every state's contacts
    // equal a fresh search (the bound on s_min(F) and the non-affine displacement is safe).
    void neighborListSurvivesStrainSteps_data() {
        QTest::addColumn<int>("strain");
        QTest::newRow("shear") << int(Strain::Shear);
        QTest::newRow("compression") << int(Strain::Compression);
        QTest::newRow("polydispersity at fixed phi") << int(Strain::PolydispersityFixedPhi);
    }
    void neighborListSurvivesStrainSteps() {
        QFETCH(int, strain);
        Packing<double> p = randomPacking(spec(64, 1.0, 0.23, 5));
        NeighborList<double> list(0.1);
        std::mt19937_64 rng(11);
        const double dq = Strain(strain) == Strain::Compression ? -2e-3 * p.box.area() : 2e-3;
        const int steps = 200;
        for (int k = 0; k < steps; ++k) {
            applyAffineStrain(p, Strain(strain), dq);
            for (int i = 0; i < p.positions.size(); ++i)
                p.positions[i] += 1e-4 * (2 * uniform01(rng) - 1);
            list.update(p);
            QVERIFY(pairsOf(contactsAmong(p, list.pairs())) ==
                    pairsOf(contactsAmong(p, findPairs(p, 0.0, NeighborMethod::AllImages))));
        }
        // Steps of 2e-3 (and 1e-4 of noise) use up a skin of 0.1 within tens of steps, not one.
        QVERIFY2(list.rebuilds() > 1 && list.rebuilds() < steps / 5,
                 qPrintable(QString::number(list.rebuilds())));
    }

    void neighborListSeesDeltaChange() {
        // New delta at the same positions (a relabelled or re-read packing) changes the pair
        // diameters by up to eta/2 = 0.15, more than the skin: the reused list must not miss the
        // new contacts.
        const Packing<double> p = randomPacking(spec(64, 1.0, 0.23, 5));
        Packing<double> q = p;
        q.delta = -p.delta;
        const auto fresh = pairsOf(contactsOf(q));
        const auto old = findPairs(p, 0.1);
        QVERIFY(!std::includes(old.begin(), old.end(), fresh.begin(), fresh.end()));
        Interaction<double> interaction;
        interaction.energy(p);
        QVERIFY(pairsOf(interaction.contacts(q)) == fresh);
    }

    void invariance_data() {
        QTest::addColumn<int>("n");
        QTest::addColumn<double>("aspect");
        QTest::addColumn<double>("gamma");
        QTest::addColumn<bool>("longDouble");
        for (bool ld : {false, true}) {
            const char* tag = ld ? "long double" : "double";
            QTest::addRow("N=64 square gamma=0.23 %s", tag) << 64 << 1.0 << 0.23 << ld;
            QTest::addRow("N=64 wide gamma=1.7 %s", tag) << 64 << 0.6 << 1.7 << ld;
            QTest::addRow("N=256 tall gamma=-2.2 %s", tag) << 256 << 1.4 << -2.2 << ld;
            QTest::addRow("N=8 small box gamma=0.3 %s", tag) << 8 << 1.0 << 0.3 << ld;
        }
    }
    void invariance() {
        QFETCH(int, n);
        QFETCH(double, aspect);
        QFETCH(double, gamma);
        QFETCH(bool, longDouble);
        const RandomSpec s = spec(n, aspect, gamma, std::uint64_t(n + 40));
        longDouble ? checkInvariance<long double>(s) : checkInvariance<double>(s);
    }
};

QTEST_APPLESS_MAIN(TestNeighbors)
#include "test_neighbors.moc"
