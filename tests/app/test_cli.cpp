// jamscope-cli end to end: the interface other tools rely on (DESIGN.md section 4). Each bad input
// gives a clear message on stderr, a non-zero exit code and no output file.
#include "CliFaults.hpp"
#include "ExitCodes.hpp"
#include "ProcessRun.hpp"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <unistd.h>

namespace {

using Run = ProcessRun;

Run cli(const QStringList& args, const std::function<void(QProcess&)>& setup = {}) {
    return runProgram(QStringLiteral(JAMSCOPE_CLI), args, setup);
}

QStringList lines(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
}

QJsonObject json(const Run& r) {
    return QJsonDocument::fromJson(r.out.toUtf8()).object();
}

void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    QString path(const QString& name) const { return dir.filePath(name); }

private slots:
    void helpEverywhere_data() {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("top") << QStringList{"--help"};
        for (const char* c : {"generate", "measure", "minimize", "convert"})
            QTest::newRow(c) << QStringList{c, "--help"};
    }
    void helpEverywhere() {
        QFETCH(QStringList, args);
        const Run r = cli(args);
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("Usage"));
    }

    // The README's first command: the default packing, measured, with every key of DESIGN.md 4.
    void defaultPackingMeasured() {
        const QString file = path("default.h5");
        const Run g = cli({"generate", "-o", file});
        QVERIFY2(g.code == 0, qPrintable(g.err));
        const Run m = cli({"measure", file, "--json"});
        QCOMPARE(m.code, 0);
        const QJsonObject o = json(m);
        for (const char* key : {"N",
                                "phi",
                                "alpha",
                                "eta",
                                "gamma",
                                "Lx",
                                "Ly",
                                "energy",
                                "enthalpy",
                                "pressure",
                                "shear_stress",
                                "shear_modulus",
                                "shear_modulus_affine",
                                "bulk_modulus",
                                "bulk_modulus_affine",
                                "poly_stress",
                                "poly_modulus",
                                "poly_modulus_affine",
                                "contacts",
                                "contacts_iso",
                                "rattlers",
                                "z",
                                "force_balance"})
            QVERIFY2(o.contains(key) && o.value(key).isDouble(), key);
        QCOMPARE(o.value("N").toInt(), 64);
        QCOMPARE(o.value("alpha").toDouble(), 2.0);
        QCOMPARE(o.value("precision").toString(), QString("long"));
        QVERIFY(o.value("force_balance").toDouble() < 1e-14);
        QVERIFY(o.value("contacts").toInt() >= o.value("contacts_iso").toInt());
        QVERIFY(std::abs(o.value("pressure").toDouble() / 1e-4 - 1) < 1e-3);
        // Full precision: 21 significant digits for long double.
        QVERIFY(m.out.contains(QRegularExpression("\"energy\": [0-9.]{18,}e-")));
        // The text form carries the same values.
        const Run t = cli({"measure", file});
        QCOMPARE(t.code, 0);
        QVERIFY(t.out.contains("shear_modulus_affine"));
    }

    // Issue 11: G < 0 in a stable state was not flagged by measure. N = 64, seed 3 at p = 1e-7
    // has G = -1.1e-6 (affine part +0.29, so the sign is far above rounding) and a positive
    // definite Hessian; the crystal has G > 0.
    void negativeShearModulusIsFlagged() {
        const QString low = path("negative.h5"), crystal = path("positive.h5");
        QCOMPARE(
            cli({"generate", "--n", "64", "--seed", "3", "--pressure", "1e-7", "-o", low}).code, 0);
        QCOMPARE(cli({"generate", "--crystal", "--phi", "0.92", "-o", crystal}).code, 0);
        const QJsonObject m = json(cli({"measure", low, "--json"}));
        QVERIFY(m.value("stable").toBool());
        QVERIFY(m.value("shear_modulus").toDouble() < 0);
        QVERIFY(m.value("shear_modulus_negative").toBool());
        QVERIFY(cli({"measure", low}).out.contains("note: G < 0 in a stable state"));
        QVERIFY(
            !json(cli({"measure", crystal, "--json"})).value("shear_modulus_negative").toBool());
        QVERIFY(!cli({"measure", crystal}).out.contains("G < 0"));
    }

    void crystalAndConvertRoundTrip() {
        const QString xyz = path("crystal.xyz"), h5 = path("crystal.h5"), back = path("back.xyz");
        QCOMPARE(cli({"generate", "--crystal", "--nx", "4", "--ny", "4", "--phi", "0.92",
                      "--precision", "double", "-o", xyz})
                     .code,
                 0);
        QCOMPARE(cli({"convert", xyz, h5}).code, 0);
        QCOMPARE(cli({"convert", h5, back}).code, 0);
        const Run a = cli({"measure", xyz, "--json"}), b = cli({"measure", back, "--json"});
        QCOMPARE(a.code, 0);
        QCOMPARE(a.out, b.out);
        const QJsonObject o = json(a);
        // The reference crystal numbers (alpha = 2, phi = 0.92, 4 x 4), given to 10 digits: half a
        // unit of the last digit is 4e-9 relative for p.
        QVERIFY(std::abs(o.value("pressure").toDouble() / 0.0124650286 - 1) < 5e-9);
        QVERIFY(std::abs(o.value("bulk_modulus").toDouble() / 0.8722579181 - 1) < 1e-9);
        QVERIFY(std::abs(o.value("shear_modulus").toDouble() / 0.5648852406 - 1) < 1e-9);
        QCOMPARE(o.value("contacts").toInt(), 48);
    }

    void minimizeReports() {
        const QString in = path("crystal.xyz"), out = path("min.h5");
        const Run r = cli({"minimize", in, "-o", out, "--json", "--tol", "1e-13"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = json(r);
        QCOMPARE(o.value("status").toString(), QString("converged"));
        QVERIFY(o.value("force_balance").toDouble() < 1e-13);
        QVERIFY(o.contains("fire_steps") && o.contains("newton_steps") && o.contains("seconds"));
        QVERIFY(QFile::exists(out));
        // FIRE 2.0 and an early hand-over (docs/benchmarks.md, Generation) reach the same
        // tolerance; a bad hand-over is refused as bad input.
        const Run f = cli({"minimize", in, "-o", out, "--json", "--tol", "1e-13", "--fire2",
                           "--newton-switch", "1e-3"});
        QVERIFY2(f.code == 0, qPrintable(f.err));
        QCOMPARE(json(f).value("status").toString(), QString("converged"));
        QCOMPARE(cli({"minimize", in, "-o", out, "--newton-switch", "-1"}).code, 2);
    }

    void notConvergedIsExitThree() {
        // Double cannot reach 1e-14 at N = 256 (DESIGN.md section 2): status, exit 3, file kept.
        const QString out = path("floor.h5");
        const Run r =
            cli({"generate", "--n", "256", "--seed", "7", "--precision", "double", "-o", out});
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.contains("precision-floor"));
        QVERIFY(QFile::exists(out));
    }

    // Issue 11: `generate --n 64 --seed 1 --pressure 1e-7` wrote p = 0 with 64 rattlers and exit
    // 0; the final state now meets the target to 1e-3 relative, jammed.
    void pressureTargetIsMet() {
        const QString out = path("low.h5");
        const Run r = cli(
            {"generate", "--n", "64", "--seed", "1", "--pressure", "1e-7", "-o", out, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(json(r).value("target_reached").toBool());
        const QJsonObject m = json(cli({"measure", out, "--json"}));
        QVERIFY(std::abs(m.value("pressure").toDouble() / 1e-7 - 1) <= 1e-3);
        QVERIFY(m.value("rattlers").toInt() < 64);
    }

    // A pressure target the precision cannot resolve is missed honestly: at p = 1e-14 the
    // overlaps of N = 16 (about p <sigma>) are only a few rounding units eps L ~ 1e-15 of double
    // positions, so p comes out within a few per cent, not 1e-3 (seeds 1-3 miss by 0.7 %, 0.4 %,
    // 7 %). Exit 3 with the reached value, the output written; long double reaches it.
    void missedPressureTargetIsExit3() {
        const QString out = path("p14.h5");
        const QStringList args{"generate", "--n", "16", "--seed", "1", "--pressure", "1e-14"};
        const Run r = cli(args + QStringList{"--precision", "double", "-o", out, "--json"});
        QCOMPARE(r.code, 3);
        QVERIFY(!json(r).value("target_reached").toBool());
        const double reached = json(r).value("pressure").toDouble();
        QVERIFY2(std::abs(reached / 1e-14 - 1) > 1e-3 && std::abs(reached / 1e-14 - 1) < 0.2,
                 qPrintable(QString::number(reached)));
        const QString said = QString("generate: the final state has p = %1, not within 1e-3 of the "
                                     "target 1e-14 (output written)")
                                 .arg(QString::number(reached, 'g', 6));
        QVERIFY2(r.err.contains(said), qPrintable(r.err + " / " + said));
        QVERIFY(QFile::exists(out));
        const Run l = cli(args + QStringList{"--precision", "long", "-o", path("p14l.h5")});
        QVERIFY2(l.code == 0, qPrintable(l.err));
    }

    // alpha = 1.5 used to hang. Without --tol the rounding floor that weak contacts set is
    // accepted (exit 0, status precision-floor); an explicit --tol below it is exit 3.
    void softExponentGenerates() {
        const QStringList args{"generate", "--n", "16",         "--alpha", "1.5",
                               "--seed",   "1",   "--pressure", "1e-4"};
        const Run r = cli(args + QStringList{"-o", path("a15.h5"), "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(json(r).value("status").toString(), QString("precision-floor"));
        QVERIFY(json(r).value("force_balance").toDouble() < 1e-12);
        QCOMPARE(cli(args + QStringList{"--tol", "1e-14", "-o", path("a15t.h5")}).code, 3);
    }

    void badInputs_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("message");
        QTest::newRow("eta makes a diameter negative")
            << QStringList{"generate", "--eta", "2.5"} << 2 << "--eta";
        QTest::newRow("N = 0") << QStringList{"generate", "--n", "0"} << 2 << "--n";
        QTest::newRow("NaN") << QStringList{"generate", "--pressure", "nan"} << 2 << "--pressure";
        QTest::newRow("both targets")
            << QStringList{"generate", "--phi", "0.9", "--pressure", "1e-4"} << 2 << "exactly one";
        QTest::newRow("odd ny") << QStringList{"generate", "--crystal", "--ny", "3", "--phi", "0.9"}
                                << 2 << "even";
        QTest::newRow("unknown option") << QStringList{"generate", "--bogus", "1"} << 2 << "bogus";
        QTest::newRow("bad precision")
            << QStringList{"generate", "--precision", "quad"} << 2 << "precision";
        QTest::newRow("unknown extension")
            << QStringList{"generate", "--n", "8"} << 2 << "extension";
    }
    void badInputs() {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QString, message);
        const QString out =
            path(QTest::currentDataTag() == QByteArray("unknown extension") ? "out.txt" : "bad.h5");
        const Run r = cli(args << "-o" << out);
        QCOMPARE(r.code, code);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
    }

    void badFiles() {
        // A disk overlapping its own image: N = 1 in a box smaller than its diameter.
        const QString tiny = path("tiny.xyz");
        writeText(tiny,
                  "1\nLattice=\"0.5 0 0 0 0.5 0 0 0 1\" Properties=species:S:1:pos:R:3:radius:R:1\n"
                  "A 0.1 0.1 0 0.5\n");
        Run r = cli({"measure", tiny});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("image"), qPrintable(r.err));
        // Truncated H5MD.
        const QString good = path("default.h5"), cut = path("cut.h5");
        QFile::copy(good, cut);
        QFile f(cut);
        QVERIFY(f.resize(f.size() / 2));
        r = cli({"measure", cut});
        QCOMPARE(r.code, 2);
        QVERIFY(!r.err.isEmpty());
        // Missing file; and minimize of a bad file leaves no output.
        r = cli({"measure", path("missing.h5")});
        QCOMPARE(r.code, 2);
        const QString out = path("never.h5");
        r = cli({"minimize", cut, "-o", out});
        QCOMPARE(r.code, 2);
        QVERIFY(!QFile::exists(out));
    }

    // ---- outputs (issue 11, items 13 and 18) -------------------------------------------------

    void outputNamingAFolder_data() {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("generate") << QStringList{"generate", "--crystal", "--phi", "0.92", "-o"};
        QTest::newRow("minimize") << QStringList{"minimize", path("crystal.xyz"), "-o"};
        QTest::newRow("convert") << QStringList{"convert", path("crystal.xyz")};
    }
    void outputNamingAFolder() {
        QFETCH(QStringList, args);
        const Run r = cli(args << dir.path());
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains("'" + dir.path() + "' is a folder; give a file name in it"),
                 qPrintable(r.err));
    }

    // The output is checked before the work: no compression step is taken for a file that
    // cannot be written.
    void generateChecksItsOutputFirst() {
        const QString out = path("no/such/dir/x.h5");
        const Run r = cli({"generate", "--n", "16", "-o", out});
        QCOMPARE(r.code, int(jamscope::Failure));
        QVERIFY2(r.err.contains("the folder '" + path("no/such/dir") + "' does not exist"),
                 qPrintable(r.err));
        QVERIFY2(!r.err.contains("phi ="), qPrintable(r.err));
    }

    void outputMayNotBeTheInput_data() {
        QTest::addColumn<QStringList>("args");
        const QString in = path("crystal.xyz");
        QTest::newRow("minimize") << QStringList{"minimize", in, "-o", in};
        QTest::newRow("minimize, a hard link")
            << QStringList{"minimize", path("hard.xyz"), "-o", in};
        QTest::newRow("convert") << QStringList{
            "convert", in, dir.path() + "/../" + QDir(dir.path()).dirName() + "/crystal.xyz"};
    }
    void outputMayNotBeTheInput() {
        QFETCH(QStringList, args);
        const QString in = path("crystal.xyz");
        if (!QFile::exists(path("hard.xyz")))
            QCOMPARE(::link(qPrintable(in), qPrintable(path("hard.xyz"))), 0);
        QFile f(in);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        const Run r = cli(args);
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains("is the input IN; writing it would destroy it"), qPrintable(r.err));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readAll() == before);
    }

    // ---- messages (item 14) -------------------------------------------------------------------

    // The real range, its ends open or closed as the validators have them, numbers with their
    // significant digits, and one prefix.
    void messagesStateTheRange_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("alpha 1") << QStringList{"--alpha", "1"}
                                 << "--alpha must be a number in (1, 100], got '1'";
        QTest::newRow("pressure 0")
            << QStringList{"--pressure", "0"} << "--pressure must be a number in (0, 1), got '0'";
        QTest::newRow("pressure 1")
            << QStringList{"--pressure", "1"} << "--pressure must be a number in (0, 1), got '1'";
        QTest::newRow("eta 2") << QStringList{"--eta", "2"}
                               << "--eta must be a number in [0, 2), got '2'";
        QTest::newRow("eta 2.5") << QStringList{"--eta", "2.5"}
                                 << "--eta must be a number in [0, 2), got '2.5'";
        QTest::newRow("phi 0.05") << QStringList{"--phi", "0.05"}
                                  << "--phi must be a number in (0.1, 1.5), got '0.05'";
        QTest::newRow("crystal phi 0") << QStringList{"--crystal", "--phi", "0"}
                                       << "--phi must be a number in (0, 2.5), got '0'";
        QTest::newRow("tol 0") << QStringList{"--tol", "0"}
                               << "--tol must be a number in (0, 1], got '0'";
        QTest::newRow("one prefix")
            << QStringList{"--phi", "0.9", "--pressure", "1e-4"}
            << "jamscope-cli generate: give exactly one of --phi and --pressure; nothing written";
    }
    void messagesStateTheRange() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const QString out = path("message.h5");
        const Run r = cli(QStringList{"generate"} + args + QStringList{"-o", out});
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY2(!r.err.contains("generate: generate:"), qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
    }

    // The exit codes are the ones of ExitCodes.hpp, and the help says what they mean.
    void exitCodesAreDocumented() {
        const Run h = cli({"--help"});
        QCOMPARE(h.code, int(jamscope::Ok));
        QVERIFY2(h.out.contains("Exit codes: 0 ok, 1 system failure (nothing written), 2 bad usage "
                                "or input (nothing written),\n3 not converged (output written), "
                                "130 interrupted by Ctrl-C (SIGINT) or SIGTERM"),
                 qPrintable(h.out));
        QCOMPARE(cli({"generate", "--n", "0", "-o", path("x.h5")}).code, int(jamscope::BadUsage));
        QCOMPARE(cli({"nosuch"}).code, int(jamscope::BadUsage));
    }

    // --json escapes what JSON cannot hold raw: a file name with a newline, a tab, U+0001,
    // quotes and a backslash; UTF-8 passes through. Qt's parser must read it back exactly.
    void jsonEscapesFileNames() {
        const QString name =
            QString::fromUtf8("we\"ird\\ na\tme\nwith\x01 \xc3\xa9\xe6\x97\xa5.xyz");
        const QString out = path(name);
        const Run g = cli({"generate", "--crystal", "--phi", "0.92", "-o", out, "--json"});
        QVERIFY2(g.code == 0, qPrintable(g.err));
        QJsonParseError error{};
        const QJsonDocument doc = QJsonDocument::fromJson(g.out.toUtf8(), &error);
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        QCOMPARE(doc.object().value("file").toString(), out);
        // Qt's parser also takes raw control characters in strings, which JSON forbids: the only
        // ones in the output are the newlines between the fields of the object.
        for (const QString& line : g.out.trimmed().split('\n'))
            QVERIFY2(line == "{" || line == "}" || line.startsWith("  \""), qPrintable(line));
        QVERIFY(!g.out.contains(QRegularExpression("[\\x00-\\x09\\x0b-\\x1f]")));
        const QString min = path(name + ".h5");
        const Run m = cli({"minimize", out, "-o", min, "--json"});
        QVERIFY2(m.code == 0, qPrintable(m.err));
        QCOMPARE(QJsonDocument::fromJson(m.out.toUtf8(), &error).object().value("file").toString(),
                 min);
        QCOMPARE(error.error, QJsonParseError::NoError);
    }

    // ---- data files (issue 9) -------------------------------------------------------------------

    // A packing through every format that holds one and back: the observables do not change.
    void packingThroughEveryFormat() {
        const QString xyz = path("fmt.xyz");
        QCOMPARE(cli({"generate", "--crystal", "--nx", "4", "--ny", "4", "--phi", "0.92",
                      "--precision", "double", "-o", xyz})
                     .code,
                 0);
        const Run original = cli({"measure", xyz, "--json"});
        for (const char* ext : {".data", ".lmp", ".h5", ".extxyz"}) {
            const QString there = path(QString("fmt") + ext),
                          back = path(QString("back") + ext + ".xyz");
            Run r = cli({"convert", xyz, there});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            r = cli({"convert", there, back});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QCOMPARE(cli({"measure", back, "--json"}).out, original.out);
            QCOMPARE(cli({"measure", there, "--json"}).out, original.out);
        }
        const Run v = cli({"convert", xyz, path("fmt.vtp")});
        QVERIFY2(v.code == 0, qPrintable(v.err));
        QVERIFY(lines(path("fmt.vtp")).first().startsWith("<?xml"));
    }

    // A trajectory written by strain opens in measure and convert, any frame of it.
    void trajectoryReopens() {
        const QString traj = path("jump.h5"), events = path("jump-events.csv");
        Run r = cli({"strain", "--preset", "jump", "-o", traj, "--events", events});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(lines(events).size(), 2); // the header and the jump
        QVERIFY(lines(events)[0].contains("delta_enthalpy_H"));
        const QJsonObject last = json(cli({"measure", traj, "--json"}));
        QCOMPARE(last.value("N").toInt(), 6);
        QVERIFY(std::abs(last.value("eta").toDouble() - 0.4) < 1e-12);
        QCOMPARE(cli({"measure", traj, "--json", "--frame", "-1"}).out,
                 cli({"measure", traj, "--json"}).out);
        const QJsonObject first = json(cli({"measure", traj, "--json", "--frame", "0"}));
        QVERIFY(std::abs(first.value("eta").toDouble() - 0.38) < 1e-12);
        r = cli({"measure", traj, "--frame", "21"});
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains("no frame 21: the file has 21 frames (0 to 20, or -21 to -1"),
                 qPrintable(r.err));

        // One frame to a packing; every frame to multi-frame XYZ, the same state at each index.
        r = cli({"convert", traj, path("f3.h5"), "--frame", "3"});
        QVERIFY2(r.code == 0 && r.out.contains("wrote frame 3 of"), qPrintable(r.err));
        QCOMPARE(cli({"measure", path("f3.h5"), "--json"}).out,
                 cli({"measure", traj, "--json", "--frame", "3"}).out);
        r = cli({"convert", traj, path("jump.xyz")});
        QVERIFY2(r.code == 0 && r.out.contains("the 21 frames"), qPrintable(r.err));
        QCOMPARE(cli({"measure", path("jump.xyz"), "--json", "--frame", "3"}).out,
                 cli({"measure", traj, "--json", "--frame", "3"}).out);
        QCOMPARE(lines(path("jump.xyz")).size(), 21 * 8);

        // A ParaView series, the observables and the events as CSV, the events as JSON.
        r = cli({"convert", traj, path("jump.pvd")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QDir(path("jump")).entryList({"jump_*.vtp"}, QDir::Files).size(), 21);
        QCOMPARE(lines(path("jump.pvd")).filter("<DataSet timestep=").size(), 21);
        r = cli({"convert", traj, path("obs.csv"), "--events", path("ev.json")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(lines(path("obs.csv")).size(), 22);
        QVERIFY(lines(path("obs.csv"))[0].startsWith("step,eta,potential_energy_U,enthalpy_H,"));
        QJsonParseError error{};
        const QJsonArray list =
            QJsonDocument::fromJson(faults::contents(path("ev.json")), &error).array();
        QCOMPARE(error.error, QJsonParseError::NoError);
        QCOMPARE(list.size(), 1);
        QCOMPARE(list[0].toObject().value("type").toString(), QString("jump"));
        r = cli({"convert", traj, "--events", path("ev2.csv")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(faults::contents(path("ev2.csv")), faults::contents(events));
        // A second series replaces the first.
        r = cli({"convert", traj, path("jump.pvd")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(faults::temporaries(dir.path()).isEmpty());
    }

    // LAMMPS files made elsewhere: sizes by type when the file has none.
    void lammpsDumpWithTypeSizes() {
        writeText(path("two.dump"), "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX "
                                    "BOUNDS xy xz yz pp pp pp\n0 3.5 0.5\n0 3 0\n-1 1 0\nITEM: "
                                    "ATOMS id type x y z\n1 1 1 1 0\n2 2 2.2 2 0\n");
        Run r = cli({"measure", path("two.dump"), "--json", "--type-diameter", "1:1.0,2:1.4"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(json(r).value("gamma").toDouble(), 0.5 / 3);
        QCOMPARE(json(r).value("Lx").toDouble(), 3.0);
        r = cli({"measure", path("two.dump")});
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains("--type-diameter"), qPrintable(r.err));
        r = cli({"measure", path("two.dump"), "--type-diameter", "1:1.0,2"});
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains("--type-diameter '2' is not TYPE:DIAMETER"), qPrintable(r.err));
    }

    // What convert cannot do is refused before anything is written, and says why.
    void refusedConversions_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::addColumn<QString>("output");
        const QString xyz = path("fmt.xyz"), traj = path("jump.h5");
        QTest::newRow("packing to csv")
            << QStringList{xyz, path("no.csv")} << "CSV OUT is written from an H5MD trajectory"
            << path("no.csv");
        QTest::newRow("packing to pvd") << QStringList{xyz, path("no.pvd")}
                                        << "ParaView collection OUT is written from an H5MD "
                                           "trajectory"
                                        << path("no.pvd");
        QTest::newRow("events of a packing")
            << QStringList{xyz, path("no.h5"), "--events", path("no.json")}
            << "--events is written from an H5MD trajectory" << path("no.json");
        QTest::newRow("to a dump") << QStringList{xyz, path("no.dump")}
                                   << "not as LAMMPS dump (read only)" << path("no.dump");
        QTest::newRow("from a vtp") << QStringList{path("fmt.vtp"), path("no.h5")}
                                    << "writes for other tools but does not read" << path("no.h5");
        QTest::newRow("frame of a series") << QStringList{traj, path("no.pvd"), "--frame", "2"}
                                           << "--frame picks one state" << path("no.pvd");
        QTest::newRow("type sizes of an xyz")
            << QStringList{xyz, path("no.h5"), "--type-diameter", "1:1"}
            << "--type-diameter is for LAMMPS files" << path("no.h5");
        QTest::newRow("unknown extension") << QStringList{xyz, path("no.txt")}
                                           << "unknown file extension '.txt'" << path("no.txt");
        QTest::newRow("events to h5")
            << QStringList{traj, "--events", path("no.h5")}
            << "events are written as JSON (.json) or CSV (.csv)" << path("no.h5");
        QTest::newRow("no OUT") << QStringList{traj} << "give IN and OUT" << path("no.h5");
    }
    void refusedConversions() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QFETCH(QString, output);
        const Run r = cli(QStringList{"convert"} + args);
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QFile::exists(output));
        QVERIFY(faults::temporaries(dir.path()).isEmpty());
    }

    // Every command's outputs: an extension that does not match what is written is refused.
    void outputExtensionsMatch_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString xyz = path("fmt.xyz");
        QTest::newRow("strain -o xyz")
            << QStringList{"strain", xyz, "--to", "0.001", "-o", path("s.xyz")}
            << "-o '" + path("s.xyz") + "': a trajectory is an H5MD file";
        QTest::newRow("strain --events h5")
            << QStringList{"strain", xyz,          "--to",     "0.001",
                           "-o",     path("s.h5"), "--events", path("e.h5")}
            << "--events '" + path("e.h5") + "': events are written as JSON (.json) or CSV";
        QTest::newRow("strain --final pvd")
            << QStringList{"strain", xyz,          "--to",    "0.001",
                           "-o",     path("s.h5"), "--final", path("f.pvd")}
            << "--final '" + path("f.pvd") + "': a packing is written as .h5";
        QTest::newRow("generate -o dump")
            << QStringList{"generate", "--crystal", "--phi", "0.9", "-o", path("g.dump")}
            << "not as LAMMPS dump (read only)";
        QTest::newRow("minimize -o csv")
            << QStringList{"minimize", xyz, "-o", path("m.csv")} << "a packing is written as";
    }
    void outputExtensionsMatch() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Run r = cli(args);
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        for (const char* name : {"s.xyz", "s.h5", "e.h5", "f.pvd", "g.dump", "m.csv"})
            QVERIFY2(!QFile::exists(path(name)), name);
    }

    // A series to a read-only folder or a full disk: a clear message, and nothing is left.
    void seriesToAReadOnlyFolder() {
        QFile::setPermissions(dir.path(), QFile::permissions(dir.path()) | QFile::ReadOther |
                                              QFile::ExeOther | QFile::ReadGroup | QFile::ExeGroup);
        QDir(dir.path()).mkpath("ro");
        const QString ro = path("ro");
        QVERIFY(QFile::setPermissions(ro, QFile::ReadOwner | QFile::ExeOwner | QFile::ReadOther |
                                              QFile::ExeOther));
        const Run r = cli({"convert", path("jump.h5"), ro + "/s.pvd"}, faults::unprivileged());
        QCOMPARE(r.code, int(jamscope::Failure));
        QVERIFY2(r.err.contains("the folder '" + ro + "' is not writable (Permission denied)"),
                 qPrintable(r.err));
        QVERIFY(
            QDir(ro).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
    }
    void seriesToAFullDisk() {
        // Each frame of the jump preset is about 9 KB: the first one already does not fit.
        QDir(dir.path()).mkpath("full");
        const QString full = path("full");
        for (const QStringList& args :
             {QStringList{"convert", path("jump.h5"), full + "/s.pvd"},
              QStringList{"convert", path("jump.h5"), full + "/s.xyz"},
              QStringList{"convert", path("fmt.xyz"), full + "/s.data"}}) {
            const Run r = cli(args, faults::fileSizeLimit(1024));
            QCOMPARE(r.code, int(jamscope::Failure));
            QVERIFY2(r.err.contains("File too large; nothing written"), qPrintable(r.err));
            QVERIFY(QDir(full)
                        .entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot)
                        .isEmpty());
        }
    }

    void unwritableOutput() {
        const QString out = path("no/such/dir/x.h5");
        const Run r = cli({"generate", "--crystal", "--phi", "0.92", "-o", out});
        QCOMPARE(r.code, 1);
        QVERIFY(!r.err.isEmpty());
        QVERIFY(!QFile::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
