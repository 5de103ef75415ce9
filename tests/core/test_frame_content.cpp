// What a session's frames carry (core/session/FrameContent.hpp): what the scene hides (the motion
// field, the per-disk pressure) is left out of its frames without changing the run (the same
// states and the same events, bit for bit, as with everything shown), showing it again builds the
// current frame with it, and a frame without per-disk pressure gives it from its contacts.
#include "ProtocolFixtures.hpp"
#include "session/Session.hpp"
#include <QtTest>
#include <cmath>

using namespace jamscope;

namespace {

constexpr FrameContent everything{true, true};
constexpr FrameContent bare{false, false};

SessionSettings shearSettings(const FrameContent& content) {
    SessionSettings s;
    s.spec = fixtures::spec(Protocol::Shear, Ensemble::FixedPhi);
    s.step = 1e-3;
    s.content = content;
    return s;
}

// The N = 16 fixture sheared at fixed phi to 0.016 (a jump near 0.0046, point changes at 0.0120
// and 0.0149), one Step (advance) at a time as in the app; every frame shown.
std::vector<FramePtr> sheared(Session& session) {
    std::vector<FramePtr> frames{session.current()};
    while (session.strain() < 0.016 - 1e-12) {
        const std::string why =
            session.advance(session.strain() + session.settings().step, nullptr,
                            [&](FramePtr f) { frames.push_back(std::move(f)); });
        if (!why.empty())
            qFatal("the run stopped: %s", why.c_str());
    }
    return frames;
}

std::vector<FramePtr> shearedWith(const FrameContent& content) {
    auto session = Session::create(fixtures::jammed(1e-3), shearSettings(content));
    return sheared(*session);
}

int eventCount(const std::vector<FramePtr>& frames) {
    int n = 0;
    for (const FramePtr& f : frames)
        n += static_cast<int>(f->events.size());
    return n;
}

// Everything but the optional parts, exactly.
void compareStates(const Frame& a, const Frame& b) {
    QCOMPARE(a.index, b.index);
    QCOMPARE(a.strain, b.strain);
    QVERIFY(a.x == b.x && a.y == b.y);
    QCOMPARE(a.energy, b.energy);
    QCOMPARE(a.stress, b.stress);
    QCOMPARE(a.modulus, b.modulus);
    QCOMPARE(a.modulusAffine, b.modulusAffine);
    QCOMPARE(a.contacts.size(), b.contacts.size());
    for (std::size_t k = 0; k < a.contacts.size(); ++k)
        QVERIFY(a.contacts[k].i == b.contacts[k].i && a.contacts[k].j == b.contacts[k].j &&
                a.contacts[k].force == b.contacts[k].force);
    QCOMPARE(a.events.size(), b.events.size());
    for (std::size_t k = 0; k < a.events.size(); ++k) {
        const ContactChange &e = a.events[k], &f = b.events[k];
        QCOMPARE(e.strain, f.strain);
        QCOMPARE(e.bracketLow, f.bracketLow);
        QCOMPARE(e.bracketHigh, f.bracketHigh);
        QVERIFY(e.type == f.type);
        QVERIFY(e.added == f.added && e.removed == f.removed);
        QCOMPARE(e.dEnergy, f.dEnergy);
        QCOMPARE(e.dModulus, f.dModulus);
    }
}

bool hasMotion(const Frame& f) {
    return f.motionX.size() == f.x.size() && f.motionY.size() == f.x.size();
}

bool hasPressure(const Frame& f) {
    return f.diskPressure.size() == f.x.size();
}

} // namespace

class TestFrameContent : public QObject {
    Q_OBJECT
private slots:
    // With the motion field and the per-disk pressure hidden, no frame carries them, and the run
    // is the one with everything shown: the same states, observables and events, bit for bit.
    void hiddenPartsAreLeftOutAndTheRunIsTheSame() {
        const std::vector<FramePtr> full = shearedWith(everything);
        const std::vector<FramePtr> plain = shearedWith(bare);
        QCOMPARE(plain.size(), full.size());
        QVERIFY2(eventCount(full) >= 3, qPrintable(QString::number(eventCount(full))));
        for (std::size_t k = 0; k < full.size(); ++k) {
            QVERIFY(hasMotion(*full[k]) && hasPressure(*full[k]));
            QVERIFY(plain[k]->motionX.empty() && plain[k]->motionY.empty());
            QVERIFY(plain[k]->diskPressure.empty());
            compareStates(*plain[k], *full[k]);
        }
    }

    // Each part on its own: the motion field alone, the per-disk pressure alone.
    void eachPartIsLeftOutOnItsOwn() {
        const std::vector<FramePtr> motion = shearedWith({true, false});
        const std::vector<FramePtr> pressure = shearedWith({false, true});
        for (const FramePtr& f : motion)
            QVERIFY(hasMotion(*f) && f->diskPressure.empty());
        for (const FramePtr& f : pressure)
            QVERIFY(f->motionX.empty() && hasPressure(*f));
    }

    // Showing a hidden part builds the current frame again with it: the same frame as a session
    // that showed it all along, at the same index, with its events; hiding it again leaves it out
    // of the next frames.
    void showingAPartBuildsTheCurrentFrameWithIt() {
        const std::vector<FramePtr> full = shearedWith(everything);
        auto session = Session::create(fixtures::jammed(1e-3), shearSettings(bare));
        const std::vector<FramePtr> plain = sheared(*session);
        const FramePtr before = session->current();
        QVERIFY(!hasMotion(*before) && !hasPressure(*before));

        const FramePtr shown = session->configure(shearSettings(everything));
        QVERIFY(shown != before);
        QVERIFY(hasMotion(*shown) && hasPressure(*shown));
        const Frame& reference = *full.back();
        compareStates(*shown, reference);
        QVERIFY(shown->motionX == reference.motionX && shown->motionY == reference.motionY);
        QVERIFY(shown->diskPressure == reference.diskPressure);
        // Asking again for what the frame has computes nothing new.
        QVERIFY(session->configure(shearSettings(everything)) == shown);

        // After a step back too: the frame it lands on is built with what is shown.
        QVERIFY(session->back());
        QVERIFY(hasMotion(*session->current()) && hasPressure(*session->current()));
        compareStates(*session->current(), *full[full.size() - 2]);

        session->configure(shearSettings(bare));
        std::vector<FramePtr> next;
        session->advance(session->strain() + 1e-3, nullptr, [&](FramePtr f) { next.push_back(f); });
        QCOMPARE(next.size(), std::size_t(1));
        QVERIFY(next[0]->motionX.empty() && next[0]->diskPressure.empty());
    }

    // A Step at a time (one advance each, the session keeping its protocol and what it reuses
    // between them) locates the changes of one Run over the same strain: the same types and
    // contacts, at strains within the bracket of 1e-9.
    void stepsOneAtATimeFindTheChangesOfARun() {
        const std::vector<FramePtr> steps = shearedWith(bare);
        auto session = Session::create(fixtures::jammed(1e-3), shearSettings(bare));
        std::vector<ContactChange> run;
        QVERIFY(session
                    ->advance(steps.back()->strain, nullptr,
                              [&](FramePtr f) {
                                  run.insert(run.end(), f->events.begin(), f->events.end());
                              })
                    .empty());
        std::vector<ContactChange> stepped;
        for (const FramePtr& f : steps)
            stepped.insert(stepped.end(), f->events.begin(), f->events.end());
        QCOMPARE(stepped.size(), run.size());
        QVERIFY(run.size() >= 3);
        for (std::size_t k = 0; k < run.size(); ++k) {
            QVERIFY(stepped[k].type == run[k].type);
            QVERIFY(stepped[k].added == run[k].added && stepped[k].removed == run[k].removed);
            QVERIFY2(std::abs(stepped[k].strain - run[k].strain) <= 1e-9,
                     qPrintable(QString("change %1: %2 vs %3")
                                    .arg(k)
                                    .arg(stepped[k].strain, 0, 'g', 17)
                                    .arg(run[k].strain, 0, 'g', 17)));
        }
    }

    // A frame without per-disk pressure gives it from its contacts (what the inspector, a past
    // frame coloured by pressure and the VTK export use): the frame's own values, to rounding
    // (each is a sum of a disk's few contacts, made in double rather than in long double).
    void diskPressureFromContactsIsTheFramesOwn() {
        const std::vector<FramePtr> full = shearedWith(everything);
        const std::vector<FramePtr> plain = shearedWith(bare);
        double largest = 0;
        for (double p : full.back()->diskPressure)
            largest = std::max(largest, std::abs(p));
        QVERIFY(largest > 0);
        for (std::size_t k : {std::size_t(0), full.size() / 2, full.size() - 1}) {
            const std::vector<double> found = diskPressures(*plain[k]);
            QCOMPARE(found.size(), full[k]->diskPressure.size());
            for (std::size_t i = 0; i < found.size(); ++i) {
                QVERIFY2(std::abs(found[i] - full[k]->diskPressure[i]) <= 1e-12 * largest,
                         qPrintable(QString("frame %1 disk %2: %3 vs %4")
                                        .arg(k)
                                        .arg(i)
                                        .arg(found[i], 0, 'g', 17)
                                        .arg(full[k]->diskPressure[i], 0, 'g', 17)));
                QCOMPARE(diskPressureOf(*plain[k], int(i)), found[i]);
            }
            // A frame that has them gives its own.
            QVERIFY(diskPressures(*full[k]) == full[k]->diskPressure);
        }
    }
};

QTEST_GUILESS_MAIN(TestFrameContent)
#include "test_frame_content.moc"
