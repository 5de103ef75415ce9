// jamscope: the desktop explorer. Without arguments it opens on the built-in default preset.
// Headless use, for tests and documentation:
//   jamscope [--preset NAME | --open FILE | --demo point|jump] [--steps K] --screenshot FILE.png
//            [--size WxH]
// runs K steps (or the demo up to its event), renders the main window to FILE and exits 0, or
// exits non-zero with a message on any failure.
#include "MainWindow.hpp"
#include "PackingView.hpp"
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QTimer>
#include <iostream>

namespace {
const char* defaultPreset = "gamma-pressure";
}

int main(int argc, char** argv) {
    // VTK 9.1 inside Qt 6 needs a 3.2 core profile, set before the application exists (DESIGN 5);
    // the same format as the tests and benchmarks.
    jamscope::PackingView::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Jamscope");
    QApplication::setApplicationName("Jamscope");

    QCommandLineParser parser;
    parser.setApplicationDescription("Explore contact changes in jammed disk packings.");
    parser.addHelpOption();
    const QCommandLineOption preset("preset", "Start on preset NAME.", "NAME", defaultPreset);
    const QCommandLineOption open("open", "Start on the packing in FILE.", "FILE");
    const QCommandLineOption demo("demo", "Run a demo: point or jump.", "NAME");
    const QCommandLineOption steps("steps", "Steps to take before the screenshot.", "K", "0");
    const QCommandLineOption shot("screenshot", "Render the window to FILE and exit.", "FILE");
    const QCommandLineOption size("size", "Window size for the screenshot.", "WxH", "1400x900");
    parser.addOptions({preset, open, demo, steps, shot, size});
    parser.process(app);

    jamscope::MainWindow window;
    const bool headless = parser.isSet(shot);
    window.setHeadless(headless);
    bool okSteps = false;
    const int k = parser.value(steps).toInt(&okSteps);
    const QStringList wh = parser.value(size).split('x');
    if (!okSteps || k < 0 || wh.size() != 2 || wh[0].toInt() < 200 || wh[1].toInt() < 200) {
        std::cerr << "jamscope: --steps must be >= 0 and --size WxH at least 200x200\n";
        return 2;
    }
    const QSize wanted(wh[0].toInt(), wh[1].toInt());
    const QSize least = window.minimumSizeHint().expandedTo(window.minimumSize());
    if (headless && (wanted.width() < least.width() || wanted.height() < least.height())) {
        // A smaller window would be a scaled, distorted picture of a larger one.
        std::cerr << "jamscope: --size " << wanted.width() << "x" << wanted.height()
                  << " is smaller than the window's least size " << least.width() << "x"
                  << least.height() << '\n';
        return 2;
    }
    window.resize(wanted);
    window.show();
    if (parser.isSet(demo)) {
        const QString d = parser.value(demo);
        if (d != "point" && d != "jump") {
            std::cerr << "jamscope: --demo must be point or jump\n";
            return 2;
        }
        window.startDemo(d == "point" ? jamscope::pointChangeDemo() : jamscope::jumpChangeDemo());
    } else if (parser.isSet(open)) {
        window.openFile(parser.value(open));
    } else {
        window.openPreset(parser.value(preset));
    }
    if (!headless)
        return app.exec();

    // Headless: wait for the first frame, take K steps (or let the demo reach its event), then
    // render. Every wait is bounded, and any error ends the run with a message.
    int taken = 0;
    QTimer poll;
    int exitCode = 0;
    QElapsedTimer clock;
    clock.start();
    QObject::connect(&poll, &QTimer::timeout, &app, [&] {
        const auto* w = window.engine().worker();
        auto fail = [&](const QString& why) {
            std::cerr << "jamscope: " << why.toStdString() << '\n';
            exitCode = 1;
            app.quit();
        };
        if (!window.errors().isEmpty())
            return fail(window.errors().join("; "));
        if (clock.elapsed() > 300000)
            return fail("timed out");
        const long frames = w->frameCount();
        if (frames == 0 || w->running())
            return;
        if (parser.isSet(demo)) {
            const auto f = window.shownFrame();
            if (!f || f->events.empty())
                return;
        } else if (frames < taken + 1) {
            return;
        } else if (taken < k) {
            ++taken;
            window.engine().step();
            return;
        }
        if (window.shownFrame() == nullptr || window.shownFrame()->index + 1 < frames)
            return; // let the window draw the latest frame first
        const QImage image = window.grab().toImage();
        if (image.size() != wanted)
            return fail(QStringLiteral("the window is %1x%2, not the %3x%4 asked for")
                            .arg(image.width())
                            .arg(image.height())
                            .arg(wanted.width())
                            .arg(wanted.height()));
        if (image.isNull() || !image.save(parser.value(shot)))
            return fail("could not write " + parser.value(shot));
        app.quit();
    });
    poll.start(50);
    app.exec();
    return exitCode;
}
