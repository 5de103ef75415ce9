// Phi-strain landscapes (paper Sec. III C): the labels of the cells, the families as connected
// regions, the exact rebuild of a cell, the independence of columns and of the thread count, the
// typing of boundaries (Sigma continuous across point boundaries, not across jumps; point
// boundaries crossed the same way backwards), the pressure rate against finite differences, the
// merge of two point-change lines as p -> 0, and cancel and resume.
#include "Error.hpp"
#include "Fixtures.hpp"
#include "LandscapeFixtures.hpp"
#include "landscape/Boundaries.hpp"
#include "landscape/ParallelFor.hpp"
#include "landscape/StrainSensitivity.hpp"
#include "packing/Interaction.hpp"
#include "protocols/StrainRun.hpp"
#include <QtTest>
#include <atomic>
#include <limits>
#include <set>

using namespace jamscope;
using landscapeFixtures::an;
using landscapeFixtures::ls;
using landscapeFixtures::Real;

namespace {

/// The strain run at fixed phi from packing p to strain q; the state reached and the changes.
RunResult<Real> strainTo(const Packing<Real>& p, double q, QuasistaticProtocol<Real>*& out) {
    static std::unique_ptr<QuasistaticProtocol<Real>> keep;
    keep = std::make_unique<QuasistaticProtocol<Real>>(p, strainProtocolSpec(ls().spec, nullptr));
    RunSettings run;
    run.target = q;
    run.step = ls().spec.strainAxis.step;
    out = keep.get();
    return runStrain(*keep, run);
}

/// How much the stress slope dSigma/dq changes over one step inside the family of (j, k), from
/// its neighbour on the far side of a boundary; NaN if that neighbour is in another class.
double slopeChange(const Landscape<Real>& l, const LandscapeAnalysis& a, int j, int k,
                   int outward) {
    const int n = j + outward;
    if (n < 0 || n >= a.columns || a.family(n, k) != a.family(j, k))
        return std::numeric_limits<double>::quiet_NaN();
    return std::abs(double(l.cell(n, k).stressRate - l.cell(j, k).stressRate));
}

/// Sigma across the strain boundaries between jammed cells: the residual against the two-sided
/// linear prediction, relative to w max|dSigma/dq|, is at most the O(w^2) term of a continuous
/// path, w |d2Sigma/dq2| w, estimated from the change of the slope over one step inside each
/// family (where a family is one cell wide, from the other side alone). Counts the boundaries
/// checked.
std::pair<int, int> checkStressContinuity(const Landscape<Real>& l, const LandscapeAnalysis& a) {
    int points = 0, jumps = 0;
    for (const Boundary& b : a.boundaries) {
        if (b.direction != EdgeDirection::Strain)
            continue;
        const LandscapeCell<Real>& ca = l.cell(b.column, b.row);
        const LandscapeCell<Real>& cb = l.cell(b.column + 1, b.row);
        if (!ca.jammed || !cb.jammed)
            continue;
        const double w = double(cb.box.gamma - ca.box.gamma);
        double ga = slopeChange(l, a, b.column, b.row, -1);
        double gb = slopeChange(l, a, b.column + 1, b.row, +1);
        if (std::isnan(ga) && std::isnan(gb))
            continue;
        ga = std::isnan(ga) ? gb : ga;
        gb = std::isnan(gb) ? ga : gb;
        const double scale =
            w * std::max(std::abs(double(ca.stressRate)), std::abs(double(cb.stressRate)));
        const double tolerance = (w * (ga + gb) + 1e-15) / scale;
        const double r = kinkResidual(double(ca.stress), double(cb.stress), double(ca.stressRate),
                                      double(cb.stressRate), w);
        if (r != b.stressResidual) {
            qWarning("row %d: residual %g stored as %g", b.row, r, b.stressResidual);
            return {-1, -1};
        }
        if (b.type == ChangeType::Point && b.events == 1) {
            ++points;
            if (!(r <= tolerance)) {
                qWarning("point boundary at row %d: %g > %g", b.row, r, tolerance);
                return {-1, -1};
            }
        } else if (b.type == ChangeType::Jump) {
            ++jumps;
            const double worst = std::max({r, b.pressureResidual, b.displacementResidual});
            if (!(worst > 2 * tolerance)) {
                qWarning("jump boundary at row %d: %g <= 2 x %g", b.row, worst, tolerance);
                return {-1, -1};
            }
        }
    }
    return {points, jumps};
}

/// The landscape around the tip of the shear preset's hyperstatic wedge (computed once).
const Landscape<Real>& tip() {
    static const Landscape<Real> t = [] {
        LandscapeSpec s = landscapeFixtures::spec();
        s.strainAxis = parseAxis("0.043:0.048:2.5e-4", "strain");
        s.phiAxis = parseAxis("0.8204:0.8226:1e-4", "phi");
        return landscapeFixtures::compute(s, 2);
    }();
    return t;
}

} // namespace

class TestLandscape : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(ls().complete());
        // The test grid has what the tests below look at.
        int iso = 0, hyper = 0, unjammed = 0;
        for (const Family& f : an().families)
            (f.excess() == 0 ? iso : hyper)++;
        for (int x : an().cellFamily)
            unjammed += x == kUnjammed ? 1 : 0;
        QVERIFY(iso >= 2 && hyper >= 2 && unjammed > 0);
        int strainPoint = 0, strainJump = 0, phiPoint = 0, phiJump = 0;
        for (const Boundary& b : an().boundaries)
            (b.direction == EdgeDirection::Strain
                 ? (b.type == ChangeType::Point ? strainPoint : strainJump)
                 : (b.type == ChangeType::Point ? phiPoint : phiJump))++;
        QVERIFY(strainPoint > 5 && strainJump > 5 && phiPoint > 5 && phiJump > 2);
    }

    // Every isostatic cell has N_c = N_c^iso, every hyperstatic one N_c > N_c^iso, and a cell is
    // unjammed exactly when p <= the threshold (1e-12).
    void labelsMatchTheContacts() {
        const double threshold = ls().spec.jammedPressure;
        int cells = 0;
        for (int j = 0; j < an().columns; ++j)
            for (int k = 0; k < an().rows; ++k) {
                const LandscapeCell<Real>& c = ls().cell(j, k);
                QVERIFY(c.computed);
                ++cells;
                const int f = an().family(j, k);
                if (c.pressure <= threshold) {
                    QCOMPARE(f, kUnjammed);
                    QVERIFY(!c.jammed);
                    continue;
                }
                QVERIFY(c.jammed && f >= 0);
                const Family& fam = an().families[f];
                QCOMPARE(c.contacts, fam.contacts);
                QCOMPARE(c.contactsIso, fam.contactsIso);
                if (fam.excess() == 0)
                    QCOMPARE(c.contacts, c.contactsIso);
                else
                    QVERIFY2(c.contacts > c.contactsIso, "a family is isostatic or hyperstatic");
                QCOMPARE(c.excess(), fam.excess());
                QCOMPARE(c.z, 2.0 * c.contacts / (ls().source.size() - c.rattlers));
            }
        QCOMPARE(cells, 13 * 33);
    }

    // A family is one network, 4-connected and maximal: no 4-neighbour of it has its network
    // without being in it; the same network in two places gives two families.
    void familiesAreMaximalConnectedRegions() {
        const LandscapeAnalysis& a = an();
        for (int f = 0; f < int(a.families.size()); ++f) {
            std::set<std::pair<int, int>> seen, todo;
            for (int j = 0; j < a.columns && todo.empty(); ++j)
                for (int k = 0; k < a.rows && todo.empty(); ++k)
                    if (a.family(j, k) == f)
                        todo.insert({j, k});
            while (!todo.empty()) {
                const auto [j, k] = *todo.begin();
                todo.erase(todo.begin());
                seen.insert({j, k});
                QCOMPARE(a.network(j, k), a.families[f].network);
                const int n[4][2] = {{j - 1, k}, {j + 1, k}, {j, k - 1}, {j, k + 1}};
                for (const auto& q : n) {
                    if (q[0] < 0 || q[0] >= a.columns || q[1] < 0 || q[1] >= a.rows)
                        continue;
                    const bool sameNetwork = a.network(q[0], q[1]) == a.families[f].network &&
                                             ls().cell(q[0], q[1]).jammed;
                    QCOMPARE(a.family(q[0], q[1]) == f, sameNetwork);
                    if (sameNetwork && !seen.count({q[0], q[1]}))
                        todo.insert({q[0], q[1]});
                }
            }
            QCOMPARE(int(seen.size()), a.families[f].cells);
            const Axis& q = ls().spec.strainAxis;
            const Axis& p = ls().spec.phiAxis;
            QCOMPARE(a.families[f].area, a.families[f].cells * q.step * p.step);
        }
        // This grid has a network in two separate regions (isostatic windows between wedges).
        std::set<int> networks;
        bool repeated = false;
        for (const Family& f : a.families)
            repeated = repeated || !networks.insert(f.network).second;
        QVERIFY(repeated);
    }

    // The stored state of a cell is its minimized packing: rebuilt, it has the stored network,
    // contacts and pressure.
    void cellsRebuildExactly() {
        for (int j = 0; j < an().columns; j += 3)
            for (int k = 0; k < an().rows; k += 4) {
                const Packing<Real> p = ls().cellPacking(j, k);
                const StrainSensitivity<Real> s = strainSensitivity(p, Protocol::Shear);
                const LandscapeCell<Real>& c = ls().cell(j, k);
                QVERIFY(s.network == *c.network);
                QCOMPARE(s.pressure, c.pressure);
                QCOMPARE(s.stress, c.stress);
                QCOMPARE(double(p.packingFraction()), double(c.phi));
                QCOMPARE(double(p.box.gamma), ls().spec.strainAxis.value(j));
                QVERIFY(std::abs(c.phi - ls().spec.phiAxis.value(k)) < 1e-12);
                Vector<Real> f;
                Interaction<Real> interaction;
                interaction.forces(p, f);
                QVERIFY(forceBalance(f) < ls().spec.tolerance);
            }
    }

    // A column is an independent task: computed alone from its task, it is the same bit for bit
    // as in the full grid.
    void columnAloneEqualsColumnOfGrid() {
        for (int j : {0, 6, 12}) {
            const ColumnResult<Real> alone = runColumn(ls().task(j));
            const ColumnResult<Real>& grid = ls().columns[j];
            QVERIFY(alone.finished && alone.stopReason.empty());
            QCOMPARE(alone.minimizations, grid.minimizations);
            QCOMPARE(alone.cells.size(), grid.cells.size());
            for (std::size_t k = 0; k < alone.cells.size(); ++k)
                QVERIFY2(landscapeFixtures::sameCell(alone.cells[k], grid.cells[k]),
                         qPrintable(QString::number(k)));
            QCOMPARE(alone.events.size(), grid.events.size());
            for (std::size_t e = 0; e < alone.events.size(); ++e) {
                QVERIFY(
                    landscapeFixtures::sameChange(alone.events[e].change, grid.events[e].change));
                QCOMPARE(alone.events[e].cell, grid.events[e].cell);
                QVERIFY(*alone.events[e].after == *grid.events[e].after);
            }
        }
    }

    // 1 thread and 4 threads give the same file, byte for byte.
    void threadCountDoesNotChangeTheFile() {
        QTemporaryDir dir;
        const std::string one = dir.filePath("one.h5").toStdString();
        const std::string four = dir.filePath("four.h5").toStdString();
        const Landscape<Real> a = landscapeFixtures::compute(ls().spec, 1);
        const Landscape<Real> b = landscapeFixtures::compute(ls().spec, 4);
        writeLandscape(one, a, analyzeLandscape(a));
        writeLandscape(four, b, analyzeLandscape(b));
        const std::string x = landscapeFixtures::bytes(one), y = landscapeFixtures::bytes(four);
        QVERIFY(x.size() > 100000);
        QVERIFY(x == y);
    }

    // Across a boundary typed point with one change in the step, Sigma is continuous to the
    // grid's resolution: Sigma_b - Sigma_a lies in w [min, max] of the two slopes dSigma/dq up to
    // the O(w^2) term, bounded by w times how much the slope changes over one step inside each
    // family. Across a jump, Sigma, p or the positions break that by far more.
    void stressContinuousAcrossPointsNotAcrossJumps() {
        const auto [points, jumps] = checkStressContinuity(ls(), an());
        const auto [tipPoints, tipJumps] = checkStressContinuity(tip(), analyzeLandscape(tip()));
        QVERIFY(points >= 0 && tipPoints >= 0);
        QVERIFY2(
            points + tipPoints >= 10 && jumps >= 5,
            qPrintable(QString("%1 point, %2 jump").arg(points + tipPoints).arg(jumps + tipJumps)));
    }

    // Point changes are reversible (paper Sec. III C): a boundary typed point is crossed back from
    // the right cell to the left one through point changes only, ending in the left cell's
    // network; a jump boundary is not (it jumps, or ends elsewhere: hysteresis).
    void pointBoundariesAreCrossedBackwards() {
        int checked = 0;
        for (const Boundary& b : an().boundaries) {
            if (b.direction != EdgeDirection::Strain)
                continue;
            const LandscapeCell<Real>& ca = ls().cell(b.column, b.row);
            const LandscapeCell<Real>& cb = ls().cell(b.column + 1, b.row);
            if (!ca.jammed || !cb.jammed)
                continue;
            QuasistaticProtocol<Real>* end = nullptr;
            const RunResult<Real> r = strainTo(ls().cellPacking(b.column + 1, b.row),
                                               ls().spec.strainAxis.value(b.column), end);
            bool jumped = false;
            for (const ContactChange& c : r.events)
                jumped = jumped || c.type == ChangeType::Jump;
            const bool backToA = end->record().contactSet == *ca.network;
            if (b.type == ChangeType::Point)
                QVERIFY2(!jumped && backToA, qPrintable(QString("row %1").arg(b.row)));
            else
                QVERIFY2(jumped || !backToA, qPrintable(QString("row %1").arg(b.row)));
            ++checked;
        }
        QVERIFY(checked > 10);
    }

    // Along phi the type of a boundary is that of the column's located changes between the cells,
    // except at the jamming onset.
    void phiBoundariesCarryTheColumnsChanges() {
        for (const Boundary& b : an().boundaries) {
            if (b.direction != EdgeDirection::Phi)
                continue;
            int n = 0;
            bool jump = false;
            for (const ColumnEvent& e : ls().columns[b.column].events)
                if (e.cell == b.row + 1) {
                    ++n;
                    jump = jump || e.change.type == ChangeType::Jump;
                    QVERIFY(e.change.strain > ls().spec.phiAxis.value(b.row) - 1e-12);
                    QVERIFY(e.change.strain < ls().spec.phiAxis.value(b.row + 1) + 1e-12);
                }
            QVERIFY(n >= 1);
            QCOMPARE(b.events, n);
            // Compressed from an unjammed cell into a jammed one, the boundary is the jamming
            // onset, never a jump (core/landscape/Boundaries.cpp).
            const bool onset = b.familyA == kUnjammed && b.familyB != kUnjammed;
            QCOMPARE(b.type == ChangeType::Jump, jump && !onset);
        }
    }

    // dp/dq and dSigma/dq along the strain at fixed phi (linear response) against central
    // differences over minimized states, for shear and polydispersity strain.
    void pressureRateMatchesFiniteDifferences_data() {
        QTest::addColumn<int>("kind");
        QTest::newRow("shear") << int(Protocol::Shear);
        QTest::newRow("poly") << int(Protocol::Polydispersity);
    }
    void pressureRateMatchesFiniteDifferences() {
        QFETCH(int, kind);
        const Protocol strain = static_cast<Protocol>(kind);
        // A cell deep inside a family, so that +-2h crosses no change.
        const Packing<Real> p = ls().cellPacking(8, 4);
        QVERIFY(ls().cell(8, 4).jammed);
        ProtocolSpec spec;
        spec.protocol = strain;
        spec.minimizer.tolerance = 1e-14;
        const QuasistaticProtocol<Real> protocol(p, spec);
        const StrainSensitivity<Real> s = strainSensitivity(protocol.state(), strain);
        bool sameFamily = true; // every state minimized, with the same network
        auto pressureAt = [&](double dq) {
            MinimizationReport report;
            const Packing<Real> q = protocol.stepFrom(protocol.state(), dq, &report);
            const StrainSensitivity<Real> sq = strainSensitivity(q, strain);
            sameFamily =
                sameFamily && sq.network == s.network &&
                (report.converged() || report.status == MinimizationStatus::PrecisionFloor);
            return std::make_pair(double(sq.pressure), double(sq.stress));
        };
        const double h = 1e-5;
        const auto [p1, s1] = pressureAt(h);
        const auto [m1, t1] = pressureAt(-h);
        const auto [p2, s2] = pressureAt(2 * h);
        const auto [m2, t2] = pressureAt(-2 * h);
        QVERIFY(sameFamily);
        // Truncation from Richardson; the minimizer leaves p and Sigma uncertain by ~1e-14.
        const double dp1 = (p1 - m1) / (2 * h), dp2 = (p2 - m2) / (4 * h);
        const double tolP = 4 * std::abs(dp2 - dp1) / 3 + 2e-14 / h;
        JS_VERIFY_CLOSE(double(s.pressureRate), dp1, tolP);
        QVERIFY2(tolP < 1e-2 * std::abs(dp1), "the difference must resolve dp/dq");
        const double ds1 = (s1 - t1) / (2 * h), ds2 = (s2 - t2) / (4 * h);
        const double tolS = 4 * std::abs(ds2 - ds1) / 3 + 2e-14 / h;
        JS_VERIFY_CLOSE(double(s.stressRate), ds1, tolS);
        QVERIFY(tolS < 1e-2 * std::abs(ds1));
        // -G for shear (fixed box); for polydispersity strain at fixed phi the box grows with eta.
        if (strain == Protocol::Shear)
            QCOMPARE(s.stressRate, -s.modulus);
        else
            QVERIFY(std::abs(s.stressRate + s.modulus) > 100 * tolS);
    }

    // The paper's two lines of point changes that merge near the jamming line (figure
    // GammaPhiLandscape): around the shear preset's tip the hyperstatic wedge between two
    // isostatic families narrows as p -> 0 and ends on the jamming line, where the two isostatic
    // families, the wedge and the unjammed region meet.
    void pointLinesMergeAsPressureVanishes() {
        const LandscapeAnalysis a = analyzeLandscape(tip());
        QCOMPARE(int(a.merges.size()), 1);
        const MergePoint& m = a.merges[0];
        QVERIFY2(m.pressure < 1e-4, qPrintable(QString::number(m.pressure)));
        const Axis& q = tip().spec.strainAxis;
        const Axis& phi = tip().spec.phiAxis;
        const int j = int(std::lround((m.strain - q.start) / q.step));
        const int k = int(std::lround((m.phi - phi.start) / phi.step));
        std::set<int> around;
        for (int dj = -1; dj <= 1; ++dj)
            for (int dk = -1; dk <= 1; ++dk)
                if (j + dj >= 0 && j + dj < a.columns && k + dk >= 0 && k + dk < a.rows)
                    around.insert(a.family(j + dj, k + dk));
        QVERIFY(around.count(m.family) && around.count(m.familyA) && around.count(m.familyB) &&
                around.count(kUnjammed));
        // Both lines are point lines; the width extrapolates to zero at p = 0 within two steps.
        QVERIFY(m.rows >= 2);
        QVERIFY(m.lowestWidth > 0 && m.lowestPressure < 2e-4);
        QVERIFY2(std::abs(m.widthAtZeroPressure) < 2 * q.step,
                 qPrintable(QString::number(m.widthAtZeroPressure)));
        QVERIFY(m.widthPerPressure > 0);
    }

    // A cancelled computation keeps its finished columns; resumed from its file it ends in the same
    // file as an uninterrupted one.
    void cancelledRunResumesToTheSameFile() {
        QTemporaryDir dir;
        const std::string whole = dir.filePath("whole.h5").toStdString();
        const std::string part = dir.filePath("part.h5").toStdString();
        writeLandscape(whole, ls(), an());
        for (const int stopAfter : {4, 13 + 3}) { // in the columns, then in the seams
            std::atomic<bool> cancel{false};
            Landscape<Real> l = prepareLandscape(ls().spec, ls().source);
            ComputeSettings<Real> settings;
            settings.threads = 2;
            settings.cancel = &cancel;
            int done = 0;
            settings.onColumn = [&](const Landscape<Real>&, const ColumnResult<Real>&) {
                if (++done >= stopAfter)
                    cancel = true;
            };
            settings.onSeam = [&](const Landscape<Real>&, const SeamResult&) {
                if (++done >= stopAfter)
                    cancel = true;
            };
            computeLandscape(l, settings);
            QVERIFY(!l.complete());
            QVERIFY(l.finishedColumns() + l.finishedSeams() >= stopAfter);
            writeLandscape(part, l, analyzeLandscape(l));
            Landscape<Real> resumed = readLandscape<Real>(part).landscape;
            QCOMPARE(resumed.finishedColumns(), l.finishedColumns());
            ComputeSettings<Real> rest;
            rest.threads = 2;
            computeLandscape(resumed, rest);
            QVERIFY(resumed.complete());
            writeLandscape(part, resumed, analyzeLandscape(resumed));
            QVERIFY(landscapeFixtures::bytes(part) == landscapeFixtures::bytes(whole));
        }
    }

    void parallelForRunsEveryTaskOnce() {
        for (const int threads : {1, 3, 8}) {
            std::vector<std::atomic<int>> count(50);
            parallelFor(50, threads, [&](int k) { count[k]++; });
            for (const auto& c : count)
                QCOMPARE(c.load(), 1);
        }
        // On one thread the order is fixed: task 3 throws and nothing after it starts.
        std::atomic<int> ran{0};
        QVERIFY_EXCEPTION_THROWN(parallelFor(100, 1,
                                             [&](int k) {
                                                 ++ran;
                                                 if (k == 3)
                                                     throw BadInput("task 3");
                                             }),
                                 BadInput);
        QCOMPARE(ran.load(), 4);
        // On two threads the other thread may finish any number of tasks before the failure is
        // seen (tasks this short can all be done first), so only the rethrow and "each task at
        // most once" are certain.
        std::vector<std::atomic<int>> once(100);
        QVERIFY_EXCEPTION_THROWN(parallelFor(100, 2,
                                             [&](int k) {
                                                 once[k]++;
                                                 if (k == 3)
                                                     throw BadInput("task 3");
                                             }),
                                 BadInput);
        QCOMPARE(once[3].load(), 1);
        for (const auto& c : once)
            QVERIFY(c.load() <= 1);
        // stop() is asked before each task: once it is true, each thread starts at most the task
        // it had already taken, so at most 10 + (threads - 1) tasks run.
        std::atomic<int> started{0};
        parallelFor(
            100, 2, [&](int) { ++started; }, [&] { return started >= 10; });
        QVERIFY2(started >= 10 && started <= 11, qPrintable(QString::number(started.load())));
    }

    void badSpecsAreRefused() {
        QVERIFY_EXCEPTION_THROWN(parseAxis("0:1", "phi"), BadInput);
        QVERIFY_EXCEPTION_THROWN(parseAxis("0:1:0", "phi"), BadInput);
        QVERIFY_EXCEPTION_THROWN(parseAxis("1:0:0.1", "phi"), BadInput);
        QVERIFY_EXCEPTION_THROWN(parseAxis("0:1:1e-9", "phi"), BadInput);
        QVERIFY_EXCEPTION_THROWN(parseAxis("a:1:0.1", "phi"), BadInput);
        const Axis a = parseAxis("0.79:0.83:1e-4", "phi");
        QCOMPARE(a.count, 401);
        QVERIFY(std::abs(a.last() - 0.83) < 1e-12);
        QCOMPARE(parseAxis("0:0.05:0.02", "q").count, 3); // 0, 0.02, 0.04
        LandscapeSpec s = ls().spec;
        s.below = 0.9;
        QVERIFY_EXCEPTION_THROWN(s.validate(), BadInput);
        s = ls().spec;
        s.strain = Protocol::Compression;
        QVERIFY_EXCEPTION_THROWN(s.validate(), BadInput);
        QVERIFY_EXCEPTION_THROWN(parseLandscapeKind("compress"), BadInput);
        // A polydispersity strain that makes a diameter <= 0 is bad input, not a crash.
        s = ls().spec;
        s.strain = Protocol::Polydispersity;
        s.strainAxis = parseAxis("0.2:10:1", "eta");
        QVERIFY_EXCEPTION_THROWN(prepareLandscape(s, ls().source), BadInput);
    }
};

QTEST_APPLESS_MAIN(TestLandscape)
#include "test_landscape.moc"
