// jamscope-bench-app: what the window and the scene cost the engine. The engine thread takes K
// quasistatic steps (simple shear at fixed phi, steps of 1e-5, 1e-6 at N = 4096, long double as in
// the app, every change located to 1e-9) on a
// jammed packing of N disks, each way in turn: the engine alone (frames taken and dropped), and
// under a shown 1400x900 main window that draws every frame it gets (latest frame wins); each
// with the full scene (the motion field drawn, disks coloured by their pressure, the plots shown)
// and with a bare one (no arrows, uniform colour, the plots dock closed), which the engine is
// told through the control panel's choices (ControlChoices), as in the app; and each as one Run
// command of K steps and as K Step commands (a user pressing Step, each waited for). Each way does
// the same deterministic work, so steps per second compare directly; the view's frames per second
// are counted over the same run. The times are wall-clock: what a user waits for.
//
// Usage: xvfb-run -a -s "-screen 0 1600x1200x24" build/bin/jamscope-bench-app [N ...]
// (a Markdown table; default N = 64, 256, 1024; 4096 on request)
// JAMSCOPE_BENCH_FIXTURES=DIR keeps the generated packings between runs (see Fixtures.hpp).
#include "Fixtures.hpp"
#include "MainWindow.hpp"
#include "PackingView.hpp"
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <vector>

using namespace jamscope;

namespace {

enum class Mode { EngineOnly, WindowShown };
enum class Command { Run, Step };

struct Way {
    Mode mode;
    bool fullScene;
    Command command;
};

const char* label(Mode m) {
    return m == Mode::EngineOnly ? "engine alone" : "window shown";
}

double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Result {
    double stepsPerSecond = 0;
    double cpuPerStep = 0; ///< CPU seconds of the whole process (all threads) per step
    double viewFps = 0;
    long steps = 0;
};

/// The control panel's choices for the run: shear at fixed phi, long double, and what the scene
/// shows (the panel sends them as the user sets them; here the benchmark does).
ControlChoices sceneChoices(double step, bool full) {
    ControlChoices c;
    c.protocol = Protocol::Shear;
    c.ensemble = Ensemble::FixedPhi;
    c.step = step;
    c.motion = full;
    c.diskPressure = full;
    return c;
}

/// The window's display choices, read by its control panel when it is made.
void setDisplay(bool full) {
    QSettings settings;
    settings.setValue("display/coloring", full ? 2 : 0); // pressure per disk, or uniform
    settings.setValue("display/contacts", true);
    settings.setValue("display/motion", full);
    settings.setValue("display/images", false);
}

bool waitIdle(QSignalSpy& busy, int count) {
    // busyChanged(true) then busyChanged(false) per command.
    return QTest::qWaitFor([&] { return busy.count() >= count; }, 3600000);
}

/// Loads the packing, then times K steps (one Run, or K Steps) from the command to the last frame.
Result timedRun(Engine& engine, const QString& path, long steps, double step, const Way& way,
                PackingView* view) {
    EngineWorker* w = engine.worker();
    engine.choose(sceneChoices(step, way.fullScene));
    engine.loadPacking(path);
    if (!QTest::qWaitFor([&] { return w->frameCount() >= 1 && !w->running(); }, 600000))
        return {};
    QTest::qWait(200); // the first frame drawn, shaders compiled
    const long before = w->frameCount();
    std::unique_ptr<QSignalSpy> swaps;
    if (view)
        swaps = std::make_unique<QSignalSpy>(view, &QOpenGLWidget::frameSwapped);
    QElapsedTimer clock;
    clock.start();
    const double cpu0 = cpuSeconds();
    if (way.command == Command::Run) {
        QSignalSpy busy(w, &EngineWorker::busyChanged);
        engine.run(w->frameAt(before - 1)->strain + steps * step * (1 - 1e-9));
        if (!waitIdle(busy, 2))
            return {};
    } else {
        for (long k = 0; k < steps; ++k) {
            engine.step();
            if (!QTest::qWaitFor([&] { return w->frameCount() >= before + k + 1; }, 3600000))
                return {};
        }
    }
    const double seconds = clock.nsecsElapsed() * 1e-9;
    const double cpu = cpuSeconds() - cpu0;
    std::fprintf(stderr, "[run] %ld steps in %.2f s\n", w->frameCount() - before, seconds);
    Result r;
    r.steps = w->frameCount() - before;
    r.stepsPerSecond = r.steps / seconds;
    r.cpuPerStep = r.steps > 0 ? cpu / r.steps : 0;
    r.viewFps = swaps ? swaps->count() / seconds : 0;
    return r;
}

Result measure(const Way& way, const QString& path, long steps, double step) {
    setDisplay(way.fullScene);
    if (way.mode == Mode::EngineOnly) {
        Engine engine;
        // What the window does with a frame, minus the window: take it, which re-arms the signal.
        QObject::connect(
            engine.worker(), &EngineWorker::frameReady, engine.worker(),
            [w = engine.worker()] { w->takeLatestFrame(); }, Qt::QueuedConnection);
        return timedRun(engine, path, steps, step, way, nullptr);
    }
    MainWindow window;
    window.setHeadless(true);
    window.resize(1400, 900);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return {};
    if (!way.fullScene)
        if (auto* plots = window.findChild<QDockWidget*>("plots"))
            plots->close();
    return timedRun(window.engine(), path, steps, step, way, window.packingView());
}

} // namespace

int main(int argc, char** argv) {
    // The app's surface format (app/gui/main.cpp), set before the application exists.
    PackingView::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Jamscope");
    QApplication::setApplicationName("Jamscope-bench");
    QTemporaryDir dir;
    std::printf(
        "| N | steps | step | mode | scene | command | steps/s (wall) | relative to the full scene "
        "| CPU s per step (all threads) | view fps | load |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n");
    struct Size {
        int n;
        long steps;
        double step;
    };
    // Contact changes per unit strain grow with N: at N = 4096 a step of 1e-5 holds about seven
    // (each located to 1e-9), so its steps are ten times smaller.
    const std::vector<Size> known{
        {64, 2000, 1e-5}, {256, 60, 1e-5}, {1024, 20, 1e-5}, {4096, 10, 1e-6}};
    std::vector<Size> sizes(known.begin(), known.begin() + 3);
    if (argc > 1) {
        sizes.clear();
        for (int k = 1; k < argc; ++k)
            for (const Size& s : known)
                if (s.n == std::atoi(argv[k]))
                    sizes.push_back(s);
    }
    for (const Size s : sizes) {
        const QString path = dir.filePath(QString("jammed-%1.h5").arg(s.n));
        writePacking(path.toStdString(), bench::jammed<long double>(s.n));
        for (const Command c : {Command::Run, Command::Step})
            for (const Mode m : {Mode::EngineOnly, Mode::WindowShown}) {
                double full = 0;
                for (const bool scene : {true, false}) {
                    const Result r = measure({m, scene, c}, path, s.steps, s.step);
                    if (scene)
                        full = r.stepsPerSecond;
                    double load = 0;
                    getloadavg(&load, 1);
                    std::printf(
                        "| %d | %ld | %g | %s | %s | %s | %.3g | %.2f | %.3g | %s | %.1f |\n", s.n,
                        r.steps, s.step, label(m), scene ? "full" : "bare",
                        c == Command::Run ? "Run" : "Step", r.stepsPerSecond,
                        full > 0 ? r.stepsPerSecond / full : 0.0, r.cpuPerStep,
                        m == Mode::WindowShown ? QByteArray::number(r.viewFps, 'f', 1).constData()
                                               : "-",
                        load);
                    std::fflush(stdout);
                }
            }
    }
    return 0;
}
