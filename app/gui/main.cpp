// jamscope: the desktop explorer. Without arguments it opens on the built-in default preset.
// Headless use, for tests and documentation:
//   jamscope [--preset NAME | --open FILE | --demo point|jump] [--steps K] --screenshot FILE.png
//            [--size WxH]
// runs K steps (or the demo up to its event), renders the main window to FILE and exits 0, or
// exits non-zero with a message on any failure, with jamscope-cli's codes (ExitCodes.hpp).
//
// The arguments are read before the window system is touched: --help and --version need no
// display, and a missing display is a message, not an abort.
#include "DisplayCheck.hpp"
#include "ErrorExitCode.hpp"
#include "HeadlessRun.hpp"
#include "HelpMenu.hpp"
#include "MainWindow.hpp"
#include "PackingView.hpp"
#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <cstdlib>
#include <iostream>
#include <optional>

namespace {

const char* defaultPreset = "gamma-pressure";

struct Options {
    QString preset = defaultPreset, open, demo;
    std::optional<jamscope::HeadlessJob> headless;
    QSize size;
    QString platform, display; ///< -platform NAME and -display NAME, if given
};

// The options QApplication reads itself (QGuiApplication's), which a core application leaves in
// the arguments: taken out before parsing, -platform and -display remembered for the display check.
QStringList withoutQtOptions(const QStringList& args, Options& o) {
    const QStringList withValue{"platform",        "platformpluginpath",
                                "platformtheme",   "plugin",
                                "display",         "geometry",
                                "qwindowgeometry", "qwindowtitle",
                                "qwindowicon",     "style",
                                "stylesheet",      "session"};
    const QStringList flags{"reverse", "nograb", "dograb", "sync"};
    QStringList kept;
    for (int i = 0; i < args.size(); ++i) {
        QString name = args[i];
        while (name.startsWith('-') && i > 0)
            name.remove(0, 1);
        if (i > 0 && args[i].startsWith('-') && withValue.contains(name) && i + 1 < args.size()) {
            if (name == "platform")
                o.platform = args[i + 1];
            if (name == "display")
                o.display = args[i + 1];
            ++i;
        } else if (i == 0 || !args[i].startsWith('-') || !flags.contains(name)) {
            kept << args[i];
        }
    }
    return kept;
}

void setNames() {
    QCoreApplication::setOrganizationName("Jamscope");
    QCoreApplication::setApplicationName("Jamscope");
    QCoreApplication::setApplicationVersion(jamscope::jamscopeVersion());
}

/// The options, or an exit code (help and version printed, or bad usage reported).
std::optional<int> parse(int argc, char** argv, Options& o) {
    // A core application only: it needs no display.
    QCoreApplication core(argc, argv);
    setNames();
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Explore contact changes in jammed disk packings.\n"
        "Exit codes: 0 ok, 1 system failure (no display, a file that cannot be written), "
        "2 bad usage or input, 3 a step that did not converge.");
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption version = parser.addVersionOption();
    const QCommandLineOption preset("preset", "Start on preset NAME.", "NAME", defaultPreset);
    const QCommandLineOption open("open", "Start on the packing in FILE.", "FILE");
    const QCommandLineOption demo("demo", "Run a demo: point or jump.", "NAME");
    const QCommandLineOption steps("steps", "Steps to take before the screenshot.", "K", "0");
    const QCommandLineOption shot("screenshot", "Render the window to FILE and exit.", "FILE");
    const QCommandLineOption size("size", "Window size for the screenshot.", "WxH", "1400x900");
    parser.addOptions({preset, open, demo, steps, shot, size});
    if (!parser.parse(withoutQtOptions(core.arguments(), o))) {
        std::cerr << "jamscope: " << parser.errorText().toStdString() << " (see --help)\n";
        return jamscope::BadUsage;
    }
    if (parser.isSet(help)) {
        std::cout << parser.helpText().toStdString();
        return jamscope::Ok;
    }
    if (parser.isSet(version)) {
        std::cout << "jamscope " << jamscope::jamscopeVersion().toStdString() << '\n';
        return jamscope::Ok;
    }
    bool okSteps = false;
    const int k = parser.value(steps).toInt(&okSteps);
    const QStringList wh = parser.value(size).split('x');
    if (!okSteps || k < 0 || wh.size() != 2 || wh[0].toInt() < 200 || wh[1].toInt() < 200) {
        std::cerr << "jamscope: --steps must be >= 0 and --size WxH at least 200x200\n";
        return jamscope::BadUsage;
    }
    const QString d = parser.value(demo);
    if (parser.isSet(demo) && d != "point" && d != "jump") {
        std::cerr << "jamscope: --demo must be point or jump\n";
        return jamscope::BadUsage;
    }
    o.preset = parser.value(preset);
    o.open = parser.value(open);
    o.demo = parser.isSet(demo) ? d : QString();
    o.size = QSize(wh[0].toInt(), wh[1].toInt());
    if (parser.isSet(shot))
        o.headless = jamscope::HeadlessJob{k, parser.isSet(demo), parser.value(shot), o.size};
    return std::nullopt;
}

} // namespace

int main(int argc, char** argv) {
    using namespace jamscope;
    Options o;
    if (const std::optional<int> done = parse(argc, argv, o))
        return *done;
    const char* env = std::getenv("QT_QPA_PLATFORM");
    const std::string platform = !o.platform.isEmpty() ? o.platform.toStdString() : env ? env : "";
    const std::string display = !o.display.isEmpty()     ? o.display.toStdString()
                                : std::getenv("DISPLAY") ? std::getenv("DISPLAY")
                                                         : "";
    // Held until the application has connected (see DisplayCheck.hpp).
    const DisplayCheck check(platform, display.empty() ? nullptr : display.c_str());
    if (!check.problem().empty()) {
        std::cerr << "jamscope: " << check.problem() << '\n';
        return Failure;
    }

    // VTK 9.1 inside Qt 6 needs a 3.2 core profile, set before the application exists (DESIGN 5);
    // the same format as the tests and benchmarks.
    PackingView::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    setNames();
    // A headless run neither reads nor writes the user's saved settings (display choices, window
    // layout, last folder): they go to a folder of its own for the run's length, so that a
    // screenshot is the same whatever was chosen in the app (issue 9).
    std::optional<QTemporaryDir> ownSettings;
    if (o.headless) {
        ownSettings.emplace();
        if (!ownSettings->isValid()) {
            std::cerr << "jamscope: cannot create a temporary folder for the run's settings: "
                      << ownSettings->errorString().toStdString() << '\n';
            return Failure;
        }
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, ownSettings->path());
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, ownSettings->path());
    }
    MainWindow window;
    window.setHeadless(o.headless.has_value());
    const QSize least = window.minimumSizeHint().expandedTo(window.minimumSize());
    if (o.headless && (o.size.width() < least.width() || o.size.height() < least.height())) {
        // A smaller window would be a scaled, distorted picture of a larger one.
        std::cerr << "jamscope: --size " << o.size.width() << "x" << o.size.height()
                  << " is smaller than the window's least size " << least.width() << "x"
                  << least.height() << '\n';
        return BadUsage;
    }
    window.resize(o.size);
    window.show();
    if (!o.demo.isEmpty())
        window.startDemo(o.demo == "point" ? pointChangeDemo() : jumpChangeDemo());
    else if (!o.open.isEmpty())
        window.openFile(o.open);
    else
        window.openPreset(o.preset);
    return o.headless ? runHeadless(app, window, *o.headless) : app.exec();
}
