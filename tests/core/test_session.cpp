// The interactive session (core/session/Session.hpp): a step back lands on a frame identical to the
// one first shown for that state, and the memory for past states is bounded by historyBytes.
#include "io/PackingFile.hpp"
#include "protocols/Preset.hpp"
#include "session/Session.hpp"
#include <QtTest>

using namespace jamscope;

namespace {

std::unique_ptr<Session> pointPresetSession(std::size_t historyBytes) {
    const Preset preset = loadPreset("point");
    SessionSettings s = presetSettings(preset);
    s.historyBytes = historyBytes;
    return Session::create(readPacking<long double>(preset.packingPath), s);
}

// Steps one at a time to `steps` frames after the first and returns every frame shown.
std::vector<FramePtr> stepThrough(Session& session, int steps) {
    std::vector<FramePtr> shown{session.current()};
    for (int k = 0; k < steps; ++k)
        session.advance(session.strain() + session.settings().step, nullptr,
                        [&](FramePtr f) { shown.push_back(f); });
    return shown;
}

void compareFrames(const Frame& a, const Frame& b) {
    QCOMPARE(a.index, b.index);
    QCOMPARE(a.strain, b.strain);
    QVERIFY(a.x == b.x && a.y == b.y && a.diameter == b.diameter);
    QCOMPARE(a.contacts.size(), b.contacts.size());
    for (std::size_t k = 0; k < a.contacts.size(); ++k)
        QVERIFY(a.contacts[k].i == b.contacts[k].i && a.contacts[k].force == b.contacts[k].force);
    QVERIFY(a.motionX == b.motionX && a.motionY == b.motionY);
    QCOMPARE(a.energy, b.energy);
    QCOMPARE(a.modulus, b.modulus);
    QCOMPARE(a.events.size(), b.events.size());
    for (std::size_t k = 0; k < a.events.size(); ++k)
        QVERIFY(a.events[k].strain == b.events[k].strain && a.events[k].added == b.events[k].added);
}

} // namespace

class TestSession : public QObject {
    Q_OBJECT
private slots:
    // The point preset changes contacts twice in its 15 steps; stepping back over them shows the
    // same frames, events included, and reset shows the first.
    void stepBackRebuildsTheSameFrames() {
        auto session = pointPresetSession(std::size_t(256) << 20);
        const std::vector<FramePtr> shown = stepThrough(*session, 12);
        int events = 0;
        for (const auto& f : shown)
            events += static_cast<int>(f->events.size());
        QVERIFY(events >= 2);
        for (int k = static_cast<int>(shown.size()) - 2; k >= 0; --k) {
            QVERIFY(session->back());
            compareFrames(*session->current(), *shown[k]);
            QCOMPARE(session->strain(), shown[k]->strain);
        }
        QVERIFY(!session->back());
        stepThrough(*session, 3);
        session->reset();
        compareFrames(*session->current(), *shown[0]);
    }

    // With room for only a few past states, stepping back stops at the oldest one kept.
    void pastStatesAreBoundedInMemory() {
        // An N = 8 state takes well under 4 KB: 16 KB keeps a handful, not 20.
        auto session = pointPresetSession(16 << 10);
        const std::vector<FramePtr> shown = stepThrough(*session, 20);
        int backs = 0;
        while (session->back())
            ++backs;
        QVERIFY2(backs >= 2 && backs < 20, qPrintable(QString::number(backs)));
        compareFrames(*session->current(), *shown[shown.size() - 1 - backs]);
    }
};

QTEST_APPLESS_MAIN(TestSession)
#include "test_session.moc"
