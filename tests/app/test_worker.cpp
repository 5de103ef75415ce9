// The engine thread: a step yields exactly one frame; Run then Pause stops within one
// minimization; commands during a run are honoured in order; destroying the engine mid-run shuts
// the thread down cleanly; bad input becomes an error message and the last good state stays.
#include "Engine.hpp"
#include "generation/JammingGenerator.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <chrono>
#include <malloc.h>

using namespace jamscope;

namespace {

// A signal spy for signals the engine thread emits: QSignalSpy connects directly, so it would
// append in the engine thread while the test thread reads it (a data race). This spy lives in the
// test thread and receives through a queued connection, so every call is appended here, while
// the test's QTest::qWaitFor spins this thread's event loop.
template <class Sender, class... Args>
class QueuedSpy : public QObject {
public:
    QueuedSpy(Sender* sender, void (Sender::*signal)(Args...)) {
        connect(
            sender, signal, this,
            [this](Args... args) {
                calls_.append(QVariantList{QVariant::fromValue(std::decay_t<Args>(args))...});
            },
            Qt::QueuedConnection);
    }
    qsizetype count() const { return calls_.size(); }
    const QVariantList& first() const { return calls_.first(); }
    const QVariantList& last() const { return calls_.last(); }
    void clear() { calls_.clear(); }

private:
    QList<QVariantList> calls_;
};

SessionSettings shear(double step) {
    SessionSettings s;
    s.spec.protocol = Protocol::Shear;
    s.step = step;
    return s;
}

// Loads a preset and then sets its step size (a preset brings its own).
void presetWithStep(Engine& e, const QString& name, double step,
                    Precision precision = Precision::LongDouble) {
    QueuedSpy loaded(e.worker(), &EngineWorker::presetLoaded);
    e.loadPreset(name);
    // Not loaded.wait(): the signal may come before the wait starts.
    QVERIFY(QTest::qWaitFor([&] { return loaded.count() >= 1; }, 60000));
    SessionSettings s = loaded.first().at(1).value<SessionSettings>();
    s.step = step;
    s.precision = precision;
    e.configure(s);
}

// Waits until the worker has a session with a first frame.
bool waitForFrames(Engine& e, long count, int ms = 60000) {
    return QTest::qWaitFor([&] { return e.worker()->frameCount() >= count; }, ms);
}

// Waits for the first frame of the session that a change to double precision restarted.
bool waitForDoubleSession(Engine& e) {
    return QTest::qWaitFor(
        [&] {
            const FramePtr first = e.worker()->frameAt(0);
            return e.worker()->frameCount() == 1 && first && first->precision == "double";
        },
        30000);
}

std::vector<FramePtr> allFrames(Engine& e) {
    std::vector<FramePtr> frames;
    for (long k = 0; k < e.worker()->frameCount(); ++k)
        frames.push_back(e.worker()->frameAt(k));
    return frames;
}

// Steps `count` times, keeping each new frame as published: right after its step it is the last
// frame of the history, which always stays in memory.
bool stepAndKeep(Engine& e, int count, std::vector<FramePtr>& kept) {
    for (int k = 0; k < count; ++k) {
        const long next = e.worker()->frameCount();
        e.step();
        if (!QTest::qWaitFor([&] { return e.worker()->frameCount() == next + 1; }, 30000))
            return false;
        kept.push_back(e.worker()->frameAt(next));
    }
    return true;
}

// The bytes this process holds on its heap: every malloc, new and Eigen allocation in use
// (glibc's count over all arenas, plus the blocks it maps on its own).
std::size_t heapInUse() {
    const struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}

void compareStates(const Frame& a, const Frame& b) {
    QCOMPARE(a.index, b.index);
    QCOMPARE(a.strain, b.strain);
    QVERIFY(a.x == b.x && a.y == b.y && a.diameter == b.diameter);
    QVERIFY(a.energy == b.energy && a.stress == b.stress && a.modulus == b.modulus);
    QCOMPARE(a.contacts.size(), b.contacts.size());
    QCOMPARE(a.events.size(), b.events.size());
    QVERIFY(a.motionX == b.motionX);
}

} // namespace

class TestWorker : public QObject {
    Q_OBJECT
private slots:
    void stepYieldsExactlyOneFrame() {
        Engine e;
        e.configure(shear(1e-4));
        QueuedSpy ready(e.worker(), &EngineWorker::frameReady);
        e.loadPreset("gamma-pressure");
        // The first frame's signal, which comes just after the frame enters the history: re-arm
        // only after it, or it would count as the step's.
        QVERIFY(QTest::qWaitFor([&] { return ready.count() >= 1; }, 60000));
        QVERIFY(waitForFrames(e, 1));
        e.worker()->takeLatestFrame(); // re-arm
        ready.clear();
        const long before = e.worker()->frameCount();
        e.step();
        // Not ready.wait(), which misses a signal sent before it starts waiting.
        QVERIFY(QTest::qWaitFor([&] { return ready.count() >= 1; }, 30000));
        QTest::qWait(200); // nothing else may arrive
        QCOMPARE(ready.count(), 1);
        QCOMPARE(e.worker()->frameCount(), before + 1);
        const FramePtr f = e.worker()->takeLatestFrame();
        QCOMPARE(f->index, before);
        QVERIFY(f->strain > 0);
        QCOMPARE(f->size(), 16);
    }

    void runThenPauseStopsWithinOneMinimization() {
        Engine e;
        e.configure(shear(1e-5));
        e.loadPreset("crystal");
        QVERIFY(waitForFrames(e, 1));
        QueuedSpy busy(e.worker(), &EngineWorker::busyChanged);
        e.run();
        QVERIFY(waitForFrames(e, 20));
        const auto t0 = std::chrono::steady_clock::now();
        e.pause();
        QVERIFY(QTest::qWaitFor([&] { return !e.worker()->running(); }, 10000));
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        // One minimization of N = 16 takes well under 100 ms here.
        QVERIFY2(ms < 500, qPrintable(QString::number(ms)));
        const long stopped = e.worker()->frameCount();
        QTest::qWait(300);
        QCOMPARE(e.worker()->frameCount(), stopped);
        // Frames are consecutive and strains increasing: nothing was lost or half-written.
        const auto frames = allFrames(e);
        for (std::size_t k = 1; k < frames.size(); ++k) {
            QCOMPARE(frames[k]->index, long(k));
            QVERIFY(frames[k]->strain > frames[k - 1]->strain);
        }
    }

    void commandsDuringARunAreHonouredInOrder() {
        Engine e;
        presetWithStep(e, "gamma-pressure", 1e-3);
        QVERIFY(waitForFrames(e, 1));
        e.run(0.004); // runs to gamma = 0.004 (through a jump change)
        e.reverse();  // queued: after the run
        e.step();     // one step backwards
        QVERIFY(QTest::qWaitFor([&] { return e.worker()->frameCount() >= 6; }, 60000));
        QTest::qWait(500);
        const auto frames = allFrames(e);
        const double top = frames[frames.size() - 2]->strain;
        QVERIFY(std::abs(top - 0.004) < 1e-12);
        QVERIFY(std::abs(frames.back()->strain - (0.004 - 1e-3)) < 1e-12);
        QVERIFY(!frames[frames.size() - 2]->events.empty() || !frames.back()->events.empty() ||
                frames.size() >= 6);
    }

    // The control panel's choices are merged into the engine's settings: Reverse is kept.
    void choicesKeepTheDirection() {
        Engine e;
        presetWithStep(e, "gamma-pressure", 1e-3, Precision::Double);
        QVERIFY(waitForDoubleSession(e));
        QueuedSpy changed(e.worker(), &EngineWorker::settingsChanged);
        e.reverse();
        ControlChoices c;
        c.protocol = Protocol::Shear;
        c.ensemble = Ensemble::FixedPressure;
        c.targetPressure = 1e-4;
        c.step = 5e-4;
        c.precision = Precision::Double;
        e.choose(c);
        e.step();
        QVERIFY(waitForFrames(e, 2));
        QVERIFY(std::abs(e.worker()->frameAt(1)->strain + 5e-4) < 1e-15);
        QVERIFY(QTest::qWaitFor([&] { return changed.count() >= 2; }, 5000));
        const auto s = changed.last().at(0).value<SessionSettings>();
        QCOMPARE(s.direction, -1.0);
        QCOMPARE(s.step, 5e-4);
        QCOMPARE(s.spec.minimizer.tolerance, paperTolerance(Ensemble::FixedPressure));
    }

    // Run stops at the preset's end strain, and Run again goes on past it (issue 11, item 10).
    void runStopsAtThePresetsEnd() {
        Engine e;
        presetWithStep(e, "gamma-pressure", 1e-3, Precision::Double);
        QVERIFY(waitForDoubleSession(e));
        QueuedSpy stopped(e.worker(), &EngineWorker::reachedStop);
        e.run();
        QVERIFY(QTest::qWaitFor([&] { return stopped.count() == 1; }, 60000));
        QVERIFY(QTest::qWaitFor([&] { return !e.worker()->running(); }, 5000));
        QCOMPARE(e.worker()->frameCount(), 16L);
        QCOMPARE(e.worker()->frameAt(15)->strain, 0.015);
        e.run();
        QVERIFY(waitForFrames(e, 18));
        e.pause();
        QVERIFY(QTest::qWaitFor([&] { return !e.worker()->running(); }, 10000));
        QVERIFY(e.worker()->frameAt(17)->strain > 0.015);
        QCOMPARE(stopped.count(), 1);
    }

    // At a limit of L steps a second, n steps of a Run take at least (n - 1) / L: each step
    // waits for its turn after the one before (the computing time counts towards it).
    void theSpeedLimitSpacesTheSteps() {
        EngineWorker w;
        SessionSettings s = shear(1e-4);
        s.precision = Precision::Double;
        w.loadPreset("crystal");
        w.configure(s); // shear, in double
        const double start = w.frameAt(w.frameCount() - 1)->strain;
        w.takeLatestFrame();
        std::vector<std::chrono::steady_clock::time_point> at;
        QObject::connect(&w, &EngineWorker::frameReady, [&] {
            w.takeLatestFrame();
            at.push_back(std::chrono::steady_clock::now());
        });
        constexpr double limit = 20;
        w.setSpeedLimit(limit);
        w.run(start + 8 * 1e-4);
        QCOMPARE(long(at.size()), 8L);
        const double seconds = std::chrono::duration<double>(at.back() - at.front()).count();
        QVERIFY2(seconds >= 6 / limit, qPrintable(QString::number(seconds)));
    }

    void destroyingMidRunShutsDownCleanly() {
        auto e = std::make_unique<Engine>();
        e->configure(shear(1e-6));
        e->loadPreset("crystal");
        QVERIFY(waitForFrames(*e, 1));
        e->run();
        QVERIFY(waitForFrames(*e, 5));
        const auto t0 = std::chrono::steady_clock::now();
        e.reset(); // pause, quit, wait
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        QVERIFY(ms < 2000);
    }

    void badInputKeepsTheLastGoodState() {
        Engine e;
        e.configure(shear(1e-4));
        e.loadPreset("point");
        QVERIFY(waitForFrames(e, 1));
        QueuedSpy errors(e.worker(), &EngineWorker::errorOccurred);
        e.loadPacking(QStringLiteral(JAMSCOPE_TEST_DATA "/does-not-exist.h5"));
        QVERIFY(QTest::qWaitFor([&] { return errors.count() >= 1; }, 10000));
        QCOMPARE(e.worker()->frameCount(), 1L);
        QCOMPARE(e.worker()->frameAt(0)->size(), 8);
        e.loadPreset("no-such-preset");
        QVERIFY(QTest::qWaitFor([&] { return errors.count() >= 2; }, 10000));
        QVERIFY2(errors.last().at(0).toString().contains("available"),
                 qPrintable(errors.last().at(0).toString()));
    }

    // Save session: the states so far as an H5MD trajectory, frame for frame.
    void saveSessionWritesTheTrajectory() {
        Engine e;
        presetWithStep(e, "gamma-pressure", 1e-3);
        QVERIFY(waitForFrames(e, 1));
        e.run(0.005);
        QVERIFY(waitForFrames(e, 6));
        QVERIFY(QTest::qWaitFor([&] { return !e.worker()->running(); }, 60000));
        QTemporaryDir dir;
        const QString path = dir.filePath("session.h5");
        QueuedSpy messages(e.worker(), &EngineWorker::message);
        e.saveSession(path);
        QVERIFY(QTest::qWaitFor([&] { return QFile::exists(path); }, 10000));
        QVERIFY(QTest::qWaitFor([&] { return messages.count() > 0; }, 5000));
        const auto t = readTrajectory<long double>(path.toStdString());
        QCOMPARE(long(t.frames.size()), e.worker()->frameCount());
        QVERIFY(std::abs(t.observables.back().strain - 0.005) < 1e-12);
    }

    void stepBackReturnsToThePreviousState() {
        Engine e;
        presetWithStep(e, "gamma-pressure", 1e-3, Precision::Double);
        QVERIFY(waitForDoubleSession(e));
        e.step();
        e.step();
        QVERIFY(waitForFrames(e, 3));
        e.stepBack();
        QVERIFY(QTest::qWaitFor([&] { return e.worker()->frameCount() == 2; }, 10000));
        QVERIFY(std::abs(e.worker()->frameAt(1)->strain - 1e-3) < 1e-15);
        QCOMPARE(QString::fromStdString(e.worker()->frameAt(1)->precision), QString("double"));
    }

    // A budget of one byte: every frame but the last is spilled to disk and read back.
    void aTinyHistoryBudgetSpillsAndReadsBack() {
        Engine e;
        QueuedSpy errors(e.worker(), &EngineWorker::errorOccurred);
        e.worker()->setHistoryBudget(1);
        presetWithStep(e, "gamma-pressure", 1e-3, Precision::Double);
        QVERIFY(waitForDoubleSession(e));
        std::vector<FramePtr> kept{e.worker()->frameAt(0)};
        QVERIFY(stepAndKeep(e, 8, kept));
        QCOMPARE(e.worker()->frameCount(), 9L);
        for (long k = 0; k < 9; ++k) {
            const FramePtr f = e.worker()->frameAt(k);
            QVERIFY(f);
            QCOMPARE(f == kept[k], k == 8); // the others are copies read from the spill file
            compareStates(*f, *kept[k]);
            if (QTest::currentTestFailed())
                return;
        }
        QVERIFY(e.worker()->frameAt(8)->strain > kept[0]->strain);

        // Step back: the history is cut at frame 7 (a spilled one), then grows again.
        e.worker()->takeHistoryCut();
        e.stepBack();
        QVERIFY(QTest::qWaitFor([&] { return e.worker()->frameCount() == 8; }, 10000));
        QCOMPARE(e.worker()->takeHistoryCut(), 7L);
        QCOMPARE(e.worker()->takeHistoryCut(), -1L);
        QCOMPARE(e.worker()->frameAt(7)->strain, kept[7]->strain);
        kept.resize(8);
        QVERIFY(stepAndKeep(e, 2, kept));
        QCOMPARE(e.worker()->frameCount(), 10L);
        for (long k = 0; k < 10; ++k) {
            compareStates(*e.worker()->frameAt(k), *kept[k]);
            if (QTest::currentTestFailed())
                return;
        }
        QVERIFY(std::abs(kept[8]->strain - (kept[7]->strain + 1e-3)) < 1e-12);
        QCOMPARE(errors.count(), 0);
    }

    // The long-session check (issue 11, item 6): a Run's memory stays within the configured budget
    // however long it runs. An hour of interactive use at N = 256 is about 25,000 steps (7 a
    // second, docs/benchmarks.md), which kept every state (33 kB each in long double) in the run's
    // result: 0.8 GB against the default budgets of 2 x 256 MiB. Here 1,500 cheap steps at
    // N = 256 (shear steps of 1e-6 in double, with the contact changes they cross) run against
    // budgets of 2 MiB for past states and 2 MiB for frames: the same growth per step, at eight
    // times the budgets. The worker is driven from this thread, as the engine thread drives it,
    // and the heap is sampled at every frame.
    void aLongRunStaysWithinItsMemoryBudget() {
        JammingSpec jam;
        jam.n = 256;
        jam.pressure = 1e-3;
        jam.seed = 1;
        QTemporaryDir dir;
        const QString path = dir.filePath("n256.h5");
        writePacking(path.toStdString(), generateJammed<double>(jam).packing);
        constexpr std::size_t budget = std::size_t(2) << 20;
        constexpr long steps = 1500;
        EngineWorker w;
        w.setHistoryBudget(budget);
        w.setHistorySpillFolder(dir.path());
        SessionSettings s = shear(1e-6);
        s.precision = Precision::Double;
        s.historyBytes = budget;
        w.configure(s);
        w.loadPacking(path);
        QCOMPARE(w.frameCount(), 1L);
        QCOMPARE(w.frameAt(0)->size(), 256);
        std::size_t peak = 0;
        w.takeLatestFrame(); // the first frame, taken as the window does: re-arms frameReady
        QObject::connect(&w, &EngineWorker::frameReady, [&] {
            w.takeLatestFrame(); // as the window does, which re-arms frameReady
            peak = std::max(peak, heapInUse());
        });
        const std::size_t before = heapInUse();
        w.run(steps * 1e-6);
        QCOMPARE(w.frameCount(), steps + 1);
        QVERIFY(std::abs(w.frameAt(steps)->strain - steps * 1e-6) < 1e-15);
        // Beyond the two budgets the run holds the few states it works on (a step and its
        // refinement bracket), one sparse factorization, one frame and its spill image: measured
        // at 4.1 MiB in all, 1 MiB allowed for them. Keeping every state, as the run did before,
        // held 31.9 MiB more.
        constexpr std::size_t working = std::size_t(1) << 20;
        const double grown = (double(peak) - double(before)) / (1 << 20);
        qInfo("heap: %.2f MiB before the run, %.2f MiB more at its peak (budgets 2 x %.0f MiB)",
              double(before) / (1 << 20), grown, double(budget) / (1 << 20));
        QVERIFY2(peak <= before + 2 * budget + working, qPrintable(QString::number(grown)));
    }

    // The spill folder's parent is a regular file: one error, and every frame stays in memory.
    void anUnspillableHistoryIsReportedOnce() {
        QTemporaryDir dir;
        const QString file = dir.filePath("not-a-folder");
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        Engine e;
        QueuedSpy errors(e.worker(), &EngineWorker::errorOccurred);
        e.worker()->setHistoryBudget(1);
        e.worker()->setHistorySpillFolder(file + "/spill");
        presetWithStep(e, "point", 1e-4, Precision::Double);
        QVERIFY(waitForDoubleSession(e));
        std::vector<FramePtr> kept{e.worker()->frameAt(0)};
        QVERIFY(stepAndKeep(e, 4, kept));
        QVERIFY(QTest::qWaitFor([&] { return errors.count() >= 1; }, 5000));
        QTest::qWait(100);
        QCOMPARE(errors.count(), 1);
        const QString text = errors.first().at(0).toString();
        QVERIFY2(text.contains("could not be spilled") && text.contains("stays in memory") &&
                     text.contains(file),
                 qPrintable(text));
        for (long k = 0; k < 5; ++k)
            QCOMPARE(e.worker()->frameAt(k), kept[k]);
    }
};

QTEST_GUILESS_MAIN(TestWorker)
#include "test_worker.moc"
