// Contact changes: located, classified, and with the paper's signatures (Secs. III A-E):
// at a point change U (or H) and dU/dq are continuous while G jumps (alpha = 2) or only dG/dq jumps
// (alpha = 5/2); at a jump change U itself jumps. Hyperstatic windows between a contact added and
// one removed shrink with the pressure (figure WidthHyperstatic).
#include "ProtocolFixtures.hpp"
#include "io/EventsFile.hpp"
#include "io/PackingFile.hpp"
#include "protocols/Preset.hpp"
#include <QtTest>

using namespace jamscope;
using fixtures::Real;

namespace {

RunResult<Real> shearAtPhi(double alpha, double to, double refine = 1e-9) {
    QuasistaticProtocol<Real> proto(fixtures::jammed(1e-3, alpha),
                                    fixtures::spec(Protocol::Shear, Ensemble::FixedPhi));
    RunSettings r = fixtures::run(to, 1e-3);
    r.refine = refine;
    return runStrain(proto, r);
}

const ContactChange* first(const RunResult<Real>& r, ChangeType type) {
    for (const auto& e : r.events)
        if (e.type == type)
            return &e;
    return nullptr;
}

// G along the path at strain q (minimized from the initial state in small steps).
double modulusAt(double alpha, double q) {
    QuasistaticProtocol<Real> proto(fixtures::jammed(1e-3, alpha),
                                    fixtures::spec(Protocol::Shear, Ensemble::FixedPhi));
    runStrain(proto, fixtures::run(q, 1e-3));
    return double(proto.record().modulus);
}

QString name(ChangeType t) {
    return QString::fromStdString(toString(t));
}

// Minimizations spent on events (all but one per step) and events found, summed over runs.
struct LocatorCost {
    double minimizations = 0, events = 0;
};

// The same run with both event locators: the predicted one must find the events of bisection
// (the same type and contacts, strains within the wider bracket) with fewer minimizations. Adds
// what the predicted locator spent to `cost`.
void compareLocators(const Packing<Real>& start, const ProtocolSpec& spec, RunSettings run,
                     LocatorCost& cost) {
    QuasistaticProtocol<Real> a(start, spec);
    QuasistaticProtocol<Real> b = a;
    run.locator = EventLocator::Bisection;
    const RunResult<Real> bisected = runStrain(a, run);
    run.locator = EventLocator::Predicted;
    const RunResult<Real> predicted = runStrain(b, run);
    QVERIFY2(bisected.stopReason.empty() && predicted.stopReason.empty(),
             (bisected.stopReason + predicted.stopReason).c_str());
    QVERIFY(!bisected.events.empty());
    QCOMPARE(predicted.events.size(), bisected.events.size());
    for (std::size_t k = 0; k < bisected.events.size(); ++k) {
        const ContactChange &e = bisected.events[k], &f = predicted.events[k];
        QCOMPARE(name(f.type), name(e.type));
        QVERIFY(f.added == e.added && f.removed == e.removed);
        // Within the wider bracket, and a half more: at a jump that starts with a contact
        // opening, the states within ~1e-10 of the opening come out on either side depending on
        // the state the minimization starts from (docs/events.md), so brackets of 1e-9 from
        // different trial strains can miss each other by that much.
        const double width = std::max(e.bracketHigh - e.bracketLow, f.bracketHigh - f.bracketLow);
        QVERIFY2(
            std::abs(f.strain - e.strain) <= 1.5 * width,
            qPrintable(
                QString("%1: %2 %3").arg(k).arg(f.strain, 0, 'g', 15).arg(e.strain, 0, 'g', 15)));
        QVERIFY(f.bracketHigh - f.bracketLow <= run.refine * (1 + 1e-6));
    }
    QVERIFY2(
        predicted.minimizations < bisected.minimizations,
        qPrintable(QString("%1 vs %2").arg(predicted.minimizations).arg(bisected.minimizations)));
    cost.minimizations += double(predicted.minimizations) - double(predicted.records.size() - 1);
    cost.events += double(predicted.events.size());
}

// Shears the N = 16 packing p at fixed phi to gamma = `to` in steps of 1e-3: its one change is
// the unjamming, which removes all 31 contacts.
ContactChange unjammingUnderShear(const Packing<Real>& p, double to) {
    QuasistaticProtocol<Real> proto(p, fixtures::spec(Protocol::Shear, Ensemble::FixedPhi));
    const RunResult<Real> r = runStrain(proto, fixtures::run(to, 1e-3));
    if (r.events.size() != 1 || r.events.front().jamming != JammingChange::Unjamming ||
        !r.events.front().added.empty() || r.events.front().removed.size() != 31)
        throw std::runtime_error("not one unjamming of the 31 contacts");
    return r.events.front();
}

} // namespace

class TestEvents : public QObject {
    Q_OBJECT
private slots:
    // alpha = 2, fixed phi: across a point change bracketed to w = 1e-9, U changes by only
    // dU/dq w (continuous), the stress by O(G w) (continuous first derivative), while G jumps by
    // a finite amount. Across a jump U drops by far more than any O(w) term.
    void pointAndJumpSignaturesLinearSprings() {
        const RunResult<Real> r = shearAtPhi(2, 0.016);
        const ContactChange* point = first(r, ChangeType::Point);
        const ContactChange* jump = first(r, ChangeType::Jump);
        QVERIFY(point && jump);
        const double w = point->bracketHigh - point->bracketLow;
        QVERIFY(w <= 1e-9);
        // Scales of this packing (N = 16, p = 1e-3): A ~ 16, |Sigma| < 1e-2, |G| < 1.
        QVERIFY2(std::abs(point->dEnergy) < 16 * 1e-2 * w * 10,
                 qPrintable(QString::number(point->dEnergy)));
        QVERIFY(std::abs(point->dModulus) > 1e-3);
        QVERIFY(point->added.size() + point->removed.size() == 1);
        QVERIFY(point->displacementExcess < 1e-12);
        QVERIFY(std::abs(jump->dEnergy) > 1e-7);
        QVERIFY(jump->dEnergy < 0); // a jump goes downhill
        QVERIFY(jump->displacementExcess > 1e-4);
    }

    // The jump in G at a point change does not shrink with the bracket (alpha = 2), but it does
    // for alpha = 5/2, where the changing contact's stiffness 1.5 x^(1/2) grows from zero with its
    // overlap x ~ |q - q*|: dG ~ sqrt(d), d the distance from q* to the bracket end on the side
    // where the contact exists. (Where q* falls inside each bracket is arbitrary, so the ratio of
    // two brackets' dG is the square root of their d ratio, not of their width ratio.)
    void modulusContinuityDependsOnAlpha() {
        const ContactChange lin9 = *first(shearAtPhi(2, 0.013, 1e-9), ChangeType::Point);
        const ContactChange lin11 = *first(shearAtPhi(2, 0.013, 1e-11), ChangeType::Point);
        QVERIFY(std::abs(lin11.dModulus / lin9.dModulus - 1) < 0.05);
        const ContactChange hz9 = *first(shearAtPhi(2.5, 0.006, 1e-9), ChangeType::Point);
        const ContactChange hz11 = *first(shearAtPhi(2.5, 0.006, 1e-11), ChangeType::Point);
        const ContactChange hz14 = *first(shearAtPhi(2.5, 0.006, 1e-14), ChangeType::Point);
        QVERIFY(std::abs(hz9.strain - hz11.strain) < 1e-9);
        QCOMPARE(hz9.removed.size() + hz9.added.size(), std::size_t(1));
        const double qStar = hz14.strain; // known to 5e-15, far below d at 1e-11
        const bool removed = !hz9.removed.empty();
        auto reach = [&](const ContactChange& e) {
            return removed ? qStar - e.bracketLow : e.bracketHigh - qStar;
        };
        const double ratio = std::abs(hz11.dModulus / hz9.dModulus);
        const double expected = std::sqrt(reach(hz11) / reach(hz9));
        QVERIFY2(expected < 0.5 && std::abs(ratio / expected - 1) < 0.1,
                 qPrintable(QString("%1 %2").arg(ratio).arg(expected)));
        // Hertzian: dG/dq jumps. The slope just after the change differs from the slope just
        // before by far more than the slope changes over the same distance elsewhere.
        const double q = hz11.strain, d = 1e-4;
        const double before = (modulusAt(2.5, q - d) - modulusAt(2.5, q - 2 * d)) / d;
        const double after = (modulusAt(2.5, q + 2 * d) - modulusAt(2.5, q + d)) / d;
        const double qs = q - 10 * d; // no change between qs - 2d and qs + 2d
        const double smoothBefore = (modulusAt(2.5, qs - d) - modulusAt(2.5, qs - 2 * d)) / d;
        const double smoothAfter = (modulusAt(2.5, qs + 2 * d) - modulusAt(2.5, qs + d)) / d;
        QVERIFY2(std::abs(after - before) > 10 * std::abs(smoothAfter - smoothBefore),
                 qPrintable(QString("%1 %2 / %3 %4")
                                .arg(before)
                                .arg(after)
                                .arg(smoothBefore)
                                .arg(smoothAfter)));
    }

    // Brackets shrink to the requested width, down to 1e-12.
    void refinementReachesTheRequestedWidth() {
        for (double width : {1e-8, 1e-10, 1e-12}) {
            const RunResult<Real> r = shearAtPhi(2, 0.013, width);
            QVERIFY(!r.events.empty());
            for (const auto& e : r.events) {
                QVERIFY(e.bracketHigh > e.bracketLow);
                QVERIFY2(e.bracketHigh - e.bracketLow <= width * (1 + 1e-6),
                         qPrintable(QString::number(e.bracketHigh - e.bracketLow)));
            }
        }
    }

    // A jump change stays one jump however narrow the bracket. Within ~1e-11 past the fold the
    // opened contact leaves a hypostatic backbone whose forces along the floppy mode are below the
    // tolerance; unless the minimizer treats that balanced but loaded state as a saddle, the jump
    // is reported as two point changes (a contact removed, then the rearrangement).
    void jumpStaysOneEventAtAnyBracket() {
        for (const Ensemble ensemble : {Ensemble::FixedPressure, Ensemble::FixedPhi}) {
            const bool atPressure = ensemble == Ensemble::FixedPressure;
            const double pressure = atPressure ? 1e-4 : 1e-3;
            const double to = atPressure ? 0.0045 : 0.0052; // just past each fixture's jump
            std::vector<ContactChange> jumps;
            for (double width : {1e-9, 1e-12, 1e-14}) {
                QuasistaticProtocol<Real> proto(
                    fixtures::jammed(pressure),
                    fixtures::spec(Protocol::Shear, ensemble, atPressure ? pressure : 0));
                RunSettings run = fixtures::run(to, 1e-5);
                run.refine = width;
                const RunResult<Real> r = runStrain(proto, run);
                QVERIFY2(r.stopReason.empty(), r.stopReason.c_str());
                QCOMPARE(int(r.events.size()), 1);
                const ContactChange& e = r.events.front();
                QCOMPARE(name(e.type), QString("jump"));
                QVERIFY(!e.added.empty() && !e.removed.empty());
                QVERIFY(e.displacementExcess > 1e-3);
                QVERIFY(e.bracketHigh - e.bracketLow <= width * (1 + 1e-6));
                jumps.push_back(e);
            }
            for (const auto& e : jumps) {
                QVERIFY(e.added == jumps.front().added && e.removed == jumps.front().removed);
                QVERIFY(std::abs(e.strain - jumps.back().strain) < 1e-9);
            }
        }
    }

    // The adaptive stepper finds the same events as a fine uniform run (same contacts, same type,
    // strains within the brackets) with far fewer minimizations.
    void adaptiveFindsTheSameEvents() {
        QuasistaticProtocol<Real> a(fixtures::jammed(1e-4),
                                    fixtures::spec(Protocol::Shear, Ensemble::FixedPressure, 1e-4));
        QuasistaticProtocol<Real> b = a;
        const RunResult<Real> fine = runStrain(a, fixtures::run(0.03, 2e-5));
        const RunResult<Real> fast = runStrain(b, fixtures::run(0.03, 1e-4, true));
        QCOMPARE(fast.events.size(), fine.events.size());
        QVERIFY(fine.events.size() >= 6);
        for (std::size_t k = 0; k < fine.events.size(); ++k) {
            QCOMPARE(name(fast.events[k].type), name(fine.events[k].type));
            QVERIFY(fast.events[k].added == fine.events[k].added);
            QVERIFY(fast.events[k].removed == fine.events[k].removed);
            QVERIFY2(std::abs(fast.events[k].strain - fine.events[k].strain) < 2e-9,
                     qPrintable(QString("%1 %2 %3")
                                    .arg(k)
                                    .arg(fast.events[k].strain, 0, 'g', 12)
                                    .arg(fine.events[k].strain, 0, 'g', 12)));
        }
        QVERIFY(fast.minimizations * 3 < fine.minimizations);
    }

    // Figure WidthHyperstatic: at fixed p, a contact added at q1 and another removed at q2 > q1;
    // the hyperstatic window q2 - q1 is linear in p_t and vanishes as p_t -> 0.
    void hyperstaticWindowShrinksWithPressure() {
        std::vector<double> widths;
        for (double pt : {1e-4, 5e-5, 2.5e-5}) {
            QuasistaticProtocol<Real> proto(
                fixtures::jammed(1e-4),
                fixtures::spec(Protocol::Shear, Ensemble::FixedPressure, pt));
            const RunResult<Real> r = runStrain(proto, fixtures::run(0.0135, 2e-4, true));
            // The first contact added after the initial jump, and the next one removed.
            double q1 = -1, q2 = -1;
            for (const auto& e : r.events) {
                if (e.type != ChangeType::Point)
                    continue;
                if (q1 < 0 && e.added.size() == 1 && e.removed.empty())
                    q1 = e.strain;
                else if (q1 >= 0 && e.removed.size() == 1 && e.added.empty()) {
                    q2 = e.strain;
                    break;
                }
            }
            QVERIFY(q1 > 0 && q2 > q1);
            widths.push_back(q2 - q1);
        }
        QVERIFY(widths[0] > widths[1] && widths[1] > widths[2]);
        // Linear in p_t with a common zero-pressure limit: halving p_t halves the width.
        QVERIFY2(std::abs(widths[1] / widths[0] - 0.5) < 0.05,
                 qPrintable(QString::number(widths[1] / widths[0])));
        QVERIFY(std::abs(widths[2] / widths[1] - 0.5) < 0.05);
    }

    // Issue 11: the 8 x 8 crystal under polydispersity strain at p_t = 1e-4 (the CLI's `generate
    // --crystal --nx 8 --ny 8 --phi 0.91 --seed 2`, `strain --protocol poly --ensemble pressure`).
    // Near eta = 4.44e-4 a disk with three contacts is released and, 1e-9 later, captured again:
    // the captured disk moves by a fraction of its cage (about the overlap scale, 7e-5), which the
    // old absolute threshold of 1e-6 on every disk's displacement called a jump. The backbone's
    // contact overlaps change continuously: both are point changes.
    void rattlerCapturesArePointChanges() {
        CrystalSpec c;
        c.nx = c.ny = 8;
        c.phi = 0.91;
        c.seed = 2;
        QuasistaticProtocol<Real> proto(
            hexagonalCrystal<Real>(c),
            fixtures::spec(Protocol::Polydispersity, Ensemble::FixedPressure, 1e-4));
        const RunResult<Real> r = runStrain(proto, fixtures::run(4.5e-4, 5e-6));
        bool captured = false;
        for (const auto& e : r.events) {
            QVERIFY2(
                e.type == ChangeType::Point,
                qPrintable(
                    QString("%1: %2 / %3").arg(e.strain).arg(e.overlapExcess).arg(e.overlapScale)));
            QVERIFY(e.overlapExcess < 0.1 * jumpFraction * e.overlapScale);
            captured = captured || (e.added.size() == 3 && e.removed.empty());
        }
        QVERIFY(captured);
    }

    // The criterion is relative to the overlap scale, which follows p_t: the N = 16 packing's
    // first jump under shear at fixed pressure moves the disks by about 0.03 <sigma> at every
    // p_t, and its overlap excess stays far above jumpFraction of the mean overlap while the
    // point changes stay far below it.
    void classificationFollowsThePressureScale() {
        for (double pt : {1e-4, 1e-6}) {
            QuasistaticProtocol<Real> proto(
                fixtures::jammed(pt), fixtures::spec(Protocol::Shear, Ensemble::FixedPressure, pt));
            const RunResult<Real> r = runStrain(proto, fixtures::run(0.0045, 2e-5));
            const ContactChange* jump = first(r, ChangeType::Jump);
            QVERIFY(jump);
            QVERIFY2(
                jump->overlapExcess > 10 * jumpFraction * jump->overlapScale,
                qPrintable(QString("%1 / %2").arg(jump->overlapExcess).arg(jump->overlapScale)));
            QVERIFY(jump->overlapScale > 0.5 * pt && jump->overlapScale < 2 * pt);
            for (const auto& e : r.events)
                if (e.type == ChangeType::Point)
                    QVERIFY(e.overlapExcess < 1e-3 * jumpFraction * e.overlapScale);
        }
    }

    // The predicted event locator finds the events of bisection on every shipped preset and on
    // seeded disordered packings of N = 64 (p = 1e-4, seed 1, as in the benchmarks) sheared at
    // fixed phi and at fixed pressure, with fewer minimizations in every run. Over these runs it
    // spends 5.3 minimizations per change (bisection 19; from 2.2 to 9 per run: a fold, a
    // Hertzian contact and a rattler caged by a third contact cost most); six is the bound here.
    // The N = 1024 benchmarks spend about 4 (docs/benchmarks.md).
    void predictedLocatorMatchesBisection() {
        LocatorCost cost;
        for (const std::string& n : presetNames()) {
            const Preset p = loadPreset(n);
            compareLocators(readPacking<Real>(p.packingPath),
                            fixtures::spec(p.protocol, p.ensemble, p.pressure),
                            fixtures::run(p.to, p.step), cost);
        }
        JammingSpec s;
        s.n = 64;
        s.pressure = 1e-4;
        s.seed = 1;
        const Packing<Real> p = generateJammed<Real>(s).packing;
        for (const Ensemble e : {Ensemble::FixedPhi, Ensemble::FixedPressure})
            compareLocators(p, fixtures::spec(Protocol::Shear, e, 1e-4), fixtures::run(0.004, 2e-4),
                            cost);
        qInfo("predicted locator: %.0f minimizations for %.0f events (%.2f per change)",
              cost.minimizations, cost.events, cost.minimizations / cost.events);
        QVERIFY2(cost.minimizations <= 6 * cost.events,
                 qPrintable(QString("%1 minimizations for %2 events")
                                .arg(cost.minimizations)
                                .arg(cost.events)));
    }

    // Compressed from below jamming (random unjammed packings of N = 16 at phi = 0.8, seeds 1-3)
    // through the jamming onset: the first contacts form with overlaps growing from zero, a
    // point change. No disk carries load on both sides, and the unjammed side's disks are
    // anywhere in their cages, so the old classifier's fit on the jammed side's disks called
    // it a jump for some seeds. The jammed side's overlaps extrapolated back to the unjammed
    // side (docs/events.md) are <= 0; its mean overlap is bounded by the bracket width times
    // dh/dphi (of order <sigma>).
    void compressionThroughJammingIsAPointChange() {
        for (const unsigned seed : {1u, 2u, 3u}) {
            JammingSpec s;
            s.n = 16;
            s.phi = 0.8;
            s.seed = seed;
            QuasistaticProtocol<Real> proto(
                generateJammed<Real>(s).packing,
                fixtures::spec(Protocol::Compression, Ensemble::FixedPhi));
            QCOMPARE(proto.record().contacts, 0);
            const RunResult<Real> r = runStrain(proto, fixtures::run(0.835, 1e-3));
            QVERIFY(r.stopReason.empty());
            QVERIFY(!r.events.empty());
            const ContactChange& onset = r.events.front();
            QCOMPARE(QString::fromStdString(toString(onset.jamming)), QString("onset"));
            QVERIFY2(onset.type == ChangeType::Point, qPrintable(QString("seed %1: %2 / %3")
                                                                     .arg(seed)
                                                                     .arg(onset.overlapExcess)
                                                                     .arg(onset.overlapScale)));
            QVERIFY(onset.removed.empty() && onset.added.size() >= 29);
            QVERIFY(onset.overlapExcess <= 1e-3 * jumpFraction * onset.overlapScale);
            QVERIFY(onset.overlapScale > 0);
            QVERIFY(onset.overlapScale < onset.bracketHigh - onset.bracketLow);
            for (std::size_t k = 1; k < r.events.size(); ++k)
                QCOMPARE(QString::fromStdString(toString(r.events[k].jamming)), QString("none"));
            // As the events file and the app's event table name it.
            QCOMPARE(QString::fromStdString(typeLabel(onset)), QString("point (jamming onset)"));
            const std::string json = eventsJson({onset});
            QVERIFY(json.find("\"type\": \"point\"") != std::string::npos);
            QVERIFY(json.find("\"jamming\": \"onset\"") != std::string::npos);
        }
    }

    // Shear at fixed phi unjams the N = 16 packing (seed 5, generated at p = 1e-5) by a
    // rearrangement near gamma = 0.0039: from a jammed state with finite stress (dU = -1e-7)
    // into an unjammed one, a discontinuity of Sigma and a jump. Seed 1 unjams continuously
    // (its pressure falls to zero with all its contacts), a point change.
    void shearUnjammingAtFixedPhi() {
        const ContactChange e = unjammingUnderShear(fixtures::jammed(1e-5), 0.005);
        QCOMPARE(name(e.type), QString("jump"));
        QVERIFY(e.overlapExcess > 10 * jumpFraction * e.overlapScale);
        QVERIFY(e.dEnergy < -1e-8);

        JammingSpec s;
        s.n = 16;
        s.pressure = 1e-5;
        s.seed = 1;
        const ContactChange f = unjammingUnderShear(generateJammed<Real>(s).packing, 0.007);
        QCOMPARE(name(f.type), QString("point"));
        QVERIFY(f.overlapExcess <= 1e-3 * jumpFraction * f.overlapScale);
        QVERIFY(std::abs(f.dEnergy) < 1e-18);
    }

    // The hexagonal crystal becomes a disordered crystal through point changes only (Sec. III F).
    void crystalToDisorderedCrystalByPointChangesOnly() {
        CrystalSpec c;
        c.phi = 0.92;
        QuasistaticProtocol<Real> proto(
            hexagonalCrystal<Real>(c),
            fixtures::spec(Protocol::Polydispersity, Ensemble::FixedPhi));
        const int z0 = proto.record().contacts;
        QCOMPARE(z0, 48);
        const RunResult<Real> r = runStrain(proto, fixtures::run(0.3, 2e-3, true));
        QVERIFY(r.events.size() >= 5);
        for (const auto& e : r.events)
            QCOMPARE(name(e.type), QString("point"));
        QVERIFY(proto.record().contacts < z0);
        QVERIFY(proto.record().contacts >= proto.record().contactsIso);
    }
};

QTEST_APPLESS_MAIN(TestEvents)
#include "test_events.moc"
