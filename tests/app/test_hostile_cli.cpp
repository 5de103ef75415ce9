// Hostile input end to end (issue 11, items 15, 16, 20 and 21's readers): jamscope-cli refuses
// what it cannot represent with exit 2 and one clear line, and computes what it can.
#include "ExitCodes.hpp"
#include "ProcessRun.hpp"
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

namespace {

ProcessRun cli(const QStringList& args) {
    return runProgram(QStringLiteral(JAMSCOPE_CLI), args);
}

const QByteArray kTwoDisks = "2\nLattice=\"%1 0 0 0 %1 0 0 0 1\" "
                             "Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T T F\"\n"
                             "X 1 1 0 0.5\nX %2 1 0 0.5\n";

} // namespace

class TestHostileCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    QString path(const QString& name) const { return dir.filePath(name); }

    /// Two disks of diameter 1 at (1, 1) and (x1, 1) in a square box of side L, as extended XYZ.
    QString twoDisks(const QString& name, const QString& L, const QString& x1) {
        QFile f(path(name));
        if (!f.open(QIODevice::WriteOnly))
            return {};
        f.write(QString::fromLatin1(kTwoDisks).arg(L, x1).toLatin1());
        return f.fileName();
    }

    // One line of stderr, not counting the AddressSanitizer's notes that an absurd allocation
    // returned null (HDF5 asks for such sizes on some corrupt files and handles the failure; the
    // sanitizer build runs with allocator_may_return_null).
    static void refused(const ProcessRun& r, const QString& message) {
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QStringList lines = r.err.split('\n', Qt::SkipEmptyParts);
        lines.removeIf([](const QString& l) {
            return l.startsWith("==") && l.contains("WARNING: AddressSanitizer failed to allocate");
        });
        QCOMPARE(lines.size(), 1);
        QVERIFY(r.err.endsWith('\n'));
    }

private slots:
    void initTestCase() { QVERIFY(dir.isValid()); }

    // Item 20: measure exited 0 with pressure null, minimize said "position of disk 0 is not
    // finite" for finite input.
    void coincidentDisks() {
        const QString in = twoDisks("same.xyz", "4", "1");
        const QString why = "disks 0 and 1 are at the same position (1, 1), up to a period: the "
                            "force between them has no direction";
        refused(cli({"measure", in}), why);
        refused(cli({"minimize", in, "-o", path("min.xyz")}), why);
        QVERIFY(!QFile::exists(path("min.xyz")));
    }

    // Item 15: a box of 1e12 holding two touching disks crashed measure (heap-buffer-overflow).
    void hugeBox() {
        const ProcessRun r = cli({"measure", twoDisks("huge.xyz", "1e12", "1.85"), "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject m = QJsonDocument::fromJson(r.out.toUtf8()).object();
        // U = (1 - r/sigma)^2 / 2 at r = 0.85 (Eq. 1); both disks are rattlers (one contact each).
        QVERIFY(std::abs(m["energy"].toDouble() - 0.15 * 0.15 / 2) < 1e-15);
        QCOMPARE(m["rattlers"].toInt(), 2);
    }

    // Items 15 and 16: the crystal at phi = 1e-300 crashed; nx = ny = 10000 took 8.6 GB and more
    // than a minute before failing.
    void crystalsThatCannotBeBuilt() {
        refused(cli({"generate", "--crystal", "--nx", "4", "--ny", "4", "--phi", "1e-300", "-o",
                     path("c.h5")}),
                "its squared lengths cannot be represented");
        refused(cli({"generate", "--crystal", "--nx", "10000", "--ny", "10000", "--phi", "0.9",
                     "-o", path("c.h5")}),
                "100000000 disks is more than the 4194304 Jamscope handles");
        QVERIFY(!QFile::exists(path("c.h5")));
    }

    // Item 21: a file whose object headers are corrupt (found by fuzzing: a bit flipped in a
    // packing) is refused, and HDF5 printed "infinite loop closing library" and a line of
    // interface codes at exit after the message.
    void corruptHdf5() {
        for (int k = 1; k <= 4; ++k) {
            const QString file = QStringLiteral(JAMSCOPE_FUZZ_CORPUS) +
                                 "/h5md/found-corrupt-object-header-" + QString::number(k) + ".h5";
            QVERIFY(QFile::exists(file));
            refused(cli({"measure", file}), "unreadable HDF5 content: cannot inspect '");
        }
    }

    // Item 16: /dev/zero read as extended XYZ was read to the end of memory.
    void endlessStream() {
        QVERIFY(QFile::link("/dev/zero", path("zero.xyz")));
        refused(cli({"measure", path("zero.xyz")}), "a line longer than 1048576 characters");
    }
};

QTEST_GUILESS_MAIN(TestHostileCli)
#include "test_hostile_cli.moc"
