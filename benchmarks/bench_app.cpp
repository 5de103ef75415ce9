// jamscope-bench-app: what the window costs the engine. The engine thread runs K quasistatic steps
// (simple shear at fixed phi, steps of 1e-5, long double as in the app) on a jammed packing of N
// disks, three ways: the engine alone (frames taken and dropped), under a main window that is
// never shown (plots, tables and status still updated), and under a shown 1400x900 main window
// that draws every frame it gets (latest frame wins). Each mode does the same deterministic work,
// so steps per second compare directly; the view's frames per second are counted over the same
// run.
//
// Usage: xvfb-run -a -s "-screen 0 1600x1200x24" build/bin/jamscope-bench-app [N ...]
// (a Markdown table; default N = 64, 256, 1024)
// JAMSCOPE_BENCH_FIXTURES=DIR keeps the generated packings between runs (see Fixtures.hpp).
#include "Fixtures.hpp"
#include "MainWindow.hpp"
#include "PackingView.hpp"
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

using namespace jamscope;

namespace {

enum class Mode { EngineOnly, WindowHidden, WindowShown };

const char* label(Mode m) {
    switch (m) {
    case Mode::EngineOnly:
        return "engine alone";
    case Mode::WindowHidden:
        return "window hidden";
    case Mode::WindowShown:
        return "window shown";
    }
    return "";
}

struct Result {
    double stepsPerSecond = 0;
    double viewFps = 0;
    long steps = 0;
};

SessionSettings shearSettings(double step) {
    SessionSettings s;
    s.spec.protocol = Protocol::Shear;
    s.spec.ensemble = Ensemble::FixedPhi;
    s.spec.minimizer.tolerance = 1e-14;
    s.step = step;
    s.motion = true; // the view shows the motion field by default
    return s;
}

// Loads the packing, then times run(strain + K step) from the command to the end of the run.
Result timedRun(Engine& engine, const QString& path, long steps, double step, PackingView* view) {
    EngineWorker* w = engine.worker();
    engine.configure(shearSettings(step)); // long double, the default
    engine.loadPacking(path);
    if (!QTest::qWaitFor([&] { return w->frameCount() >= 1 && !w->running(); }, 600000))
        return {};
    QTest::qWait(200); // the first frame drawn, shaders compiled
    const long before = w->frameCount();
    std::unique_ptr<QSignalSpy> swaps;
    if (view)
        swaps = std::make_unique<QSignalSpy>(view, &QOpenGLWidget::frameSwapped);
    QSignalSpy busy(w, &EngineWorker::busyChanged);
    QElapsedTimer clock;
    clock.start();
    engine.run(w->frameAt(before - 1)->strain + steps * step * (1 - 1e-9));
    // busyChanged(true) then busyChanged(false) when the target is reached.
    if (!QTest::qWaitFor([&] { return busy.count() >= 2; }, 3600000))
        return {};
    const double seconds = clock.nsecsElapsed() * 1e-9;
    std::fprintf(stderr, "[run] %ld steps in %.2f s\n", w->frameCount() - before, seconds);
    Result r;
    r.steps = w->frameCount() - before;
    r.stepsPerSecond = r.steps / seconds;
    r.viewFps = swaps ? swaps->count() / seconds : 0;
    return r;
}

Result measure(Mode mode, const QString& path, long steps, double step) {
    if (mode == Mode::EngineOnly) {
        Engine engine;
        // What the window does with a frame, minus the window: take it, which re-arms the signal.
        QObject::connect(
            engine.worker(), &EngineWorker::frameReady, engine.worker(),
            [w = engine.worker()] { w->takeLatestFrame(); }, Qt::QueuedConnection);
        return timedRun(engine, path, steps, step, nullptr);
    }
    MainWindow window;
    window.setHeadless(true);
    if (mode == Mode::WindowShown) {
        window.resize(1400, 900);
        window.show();
        if (!QTest::qWaitForWindowExposed(&window))
            return {};
    }
    return timedRun(window.engine(), path, steps, step,
                    mode == Mode::WindowShown ? window.packingView() : nullptr);
}

} // namespace

int main(int argc, char** argv) {
    // The app's surface format (app/gui/main.cpp), set before the application exists.
    PackingView::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Jamscope");
    QApplication::setApplicationName("Jamscope-bench");
    QTemporaryDir dir;
    std::printf("| N | steps | mode | engine steps/s | relative to engine alone | view fps |\n"
                "|---|---|---|---|---|---|\n");
    struct Size {
        int n;
        long steps;
    };
    std::vector<Size> sizes{{64, 2000}, {256, 60}, {1024, 20}};
    if (argc > 1) {
        std::vector<Size> chosen;
        for (int k = 1; k < argc; ++k)
            for (const Size& s : sizes)
                if (s.n == std::atoi(argv[k]))
                    chosen.push_back(s);
        sizes = chosen;
    }
    for (const Size s : sizes) {
        const QString path = dir.filePath(QString("jammed-%1.h5").arg(s.n));
        writePacking(path.toStdString(), bench::jammed<long double>(s.n));
        double alone = 0;
        for (const Mode m : {Mode::EngineOnly, Mode::WindowHidden, Mode::WindowShown}) {
            const Result r = measure(m, path, s.steps, 1e-5);
            if (m == Mode::EngineOnly)
                alone = r.stepsPerSecond;
            std::printf("| %d | %ld | %s | %.3g | %.2f | %s |\n", s.n, r.steps, label(m),
                        r.stepsPerSecond, alone > 0 ? r.stepsPerSecond / alone : 0.0,
                        m == Mode::WindowShown ? QByteArray::number(r.viewFps, 'f', 1).constData()
                                               : "-");
            std::fflush(stdout);
        }
    }
    return 0;
}
