// jamscope-cli strain end to end: presets, the events JSON other tools read, bad input, and the
// faults of issue 11: outputs checked before the run and written all or nothing, steps that cannot
// change the strain, SIGINT, SIGTERM and SIGKILL, a read-only folder, a full disk (a file size
// limit, and a small tmpfs).
#include "CliFaults.hpp"
#include "ExitCodes.hpp"
#include "ProcessRun.hpp"
#include "io/TrajectoryFile.hpp"
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <cfloat>
#include <csignal>
#include <cstring>
#include <sched.h>
#include <sys/mount.h>

namespace {

using Run = ProcessRun;
using faults::contents;
using faults::temporaries;

Run cli(const QStringList& args, const std::function<void(QProcess&)>& setup = {}) {
    return runProgram(QStringLiteral(JAMSCOPE_CLI), args, setup);
}

QJsonArray events(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).array();
}

/// Whether the run computed steps: its progress or event lines.
bool computed(const Run& r) {
    return r.err.contains(QRegularExpression("strain: (gamma|eta|phi) =")) ||
           r.err.contains("change at");
}

/// The CLI with JAMSCOPE_RESOURCES = root (its presets/ folder).
std::function<void(QProcess&)> withResources(const QString& root) {
    return [root](QProcess& p) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("JAMSCOPE_RESOURCES", root);
        p.setProcessEnvironment(env);
    };
}

void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

/// Starts the crystal preset in steps of 1e-6 (3e5 steps) and waits until it is under way: its
/// first contact change reported, near eta = 1.9e-4 (a fixed delay raced the start-up on a loaded
/// machine).
bool startLongRun(QProcess& p, const QStringList& outputs) {
    p.start(QStringLiteral(JAMSCOPE_CLI),
            QStringList{"strain", "--preset", "crystal", "--step", "1e-6"} + outputs);
    if (!p.waitForStarted())
        return false;
    p.setReadChannel(QProcess::StandardError);
    QByteArray err;
    QElapsedTimer clock;
    clock.start();
    while (!err.contains("change at") && clock.elapsed() < 120000 &&
           p.state() == QProcess::Running) {
        p.waitForReadyRead(1000);
        err += p.readAllStandardError();
    }
    return err.contains("change at") && p.state() == QProcess::Running;
}

/// Sends the signal and returns the exit code, -1 if the process died of a signal.
int stop(QProcess& p, int signal) {
    ::kill(static_cast<pid_t>(p.processId()), signal);
    if (!p.waitForFinished(60000))
        return -2;
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

} // namespace

class TestStrainCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    QString path(const QString& name) const { return dir.filePath(name); }

private slots:
    void initTestCase() {
        QVERIFY(dir.isValid());
        const Run g = cli({"generate", "--n", "16", "--seed", "3", "-o", path("g.h5")});
        QVERIFY2(g.code == 0, qPrintable(g.err));
        QCOMPARE(cli({"convert", path("g.h5"), path("g.xyz")}).code, 0);
    }

    // Each preset shows the phenomenon it is named after (resources/presets/*.preset).
    void presetsShowTheirEvents_data() {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<QStringList>("types");
        QTest::newRow("jump") << "jump" << QStringList{"jump"};
        QTest::newRow("point") << "point" << QStringList{"point", "point"};
        QTest::newRow("gamma-pressure")
            << "gamma-pressure" << QStringList{"jump", "point", "point"};
        QTest::newRow("hertzian") << "hertzian" << QStringList{"point", "point"};
    }
    void presetsShowTheirEvents() {
        QFETCH(QString, preset);
        QFETCH(QStringList, types);
        const QString traj = path(preset + ".h5"), ev = path(preset + ".json");
        const Run r = cli({"strain", "--preset", preset, "-o", traj, "--events", ev});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray list = events(ev);
        QCOMPARE(list.size(), types.size());
        for (int k = 0; k < list.size(); ++k) {
            const QJsonObject e = list[k].toObject();
            QCOMPARE(e.value("type").toString(), types[k]);
            for (const char* key :
                 {"strain", "bracket", "added", "removed", "dU", "dG", "displacement_excess"})
                QVERIFY2(e.contains(key), key);
            const QJsonArray bracket = e.value("bracket").toArray();
            QVERIFY(bracket[1].toDouble() - bracket[0].toDouble() <= 1e-9);
            QVERIFY(e.value("strain").toDouble() >= bracket[0].toDouble());
            QVERIFY(e.value("strain").toDouble() <= bracket[1].toDouble());
            // A point change adds or removes contacts without moving the disks.
            if (types[k] == "point")
                QVERIFY(e.value("displacement_excess").toDouble() < 1e-9);
            else
                QVERIFY(e.value("displacement_excess").toDouble() > 1e-4);
        }
        const auto t = jamscope::readTrajectory<long double>(traj.toStdString());
        QVERIFY(t.frames.size() > 10);
    }

    void listsPresets() {
        const Run r = cli({"strain", "--list-presets"});
        QCOMPARE(r.code, 0);
        for (const char* name : {"jump", "point", "crystal", "hertzian", "gamma-pressure"})
            QVERIFY2(r.out.contains(name), name);
    }

    void generatedPackingEveryProtocol_data() {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("shear phi") << QStringList{"--protocol", "shear", "--to", "0.002"};
        QTest::newRow("shear p") << QStringList{"--protocol", "shear", "--ensemble",
                                                "pressure",   "--to",  "0.002"};
        QTest::newRow("poly phi") << QStringList{"--protocol", "poly", "--to", "0.202"};
        QTest::newRow("poly p") << QStringList{"--protocol", "poly", "--ensemble", "pressure",
                                               "--pressure", "2e-4", "--to",       "0.202"};
        QTest::newRow("compress") << QStringList{"--protocol", "compress", "--to", "0.86",
                                                 "--adaptive"};
    }
    void generatedPackingEveryProtocol() {
        QFETCH(QStringList, args);
        const QString in = path("g.h5");
        if (!QFile::exists(in))
            QCOMPARE(cli({"generate", "--n", "16", "--seed", "3", "-o", in}).code, 0);
        const QString out = path("g-" + QString::fromLatin1(QTest::currentDataTag()) + ".h5");
        const QString final = path("final.xyz");
        QFile::remove(final);
        const Run r = cli(QStringList{"strain", in, "-o", out, "--final", final} + args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(out));
        QCOMPARE(cli({"measure", final, "--json"}).code, 0);
    }

    void badInput_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("protocol") << QStringList{"--protocol", "twist", "--to", "1"} << "protocol";
        QTest::newRow("compress at p")
            << QStringList{"--protocol", "compress", "--ensemble", "pressure", "--to", "0.9"}
            << "compression";
        QTest::newRow("no target") << QStringList{"--protocol", "shear"} << "--to";
        QTest::newRow("step and adaptive")
            << QStringList{"--to", "0.1", "--step", "1e-3", "--adaptive"} << "--adaptive";
        QTest::newRow("eta makes a diameter negative")
            << QStringList{"--protocol", "poly", "--to", "3", "--step", "0.5"} << "diameter";
        QTest::newRow("pressure 0")
            << QStringList{"--ensemble", "pressure", "--pressure", "0", "--to", "0.01"}
            << "--pressure must be a number in (0, 1), got '0'";
    }
    void badInput() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const QString in = path("g.h5");
        if (!QFile::exists(in))
            QCOMPARE(cli({"generate", "--n", "16", "--seed", "3", "-o", in}).code, 0);
        const QString out = path("bad-" + QString::fromLatin1(QTest::currentDataTag()) + ".h5");
        const Run r = cli(QStringList{"strain", in, "-o", out} + args);
        QVERIFY(r.code == 2 || r.code == 3);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        if (r.code == 2)
            QVERIFY(!QFile::exists(out));
        const Run u = cli({"strain", "--preset", "nonexistent", "-o", out});
        QCOMPARE(u.code, 2);
        QVERIFY(u.err.contains("available"));
    }

    // ---- outputs: checked before the run, written all or nothing (issue 11, items 13 and 18) ----

    void outputsAreCheckedBeforeTheRun_data() {
        QTest::addColumn<QStringList>("outputs");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("message");
        QTest::addColumn<QString>("absent"); // a file that must not appear
        QTest::newRow("missing folder")
            << QStringList{"-o", path("no/such/s.h5")} << int(jamscope::Failure)
            << "the folder '" + path("no/such") + "' does not exist" << path("no");
        QTest::newRow("-o is a folder") << QStringList{"-o", dir.path()} << int(jamscope::BadUsage)
                                        << "-o '" + dir.path() + "' is a folder" << QString();
        QTest::newRow("--events is a folder")
            << QStringList{"-o", path("s2.h5"), "--events", dir.path()} << int(jamscope::BadUsage)
            << "--events '" + dir.path() + "' is a folder" << path("s2.h5");
        QTest::newRow("--final in a missing folder")
            << QStringList{"-o", path("s3.h5"), "--final", path("nodir/f.xyz")}
            << int(jamscope::Failure) << "does not exist" << path("s3.h5");
        QTest::newRow("trajectory named .xyz")
            << QStringList{"-o", path("s4.xyz")} << int(jamscope::BadUsage) << "H5MD"
            << path("s4.xyz");
    }
    void outputsAreCheckedBeforeTheRun() {
        QFETCH(QStringList, outputs);
        QFETCH(int, code);
        QFETCH(QString, message);
        QFETCH(QString, absent);
        const QStringList before = QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden);
        const Run r = cli(QStringList{"strain", path("g.h5"), "--to", "0.001"} + outputs);
        QCOMPARE(r.code, code);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY2(!computed(r), qPrintable(r.err));
        if (!absent.isEmpty())
            QVERIFY(!QFile::exists(absent));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden), before);
    }

    // Each row works on its own copy of the input (in.h5, in.xyz), with a hard and a symbolic
    // link to it, so that an old run that overwrote it spoils no other test.
    void outputsMayNotNameTheInputOrEachOther_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString in = path("in/in.h5"), t = path("in/t.h5");
        QTest::newRow("-o and --events alike")
            << QStringList{in, "-o", t, "--events", t} << "-o and --events name the same file";
        QTest::newRow("-o and --final alike, spelt differently")
            << QStringList{in, "-o", t, "--final", path("in/./sub/../t.h5")}
            << "-o and --final name the same file";
        QTest::newRow("--events over the input")
            << QStringList{path("in/in.xyz"), "-o", t, "--events", path("in/in.xyz")}
            << "is the input";
        QTest::newRow("-o over the input") << QStringList{in, "-o", in} << "is the input";
        QTest::newRow("-o over a hard link to the input")
            << QStringList{in, "-o", path("in/hard.h5")} << "is the input";
        QTest::newRow("--final over a symbolic link to the input")
            << QStringList{in, "-o", t, "--final", path("in/soft.h5")} << "is the input";
    }
    void outputsMayNotNameTheInputOrEachOther() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const QString folder = path("in");
        QVERIFY(QDir(folder).removeRecursively() && QDir(dir.path()).mkpath("in/sub"));
        QVERIFY(QFile::copy(path("g.h5"), folder + "/in.h5"));
        QVERIFY(QFile::copy(path("g.xyz"), folder + "/in.xyz"));
        QCOMPARE(::link(qPrintable(folder + "/in.h5"), qPrintable(folder + "/hard.h5")), 0);
        QVERIFY(QFile::link(folder + "/in.h5", folder + "/soft.h5"));
        const Run r = cli(QStringList{"strain"} + args + QStringList{"--to", "0.001"});
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY2(!computed(r), qPrintable(r.err));
        QVERIFY(contents(folder + "/in.h5") == contents(path("g.h5")));
        QVERIFY(contents(folder + "/in.xyz") == contents(path("g.xyz")));
        QVERIFY(!QFile::exists(folder + "/t.h5"));
        QVERIFY(temporaries(folder).isEmpty());
    }

    // A write that fails at the end of the run (here: the staging folder of one output removed
    // under the run) leaves every old output as it was, and the message says so.
    void aFailedWriteLeavesNothing_data() {
        QTest::addColumn<QString>("failing");
        QTest::newRow("--events") << "--events";
        QTest::newRow("--final") << "--final";
    }
    void aFailedWriteLeavesNothing() {
        QFETCH(QString, failing);
        const QString sub = path("failing");
        QDir(dir.path()).mkpath("failing");
        const QString t = path("w.h5"), e = (failing == "--events" ? sub : dir.path()) + "/w.json",
                      f = (failing == "--final" ? sub : dir.path()) + "/w.xyz";
        const QStringList outputs{"-o", t, "--events", e, "--final", f};
        QCOMPARE(cli(QStringList{"strain", path("g.h5"), "--to", "1e-4"} + outputs).code, 0);
        const QByteArray oldT = contents(t), oldE = contents(e), oldF = contents(f);
        QProcess p;
        QVERIFY(startLongRun(p, outputs));
        const QStringList staged = temporaries(sub);
        QCOMPARE(staged.size(), 1);
        QVERIFY(QDir(sub + "/" + staged[0]).removeRecursively());
        QCOMPARE(stop(p, SIGINT), int(jamscope::Failure));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        const QString target = failing == "--events" ? e : f;
        QVERIFY2(err.contains("cannot write '" + target + "'") && err.contains("nothing written"),
                 qPrintable(err));
        QVERIFY(contents(t) == oldT && contents(e) == oldE && contents(f) == oldF);
        QVERIFY(temporaries(dir.path()).isEmpty() && temporaries(sub).isEmpty());
    }

    // ---- steps and targets (item 17) ----------------------------------------------------------

    // At gamma = 100, doubles are 1.4e-14 apart: a step of 1e-15 cannot change the strain (the
    // old run repeated the same frame until memory ran out). In long double it can.
    void aStepMustChangeTheStrain() {
        const QString g100 = path("g100.xyz"), out = path("s100.h5");
        QString text = QString::fromUtf8(contents(path("g.xyz")));
        const QRegularExpression lattice("Lattice=\"(\\S+) 0 0 0 ");
        const QRegularExpressionMatch m = lattice.match(text);
        QVERIFY(m.hasMatch());
        const double lx = m.captured(1).toDouble();
        text.replace(lattice, "Lattice=\"\\1 0 0 " + QString::number(100 * lx, 'g', 21) + " ");
        text.replace("gamma=0 ", "gamma=100 ");
        writeText(g100, text.toUtf8());
        Run r = cli({"strain", g100, "--precision", "double", "--to", "100.000000000001", "--step",
                     "1e-15", "-o", out});
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains("the strain step 1e-15 cannot change the strain") &&
                     r.err.contains("7.10543e-15"),
                 qPrintable(r.err));
        QVERIFY(!computed(r) && !QFile::exists(out));
        r = cli({"strain", g100, "--precision", "long", "--to", "100.0000000000001", "--step",
                 "1e-15", "-o", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const auto t = jamscope::readTrajectory<long double>(out.toStdString());
        QVERIFY(t.frames.size() > 2);
        // The end, to the rounding of the (double) strain coordinate: 2 ulps at 100.
        QVERIFY(std::abs(t.observables.back().strain - 100.0000000000001) <= 3e-14);
        for (std::size_t k = 1; k < t.frames.size(); ++k)
            QVERIFY(t.frames[k].box.gamma > t.frames[k - 1].box.gamma);
    }

    // The run ends exactly at --to, not a step before (9.9e-14 in the old run).
    void theRunEndsAtTheTarget_data() {
        QTest::addColumn<QString>("precision");
        QTest::addColumn<QString>("to");
        QTest::newRow("long, 1e-13") << "long"
                                     << "1e-13";
        QTest::newRow("double, 1e-13") << "double"
                                       << "1e-13";
        QTest::newRow("long, -2e-13") << "long"
                                      << "-2e-13";
    }
    void theRunEndsAtTheTarget() {
        QFETCH(QString, precision);
        QFETCH(QString, to);
        const QString out = path("end.h5");
        const Run r = cli({"strain", path("g.h5"), "--precision", precision, "--to", to, "--step",
                           "1e-15", "-o", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("gamma 0 -> " + to + ","), qPrintable(r.out));
        const auto t = jamscope::readTrajectory<long double>(out.toStdString());
        const double target = to.toDouble();
        QCOMPARE(long(t.frames.size()), std::lround(std::abs(target) / 1e-15) + 1);
        QVERIFY(std::abs(t.observables.back().strain - target) <=
                2 * DBL_EPSILON * std::abs(target));
    }

    // A preset's to, step and pressure get the checks of the options that override them.
    void presetValuesAreChecked_data() {
        QTest::addColumn<QByteArray>("lines");
        QTest::addColumn<QString>("message");
        QTest::newRow("step 1e-300") << QByteArray("to = 0.001\nstep = 1e-300\n")
                                     << "--step must be a number in [1e-15, 1], got '1e-300'";
        QTest::newRow("step 1e-320") << QByteArray("to = 0.001\nstep = 1e-320\n")
                                     << "--step must be a number in [1e-15, 1], got '9.99989e-321'";
        QTest::newRow("to -9.2e18") << QByteArray("to = -9.2e18\nstep = 1e-4\n")
                                    << "--to must be a number in [-1e+06, 1e+06], got '-9.2e+18'";
        QTest::newRow("step 1e-15 to 0.3")
            << QByteArray("to = 0.3\nstep = 1e-15\n")
            << "in steps of 1e-15 would take 3e+14 steps, more than the limit of 1e+07";
        QTest::newRow("pressure 2") << QByteArray("ensemble = pressure\npressure = 2\nto = 0.001\n")
                                    << "--pressure must be a number in (0, 1), got '2'";
    }
    void presetValuesAreChecked() {
        QFETCH(QByteArray, lines);
        QFETCH(QString, message);
        const QString root = path("bad-presets");
        QDir(dir.path()).mkpath("bad-presets/presets");
        QFile::copy(path("g.h5"), root + "/presets/g.h5");
        writeText(root + "/presets/odd.preset",
                  "title = odd\nfigure = none\npacking = g.h5\nprotocol = shear\n" + lines);
        const QString out = path("odd.h5");
        const Run r = cli({"strain", "--preset", "odd", "-o", out}, withResources(root));
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!computed(r) && !QFile::exists(out));
    }

    // ---- usage and messages (item 14) ---------------------------------------------------------

    // --protocol and --ensemble are optional, with the defaults the help states.
    void ensembleIsOptional() {
        const Run h = cli({"strain", "--help"});
        QCOMPARE(h.code, 0);
        QVERIFY2(h.out.contains("[--protocol shear|poly|compress]") &&
                     h.out.contains("[--ensemble phi|pressure]") &&
                     h.out.contains("Defaults: --protocol shear, --ensemble phi"),
                 qPrintable(h.out));
        const QString out = path("defaults.h5");
        const Run r = cli({"strain", path("g.h5"), "--to", "2e-4", "-o", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("shear at fixed phi"));
        const auto t = jamscope::readTrajectory<long double>(out.toStdString());
        QVERIFY(t.protocol == jamscope::Protocol::Shear);
        QVERIFY(t.ensemble == jamscope::Ensemble::FixedPhi);
    }

    // An adaptive run shows its progress, on a terminal and in a log, up to its last state (on a
    // terminal the old line was throttled to 10 per second and a short run showed none).
    void adaptiveRunsShowProgress() {
        const QStringList args{"strain", path("g.h5"),       "--to", "0.01", "--adaptive",
                               "-o",     path("adaptive.h5")};
        const faults::TerminalRun t = faults::runOnTerminal(QStringLiteral(JAMSCOPE_CLI), args);
        QCOMPARE(t.code, 0);
        const QString screen = QString::fromUtf8(t.output);
        QVERIFY2(
            screen.contains(QRegularExpression("strain: gamma = 0\\.01 \\(100%\\), step \\d+")),
            qPrintable(screen));
        const Run log = cli(args);
        QCOMPARE(log.code, 0);
        QVERIFY2(log.err.contains(QRegularExpression("^strain: gamma = \\S+ \\(\\d+%\\), step 1 ",
                                                     QRegularExpression::MultilineOption)) &&
                     log.err.contains("strain: gamma = 0.01 (100%)"),
                 qPrintable(log.err));
    }

    // One invalid preset file: the others are still listed; it is named with its line and error.
    void listPresetsReportsAnInvalidOne() {
        const QString root = path("listed");
        QDir(dir.path()).mkpath("listed/presets");
        const QString shipped = QStringLiteral(JAMSCOPE_RESOURCE_DIR "/presets");
        for (const QString& name : QDir(shipped).entryList(QDir::Files))
            QVERIFY(QFile::copy(shipped + "/" + name, root + "/presets/" + name));
        writeText(root + "/presets/aaa-broken.preset", "title = broken\nno equals sign here\n");
        const Run r = cli({"strain", "--list-presets"}, withResources(root));
        QCOMPARE(r.code, int(jamscope::BadUsage));
        for (const char* name : {"jump", "point", "crystal", "hertzian", "gamma-pressure"})
            QVERIFY2(r.out.contains(name), name);
        QVERIFY2(r.err.contains("aaa-broken.preset:2: expected key = value"), qPrintable(r.err));
        QVERIFY(!r.out.contains("aaa-broken"));
    }

    // ---- faults (issue 11, standing checks; items 13 and 19) ----------------------------------

    // Ctrl-C and SIGTERM alike: the run stops and writes every step so far, leaving no temporary.
    void interruptKeepsAValidTrajectory_data() {
        QTest::addColumn<int>("signal");
        QTest::newRow("SIGINT") << SIGINT;
        QTest::newRow("SIGTERM") << SIGTERM;
    }
    void interruptKeepsAValidTrajectory() {
        QFETCH(int, signal);
        const QString out = path("long.h5"), ev = path("long.json"), final = path("long.xyz");
        QFile::remove(out);
        QProcess p;
        QVERIFY(startLongRun(p, {"-o", out, "--events", ev, "--final", final}));
        QCOMPARE(stop(p, signal), int(jamscope::Interrupted));
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains("interrupted; the "));
        const auto t = jamscope::readTrajectory<long double>(out.toStdString());
        QVERIFY(t.frames.size() >= 2);
        QVERIFY(t.observables.back().strain > 0);
        QVERIFY(events(ev).size() >= 1);
        QCOMPARE(cli({"measure", final, "--json"}).code, 0);
        QVERIFY(temporaries(dir.path()).isEmpty());
    }

    // SIGKILL cannot be handled: the old output stays as it was, the killed run's staging stays
    // behind, and the next run of the same output removes it (and any temporary of that name
    // whose process is gone, such as one a write killed half-way left).
    void sigkillKeepsTheOldFileAndTheNextRunCleansUp() {
        const QString out = path("kill.h5");
        QCOMPARE(cli({"strain", path("g.h5"), "--to", "1e-4", "-o", out}).code, 0);
        const QByteArray old = contents(out);
        QProcess p;
        QVERIFY(startLongRun(p, {"-o", out}));
        QCOMPARE(stop(p, SIGKILL), -1);
        QVERIFY(contents(out) == old);
        QCOMPARE(temporaries(dir.path()).size(), 1);
        writeText(path(".kill.h5.tmp-" + QString::number(testing::deadPid()) + "-0-123456"),
                  "half a file");
        // A temporary of another file, and one of a process that still runs, stay.
        const QString other = path(".other.h5.tmp-" + QString::number(testing::deadPid()) + "-0-1");
        const QString running = path(".kill.h5.tmp-" + QString::number(::getpid()) + "-0-1");
        writeText(other, "");
        writeText(running, "");
        QCOMPARE(temporaries(dir.path()).size(), 4);
        const Run r = cli({"strain", path("g.h5"), "--to", "2e-4", "-o", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(temporaries(dir.path()),
                 (QStringList{QFileInfo(running).fileName(), QFileInfo(other).fileName()}));
        QVERIFY(QFile::remove(other) && QFile::remove(running));
        QCOMPARE(jamscope::readTrajectory<double>(out.toStdString()).frames.size(), std::size_t(3));
    }

    void readOnlyFolder() {
        QFile::setPermissions(dir.path(), QFile::permissions(dir.path()) | QFile::ReadOther |
                                              QFile::ExeOther | QFile::ReadGroup | QFile::ExeGroup);
        QDir(dir.path()).mkpath("read-only");
        const QString ro = path("read-only");
        QVERIFY(QFile::setPermissions(ro, QFile::ReadOwner | QFile::ExeOwner | QFile::ReadOther |
                                              QFile::ExeOther));
        const Run r = cli({"strain", path("g.h5"), "--to", "0.001", "-o", ro + "/t.h5"},
                          faults::unprivileged());
        QCOMPARE(r.code, int(jamscope::Failure));
        QVERIFY2(r.err.contains("the folder '" + ro + "' is not writable (Permission denied)"),
                 qPrintable(r.err));
        QVERIFY(!computed(r));
        QVERIFY(
            QDir(ro).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
    }

    // A full disk (a 64 KiB limit on each file; the trajectory needs about 90 KiB): the write
    // fails, the message says so, and the old outputs stay as they were.
    void fullDisk() {
        const QString t = path("full.h5"), e = path("full.json"), f = path("full.xyz");
        const QStringList args{"strain", path("g.h5"), "--to", "1e-4",    "-o",
                               t,        "--events",   e,      "--final", f};
        QCOMPARE(cli(args).code, 0);
        const QByteArray oldT = contents(t), oldE = contents(e), oldF = contents(f);
        QVERIFY(oldT.size() > 65536 && oldF.size() < 65536);
        QFile::remove(t);
        const Run r = cli(args, faults::fileSizeLimit(65536));
        QCOMPARE(r.code, int(jamscope::Failure));
        QVERIFY2(r.err.contains("cannot write '" + t + "': File too large; nothing written"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(t) && contents(e) == oldE && contents(f) == oldF);
        QVERIFY(temporaries(dir.path()).isEmpty());
    }

    // A really full disk: a 128 KiB tmpfs, mounted in a mount namespace of this test process
    // alone, so that nothing outlives the test (CI runs as root, which may mount). The first
    // trajectory fits; the second, written beside the first before it replaces it, does not.
    void fullTmpfs() {
        QVERIFY2(::unshare(CLONE_NEWNS) == 0, std::strerror(errno));
        QVERIFY2(::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0,
                 std::strerror(errno));
        const QString disk = path("tmpfs");
        QVERIFY(QDir().mkpath(disk));
        QVERIFY2(::mount("tmpfs", disk.toLocal8Bit().constData(), "tmpfs", 0, "size=128k") == 0,
                 std::strerror(errno));
        const QString t = disk + "/t.h5";
        QCOMPARE(cli({"strain", path("g.h5"), "--to", "1e-4", "-o", t}).code, 0);
        const QByteArray old = contents(t);
        QVERIFY(old.size() > 65536);
        const Run r = cli({"strain", path("g.h5"), "--to", "2e-4", "-o", t});
        QCOMPARE(r.code, int(jamscope::Failure));
        QVERIFY2(r.err.contains("cannot write '" + t + "': No space left on device"),
                 qPrintable(r.err));
        QVERIFY(contents(t) == old);
        QVERIFY(temporaries(disk).isEmpty());
        QCOMPARE(::umount2(disk.toLocal8Bit().constData(), MNT_DETACH), 0);
    }
};

QTEST_GUILESS_MAIN(TestStrainCli)
#include "test_strain_cli.moc"
