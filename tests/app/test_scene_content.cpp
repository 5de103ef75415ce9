// What the scene shows reaches the engine thread (issue 10, large N in the app): the control
// panel's choices say whether the view draws the motion field and colours the disks by their
// pressure; the engine's frames carry only that; showing a hidden part builds the current frame
// again with it (never a blank or stale view), and it replaces the history's frame at its index.
#include "ControlPanel.hpp"
#include "Engine.hpp"
#include <QApplication>
#include <QComboBox>
#include <QSettings>
#include <QSignalSpy>
#include <QtTest>
#include <atomic>

using namespace jamscope;

namespace {

ControlChoices sceneChoices(bool motion, bool pressure) {
    ControlChoices c;
    c.protocol = Protocol::Shear;
    c.ensemble = Ensemble::FixedPhi;
    c.step = 1e-3;
    c.motion = motion;
    c.diskPressure = pressure;
    return c;
}

bool hasMotion(const Frame& f) {
    return f.size() > 0 && f.motionX.size() == f.x.size();
}

bool hasPressure(const Frame& f) {
    return f.size() > 0 && f.diskPressure.size() == f.x.size();
}

// Waits until the engine has done every command sent before (they run in order).
bool settled(Engine& e) {
    std::atomic<bool> done{false};
    e.withState([&](const Packing<long double>&) { done.store(true); });
    return QTest::qWaitFor([&] { return done.load(); }, 60000);
}

// Loads the gamma-pressure preset (N = 16) with these choices and takes `steps` Steps.
bool loadAndStep(Engine& e, const ControlChoices& choices, int steps) {
    QSignalSpy loaded(e.worker(), &EngineWorker::presetLoaded);
    e.loadPreset("gamma-pressure");
    if (!QTest::qWaitFor([&] { return loaded.count() >= 1; }, 60000))
        return false;
    e.choose(choices); // after the preset, whose settings replace the protocol's
    if (!settled(e))
        return false;
    for (int k = 0; k < steps; ++k) {
        const long next = e.worker()->frameCount() + 1;
        e.step();
        if (!QTest::qWaitFor([&] { return e.worker()->frameCount() == next; }, 30000))
            return false;
    }
    return QTest::qWaitFor([&] { return !e.worker()->running(); }, 30000);
}

// The latest frame once the engine has published the one at `index` with what `ok` asks for.
FramePtr waitForLatest(Engine& e, long index, const std::function<bool(const Frame&)>& ok) {
    FramePtr f;
    const bool arrived = QTest::qWaitFor(
        [&] {
            f = e.worker()->takeLatestFrame();
            return f && f->index == index && ok(*f);
        },
        30000);
    return arrived ? f : FramePtr();
}

} // namespace

class TestSceneContent : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QApplication::setOrganizationName("Jamscope-test");
        QApplication::setApplicationName("test_scene_content");
        QSettings().clear();
    }

    // A bare scene: no frame of the session carries the motion field or the per-disk pressure.
    void hiddenPartsAreNotInTheFrames() {
        Engine e;
        QVERIFY(loadAndStep(e, sceneChoices(false, false), 4));
        const long n = e.worker()->frameCount();
        QVERIFY(n >= 5);
        // The frames the steps made (the first was made before the choices came).
        for (long k = n - 4; k < n; ++k) {
            const FramePtr f = e.worker()->frameAt(k);
            QVERIFY(f);
            QVERIFY(f->motionX.empty() && f->diskPressure.empty());
        }
    }

    // Showing the arrows, then colouring by pressure: each time the current frame is built again
    // with it, at the same index, in the history too, and the next frames keep it.
    void showingAPartComputesItForTheCurrentState() {
        Engine e;
        QVERIFY(loadAndStep(e, sceneChoices(false, false), 3));
        const long current = e.worker()->frameCount() - 1;
        const FramePtr bare = e.worker()->frameAt(current);
        QVERIFY(bare && !hasMotion(*bare) && !hasPressure(*bare));

        e.choose(sceneChoices(true, false));
        QVERIFY(settled(e));
        const FramePtr withMotion = waitForLatest(e, current, hasMotion);
        QVERIFY(withMotion && hasMotion(*withMotion) && !hasPressure(*withMotion));
        QCOMPARE(withMotion->strain, bare->strain);
        QVERIFY(withMotion->x == bare->x);
        QCOMPARE(e.worker()->frameCount(), current + 1); // replaced, not appended
        QVERIFY(hasMotion(*e.worker()->frameAt(current)));

        e.choose(sceneChoices(true, true));
        QVERIFY(settled(e));
        const FramePtr both = waitForLatest(e, current, hasPressure);
        QVERIFY(both && hasMotion(*both) && hasPressure(*both));
        QVERIFY(diskPressures(*bare) == both->diskPressure ||
                std::equal(both->diskPressure.begin(), both->diskPressure.end(),
                           diskPressures(*bare).begin(),
                           [](double a, double b) { return std::abs(a - b) <= 1e-12 * (1 + a); }));
        QCOMPARE(e.worker()->frameCount(), current + 1);

        const long next = e.worker()->frameCount() + 1;
        e.step();
        QVERIFY(QTest::qWaitFor([&] { return e.worker()->frameCount() == next; }, 30000));
        const FramePtr after = e.worker()->frameAt(next - 1);
        QVERIFY(after && hasMotion(*after) && hasPressure(*after));
    }

    // The control panel asks for the per-disk pressure exactly while the disks are coloured by
    // it, and for the motion field while its arrows are shown; a change of either is a change of
    // the settings sent to the engine.
    void thePanelAsksForWhatTheViewShows() {
        QSettings().setValue("display/coloring", 0);
        QSettings().setValue("display/motion", false);
        ControlPanel panel;
        QVERIFY(!panel.choices().diskPressure);
        QVERIFY(!panel.choices().motion);
        QComboBox* coloring = nullptr;
        for (QComboBox* c : panel.findChildren<QComboBox*>())
            if (c->findData(int(DiskColoring::Pressure)) >= 0)
                coloring = c;
        QVERIFY(coloring);
        QSignalSpy changed(&panel, &ControlPanel::settingsChanged);
        coloring->setCurrentIndex(coloring->findData(int(DiskColoring::Pressure)));
        QCOMPARE(changed.count(), 1);
        QVERIFY(panel.choices().diskPressure);
        coloring->setCurrentIndex(coloring->findData(int(DiskColoring::Size)));
        QCOMPARE(changed.count(), 2);
        QVERIFY(!panel.choices().diskPressure);
    }
};

QTEST_MAIN(TestSceneContent)
#include "test_scene_content.moc"
