// jamscope's headless mode: --screenshot renders the main window to a file and exits 0, and any
// failure (a bad preset, bad arguments, an unwritable file) exits non-zero with a message.
#include "ProcessRun.hpp"
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using Run = ProcessRun;

Run app(const QStringList& args) {
    return runProgram(QStringLiteral(JAMSCOPE_APP), args);
}

// The app with these environment variables changed (an empty value removes the variable).
Run appWith(const QStringList& args, const QList<QPair<QString, QString>>& changes) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const auto& [name, value] : changes) {
        if (value.isEmpty())
            env.remove(name);
        else
            env.insert(name, value);
    }
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(JAMSCOPE_APP), args);
    if (!p.waitForFinished(300000))
        qFatal("jamscope did not finish");
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

} // namespace

class TestHeadless : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

private slots:
    void screenshotOfAPreset() {
        const QString png = dir.filePath("crystal.png");
        // At a 1280 x 720 projector's size, drawn at that size (not scaled from a larger one).
        const Run r =
            app({"--preset", "crystal", "--steps", "3", "--screenshot", png, "--size", "1280x720"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(!r.err.contains("scaled") && !r.err.contains("least size"), qPrintable(r.err));
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1280, 720));
        // Not blank: the disks' colour covers a good part of the view.
        int disk = 0;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2) {
                const QColor c = image.pixelColor(x, y);
                disk += c.red() > 200 && c.green() > 160 && c.green() < 220 && c.blue() < 160;
            }
        QVERIFY2(disk > 500,
                 qPrintable(QString::number(disk))); // a blank or failed render has none
    }

    // The colouring, contacts and window layout chosen in the app (its saved settings) do not
    // change a headless screenshot, and the run does not change them (issue 9).
    void screenshotIndependentOfSavedSettings() {
        const QString config = dir.filePath("config"), conf = config + "/Jamscope/Jamscope.conf";
        QDir().mkpath(config + "/Jamscope");
        const QByteArray saved =
            "[display]\ncoloring=2\ncontacts=false\nmotion=false\nimages=true\n";
        QFile f(conf);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(saved);
        f.close();
        const QString plain = dir.filePath("plain.png"), set = dir.filePath("set.png");
        const QStringList args{"--preset", "point", "--size", "1024x700", "--screenshot"};
        Run r = appWith(args + QStringList{plain}, {{"XDG_CONFIG_HOME", dir.filePath("none")}});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = appWith(args + QStringList{set}, {{"XDG_CONFIG_HOME", config}});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QImage(set), QImage(plain));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), saved);
        QVERIFY(!QFile::exists(dir.filePath("none")));
    }

    void demoStopsAtItsChange() {
        const QString png = dir.filePath("jump.png");
        const Run r = app({"--demo", "jump", "--screenshot", png, "--size", "1024x700"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QImage(png).size() == QSize(1024, 700));
    }

    // --help and --version need no display; a missing display (or Qt's offscreen platform,
    // which has no OpenGL for the view) is a message and exit 1, not an abort or a crash
    // (issue 11, item 12).
    void helpAndVersionNeedNoDisplay() {
        const Run help = appWith({"--help"}, {{"DISPLAY", ""}});
        QCOMPARE(help.code, 0);
        QVERIFY2(help.out.contains("--screenshot") && help.out.contains("Exit codes"),
                 qPrintable(help.out));
        const Run version = appWith({"--version"}, {{"DISPLAY", ""}});
        QCOMPARE(version.code, 0);
        QVERIFY2(version.out.startsWith("jamscope 0."), qPrintable(version.out));
    }

    void aMissingDisplayIsAClearError() {
        const QString png = dir.filePath("none.png");
        const Run none = appWith({"--screenshot", png}, {{"DISPLAY", ""}});
        QCOMPARE(none.code, 1);
        QVERIFY2(none.err.contains("no X display") && none.err.contains("xvfb-run"),
                 qPrintable(none.err));
        const Run offscreen = appWith({"--screenshot", png}, {{"QT_QPA_PLATFORM", "offscreen"}});
        QCOMPARE(offscreen.code, 1);
        QVERIFY2(offscreen.err.contains("'offscreen' has no X display"), qPrintable(offscreen.err));
        const Run unreachable = appWith({"--screenshot", png}, {{"DISPLAY", ":97"}});
        QCOMPARE(unreachable.code, 1);
        QVERIFY2(unreachable.err.contains("cannot connect to the X display ':97'"),
                 qPrintable(unreachable.err));
        QVERIFY(!QFile::exists(png));
    }

    // The CLI's exit codes: 2 for bad usage or input, each error said once.
    void badInputExitsTwoWithOneMessage() {
        const Run preset =
            app({"--preset", "no-such-preset", "--screenshot", dir.filePath("x.png")});
        QCOMPARE(preset.code, 2);
        QCOMPARE(preset.err.count("unknown preset 'no-such-preset'"), 1);
        const Run missing =
            app({"--open", dir.filePath("missing.h5"), "--screenshot", dir.filePath("x.png")});
        QCOMPARE(missing.code, 2);
        QVERIFY2(missing.err.contains("missing.h5"), qPrintable(missing.err));
        QCOMPARE(app({"--no-such-option"}).code, 2);
        QCOMPARE(app({"--demo", "sideways", "--screenshot", dir.filePath("x.png")}).code, 2);
    }

    void failuresExitNonZero() {
        QCOMPARE(app({"--steps", "-3", "--screenshot", dir.filePath("x.png")}).code, 2);
        QCOMPARE(app({"--size", "10x10", "--screenshot", dir.filePath("x.png")}).code, 2);
        // Smaller than the window can be: refused, not a distorted picture of a larger window.
        const Run small = app({"--size", "400x300", "--screenshot", dir.filePath("s.png")});
        QCOMPARE(small.code, 2);
        QVERIFY2(small.err.contains("smaller than the window's least size"), qPrintable(small.err));
        QVERIFY(!QFile::exists(dir.filePath("s.png")));
        const Run r = app({"--preset", "point", "--screenshot", dir.filePath("no/dir/x.png")});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("could not write"));
    }
};

QTEST_GUILESS_MAIN(TestHeadless)
#include "test_headless.moc"
