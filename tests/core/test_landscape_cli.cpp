// jamscope-cli landscape end to end: bad input refused with exit code 2 and no file, --families
// as text and JSON, a column's located changes equal to those of `jamscope-cli strain --protocol
// compress` from the same state, Ctrl-C keeping the finished columns and --resume finishing the
// same file as an uninterrupted run, and the shipped presets.
#include "LandscapeFixtures.hpp"
#include "io/H5mdFile.hpp"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>
#include <csignal>

using namespace jamscope;
using landscapeFixtures::Real;

namespace {

struct Run {
    int code = -1;
    QString out, err;
};

Run cli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(JAMSCOPE_CLI), args);
    if (!p.waitForFinished(300000))
        qFatal("jamscope-cli did not finish");
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

QString axis(const Axis& a) {
    return QString::fromStdString(toString(a));
}

} // namespace

class TestLandscapeCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    QString path(const QString& name) const { return dir.filePath(name); }
    QStringList grid(const QString& out) const {
        const LandscapeSpec s = landscapeFixtures::spec();
        return {"landscape", path("source.h5"),        "--kind", "shear",
                "--strain",  axis(s.strainAxis),       "--phi",  axis(s.phiAxis),
                "--below",   QString::number(s.below), "-o",     out};
    }

private slots:
    void initTestCase() {
        writeH5md(path("source.h5").toStdString(), landscapeFixtures::source());
        const Run r = cli(grid(path("grid.h5")));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("13 x 33 cells"));
    }

    // The CLI computes what the library computes: the same file as the fixture's landscape.
    void cliFileEqualsLibraryFile() {
        const std::string lib = path("library.h5").toStdString();
        writeLandscape(lib, landscapeFixtures::landscape(), landscapeFixtures::analysis());
        QVERIFY(landscapeFixtures::bytes(lib) ==
                landscapeFixtures::bytes(path("grid.h5").toStdString()));
    }

    void badInputIsRefused_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString src = path("source.h5"), out = path("bad.h5");
        QTest::newRow("nothing") << QStringList{"landscape", "-o", out} << "input packing";
        QTest::newRow("no output") << QStringList{"landscape", src, "--kind", "shear"} << "-o";
        QTest::newRow("no axes") << QStringList{"landscape", src, "--kind", "shear", "-o", out}
                                 << "--strain";
        QTest::newRow("bad kind") << QStringList{"landscape", src,
                                                 "--kind",    "compress",
                                                 "--strain",  "0:0.01:1e-3",
                                                 "--phi",     "0.8:0.81:1e-3",
                                                 "-o",        out}
                                  << "shear or poly";
        QTest::newRow("bad axis") << QStringList{"landscape", src,      "--kind", "shear",
                                                 "--strain",  "0:0.01", "--phi",  "0.8:0.81:1e-3",
                                                 "-o",        out}
                                  << "A:B:D";
        QTest::newRow("backwards axis")
            << QStringList{"landscape",   src,     "--kind",        "shear", "--strain",
                           "0:0.01:1e-3", "--phi", "0.81:0.8:1e-3", "-o",    out}
            << "must not be below";
        QTest::newRow("below above phi")
            << QStringList{"landscape", src,           "--kind", "shear",
                           "--strain",  "0:0.01:1e-3", "--phi",  "0.8:0.81:1e-3",
                           "--below",   "0.805",       "-o",     out}
            << "--below";
        QTest::newRow("not hdf5 output")
            << QStringList{"landscape",   src,     "--kind",        "shear", "--strain",
                           "0:0.01:1e-3", "--phi", "0.8:0.81:1e-3", "-o",    path("bad.xyz")}
            << "HDF5";
        QTest::newRow("no input") << QStringList{"landscape", path("none.h5"), "--kind",
                                                 "shear",     "--strain",      "0:0.01:1e-3",
                                                 "--phi",     "0.8:0.81:1e-3", "-o",
                                                 out}
                                  << "no such file";
        QTest::newRow("threads") << QStringList{"landscape", src,
                                                "--kind",    "shear",
                                                "--strain",  "0:0.01:1e-3",
                                                "--phi",     "0.8:0.81:1e-3",
                                                "--threads", "0",
                                                "-o",        out}
                                 << "--threads";
        QTest::newRow("resume nothing")
            << QStringList{"landscape", "--resume", "-o", path("none.h5")} << "nothing to resume";
        QTest::newRow("unknown preset")
            << QStringList{"landscape", "--preset", "nope", "-o", out} << "available";
        QTest::newRow("families of a packing")
            << QStringList{"landscape", "--families", src} << "landscape";
        QTest::newRow("unknown option")
            << QStringList{"landscape", "--families", src, "--colour", "red"} << "unknown option";
    }
    void badInputIsRefused() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QFile::exists(path("bad.h5")) && !QFile::exists(path("bad.xyz")));
    }

    // The output is checked before any work: a missing folder fails at once (no progress line,
    // exit 1), and -o naming the input packing is refused (exit 2) with the input untouched.
    // Before, the first ran every column and then failed, the second replaced the packing.
    void outputIsCheckedBeforeWork() {
        const QString missing = path("no/such/folder/out.h5");
        const Run r = cli(grid(missing));
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("does not exist") && !r.err.contains("columns"), qPrintable(r.err));
        const std::string before = landscapeFixtures::bytes(path("source.h5").toStdString());
        const Run self = cli(grid(path("source.h5")));
        QCOMPARE(self.code, 2);
        QVERIFY2(self.err.contains("input packing"), qPrintable(self.err));
        QVERIFY(landscapeFixtures::bytes(path("source.h5").toStdString()) == before);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Hidden | QDir::Files).filter(".tmp").size(), 0);
    }

    // --resume with options that differ from the file's is refused, and the file is untouched.
    void resumeWithOtherOptionsIsRefused() {
        const std::string before = landscapeFixtures::bytes(path("grid.h5").toStdString());
        QStringList args = grid(path("grid.h5"));
        args[args.indexOf("--phi") + 1] = "0.812:0.830:5e-4";
        args << "--resume";
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("differ"), qPrintable(r.err));
        QVERIFY(landscapeFixtures::bytes(path("grid.h5").toStdString()) == before);
        // The same options (or none) resume a complete file: nothing to compute, same file.
        const Run again = cli({"landscape", "--resume", "-o", path("grid.h5")});
        QVERIFY2(again.code == 0, qPrintable(again.err));
        QVERIFY(landscapeFixtures::bytes(path("grid.h5").toStdString()) == before);
    }

    // --families prints every family with its network and neighbours; --json the same as one
    // object, which agrees with the file.
    void familiesAreReported() {
        const LandscapeFileContents<Real> f = readLandscape<Real>(path("grid.h5").toStdString());
        const Run text = cli({"landscape", "--families", path("grid.h5")});
        QCOMPARE(text.code, 0);
        QCOMPARE(text.out.count(
                     QRegularExpression("^family \\d+:", QRegularExpression::MultilineOption)),
                 int(f.analysis.families.size()));
        QVERIFY(text.out.contains("neighbours:") && text.out.contains("lines:") &&
                text.out.contains("merges"));
        const Run json = cli({"landscape", "--families", path("grid.h5"), "--json"});
        QCOMPARE(json.code, 0);
        QJsonParseError error;
        const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8(), &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        QCOMPARE(o.value("protocol").toString(), QString("shear"));
        QCOMPARE(o.value("columns").toInt(), 13);
        QCOMPARE(o.value("rows").toInt(), 33);
        const QJsonArray families = o.value("families").toArray();
        QCOMPARE(families.size(), int(f.analysis.families.size()));
        for (int k = 0; k < families.size(); ++k) {
            const QJsonObject fam = families[k].toObject();
            const Family& ref = f.analysis.families[k];
            QCOMPARE(fam.value("identity").toString().toStdString(),
                     networkIdentity(f.analysis.networks[ref.network]));
            QCOMPARE(fam.value("cells").toInt(), ref.cells);
            QCOMPARE(fam.value("excess").toInt(), ref.excess());
            const QJsonArray neighbors = fam.value("neighbors").toArray();
            QCOMPARE(neighbors.size(), int(ref.neighbors.size()));
            for (int n = 0; n < neighbors.size(); ++n) {
                const QJsonObject nb = neighbors[n].toObject();
                const FamilyNeighbor& r = ref.neighbors[n];
                if (r.family == kUnjammed)
                    QCOMPARE(nb.value("family").toString(), QString("unjammed"));
                else
                    QCOMPARE(nb.value("family").toInt(), r.family);
                QCOMPARE(nb.value("point_edges").toInt(), r.pointEdges);
                QCOMPARE(nb.value("jump_edges").toInt(), r.jumpEdges);
                const QString type =
                    r.jumpEdges == 0 ? "point" : (r.pointEdges == 0 ? "jump" : "point and jump");
                QCOMPARE(nb.value("type").toString(), type);
            }
        }
        QCOMPARE(o.value("lines").toArray().size(), int(f.analysis.lines.size()));
        QCOMPARE(o.value("merges").toArray().size(), int(f.analysis.merges.size()));
    }

    // A column's located changes are those of `jamscope-cli strain --protocol compress` run from
    // the column's start with the same step: same types, same contacts, same phi to the bracket.
    void columnEventsAgreeWithStrainCommand() {
        const Landscape<Real>& ls = landscapeFixtures::landscape();
        int compared = 0;
        for (int j : {2, 9}) {
            const QString start = path(QString("start%1.h5").arg(j));
            writeH5md(start.toStdString(), ls.starts[j]);
            const QString events = path(QString("events%1.json").arg(j));
            const Run r = cli({"strain", start, "--protocol", "compress", "--ensemble", "phi",
                               "--to", QString::number(ls.spec.phiAxis.last(), 'g', 17), "--step",
                               QString::number(ls.spec.phiAxis.step, 'g', 17), "-o",
                               path("traj.h5"), "--events", events});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QFile file(events);
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QJsonArray list = QJsonDocument::fromJson(file.readAll()).array();
            const auto& column = ls.columns[j].events;
            QCOMPARE(list.size(), int(column.size()));
            for (int e = 0; e < list.size(); ++e) {
                const QJsonObject o = list[e].toObject();
                const ContactChange& c = column[e].change;
                QCOMPARE(o.value("type").toString().toStdString(), toString(c.type));
                QVERIFY(std::abs(o.value("strain").toDouble() - c.strain) <= 2 * ls.spec.refine);
                QCOMPARE(o.value("added").toArray().size(), int(c.added.size()));
                QCOMPARE(o.value("removed").toArray().size(), int(c.removed.size()));
                const QJsonArray added = o.value("added").toArray();
                for (int a = 0; a < added.size(); ++a) {
                    QCOMPARE(added[a].toArray()[0].toInt(), c.added[a].i);
                    QCOMPARE(added[a].toArray()[1].toInt(), c.added[a].j);
                }
                ++compared;
            }
        }
        QVERIFY(compared >= 4);
    }

    // Ctrl-C keeps the finished columns in a valid file (exit 130); --resume completes it into
    // the file an uninterrupted run writes.
    void interruptKeepsColumnsAndResumeCompletes() {
        QStringList args = grid(path("stopped.h5"));
        args[args.indexOf("--strain") + 1] = "0.004:0.034:5e-4";
        args << "--threads"
             << "1";
        QProcess p;
        p.start(QStringLiteral(JAMSCOPE_CLI), args);
        QVERIFY(p.waitForStarted());
        QString err;
        for (int k = 0; k < 600 && !err.contains(" columns, "); ++k) {
            p.waitForReadyRead(100);
            err += QString::fromUtf8(p.readAllStandardError());
        }
        QVERIFY2(err.contains(" columns, "), qPrintable(err));
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(120000));
        err += QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 130);
        QVERIFY2(err.contains("--resume"), qPrintable(err));
        const Landscape<Real> part =
            readLandscape<Real>(path("stopped.h5").toStdString()).landscape;
        QVERIFY(part.finishedColumns() >= 1 && !part.complete());
        const Run resumed = cli({"landscape", "--resume", "-o", path("stopped.h5")});
        QVERIFY2(resumed.code == 0, qPrintable(resumed.err));
        args[args.indexOf("-o") + 1] = path("straight.h5");
        args[args.indexOf("--threads") + 1] = "2";
        const Run straight = cli(args);
        QVERIFY2(straight.code == 0, qPrintable(straight.err));
        QVERIFY(landscapeFixtures::bytes(path("stopped.h5").toStdString()) ==
                landscapeFixtures::bytes(path("straight.h5").toStdString()));
    }
};

QTEST_APPLESS_MAIN(TestLandscapeCli)
#include "test_landscape_cli.moc"
