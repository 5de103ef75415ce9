// Hostile input (issue 11, items 15, 16, 20 and the readers of 21): states and files that cannot
// be represented are refused with BadInput before anything is computed or allocated, and what
// can be represented is computed right however large the box or the strain.
#include "Error.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "io/ExtendedXyzFile.hpp"
#include "io/H5mdFile.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include "packing/Interaction.hpp"
#include "protocols/Preset.hpp"
#include <QtTest>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

using namespace jamscope;

namespace {

const std::string kCorpus = JAMSCOPE_FUZZ_CORPUS;

/// Two disks of diameter 1 at (x0, y0) and (x1, y1) in the box Lx x Ly at shear strain gamma.
Packing<double> twoDisks(double Lx, double Ly, double gamma, double x0, double y0, double x1,
                         double y1) {
    Packing<double> p;
    p.box = {Lx, Ly, gamma};
    p.positions = Vector<double>(4);
    p.positions << x0, y0, x1, y1;
    p.delta = Vector<double>::Zero(2);
    p.eta = 0;
    p.meanDiameter = 1;
    p.alpha = 2;
    return p;
}

/// The BadInput message of f, or "" if it threw nothing (any other exception fails the test).
QString badInput(const std::function<void()>& f) {
    try {
        f();
    } catch (const BadInput& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

} // namespace

class TestHostileInput : public QObject {
    Q_OBJECT

    /// The corpus file of the row is refused with a message containing the row's.
    static void refusedFile() {
        QFETCH(QString, file);
        QFETCH(QString, message);
        const std::string path = kCorpus + "/" + file.toStdString();
        const QString why = badInput([&] { readPacking<double>(path); });
        QVERIFY2(why.contains(message), qPrintable(why));
    }

private slots:
    // Item 15: two touching disks in boxes of 1e4 to 1e100. The cell grid had a cell per cutoff
    // width, 1e10 cells for a box of 1e5 (int overflow) and a heap-buffer-overflow at 1e12; it is
    // now bounded by the number of disks, and the pair is found as in a small box.
    void hugeBoxHoldingTwoDisks_data() {
        QTest::addColumn<double>("L");
        for (const double L : {1e4, 1e5, 1e12, 1e100})
            QTest::newRow(qPrintable(QString::number(L))) << L;
    }
    void hugeBoxHoldingTwoDisks() {
        QFETCH(double, L);
        const auto big = twoDisks(L, L, 0, 0.1, 0.1, 0.95, 0.1);
        big.validate();
        const auto small = twoDisks(10, 10, 0, 0.1, 0.1, 0.95, 0.1);
        const auto pairs = findPairs(big, 0.1);
        QCOMPARE(pairs.size(), std::size_t(1));
        QCOMPARE(pairs[0], (PairImage{0, 1, 0, 0}));
        Interaction<double> a, b;
        // U = (1 - r/sigma)^2 / 2 at r = 0.85 (Eq. 1, alpha = 2), the same as in a box of 10.
        QCOMPARE(a.contacts(big).size(), std::size_t(1));
        QVERIFY(std::abs(a.energy(big) - 0.15 * 0.15 / 2) < 1e-15);
        QCOMPARE(a.energy(big), b.energy(small));
    }

    // Item 15: strains whose lattice offsets do not fit an int are refused (a tilt of 2.6e9 made
    // the search hang, one of 2.6e11 gave U = 0 for touching disks), as are disks 1e10 periods
    // from the cell and boxes whose squared edges overflow.
    void unrepresentableStatesAreRefused_data() {
        QTest::addColumn<double>("Lx");
        QTest::addColumn<double>("gamma");
        QTest::addColumn<double>("x0");
        QTest::addColumn<QString>("message");
        QTest::newRow("tilt 2.6e9, Lx = 1") << 1.0 << 2.6e9 << 0.3 << "gamma = 2.6e+09 is beyond";
        QTest::newRow("tilt 2.6e11") << 4.0 << 6.5e10 << 0.3 << "gamma = 6.5e+10 is beyond";
        QTest::newRow("disk 1e10 periods away")
            << 4.0 << 0.0 << 4e10 << "disks 0 and 1 are 1e+10 periods of the cell apart";
        QTest::newRow("box 1e300") << 1e300 << 0.0 << 0.3 << "its squared lengths cannot be";
    }
    void unrepresentableStatesAreRefused() {
        QFETCH(double, Lx);
        QFETCH(double, gamma);
        QFETCH(double, x0);
        QFETCH(QString, message);
        const auto p = twoDisks(Lx, 4, gamma, x0, 0.2, 0.3, 3.5);
        const QString why = badInput([&] { p.validate(); });
        QVERIFY2(why.contains(message), qPrintable(why));
    }

    // Below the limit a large strain is the same lattice as gamma - round(gamma): the same pair
    // (through the image across the top boundary) and the same energy.
    void largeStrainIsTheReducedLattice() {
        const double k = double(1 << 28);
        const auto reduced = twoDisks(4, 4, 0.25, 0.3, 0.2, 1.1, 3.5);
        const auto sheared = twoDisks(4, 4, k + 0.25, 0.3, 0.2, 1.1, 3.5);
        sheared.validate();
        const auto a = findPairs(reduced, 0.1), b = findPairs(sheared, 0.1);
        QCOMPARE(a.size(), std::size_t(1));
        QCOMPARE(b.size(), std::size_t(1));
        QCOMPARE(b[0].n2, a[0].n2);
        QCOMPARE(b[0].n1, a[0].n1 - static_cast<int>(k) * a[0].n2);
        Interaction<double> ia, ib;
        QVERIFY(ia.energy(reduced) > 0);
        QCOMPARE(ib.energy(sheared), ia.energy(reduced));
    }

    // A tilt of 2.6e9 in a box of 4 (gamma = 6.5e8, an integer) is the unsheared lattice: the
    // disks touch across the top boundary as they do at gamma = 0.
    void tiltOf2p6e9() {
        const auto plain = twoDisks(4, 4, 0, 0.3, 0.2, 0.3, 3.5);
        const auto sheared = twoDisks(4, 4, 6.5e8, 0.3, 0.2, 0.3, 3.5);
        sheared.validate();
        Interaction<double> ia, ib;
        // r = 0.7 through the image below: U = 0.3^2 / 2.
        QVERIFY(std::abs(ia.energy(plain) - 0.045) < 1e-15);
        QCOMPARE(ib.energy(sheared), ia.energy(plain));
    }

    // The search itself, given a state validate() refuses, reports it instead of hanging or
    // wrapping the offset around.
    void searchRefusesOffsetsBeyondInt() {
        const auto p = twoDisks(1, 4, 2.6e9, 0.3, 0.2, 0.3, 3.5);
        const QString why = badInput([&] { findPairs(p, 0.1); });
        QVERIFY2(why.contains("cannot be represented"), qPrintable(why));
    }

    // `generate --crystal --phi 1e-300` crashed in the cell grid: its box (4e150) is refused; at
    // phi = 1e-200 (a box of 4e100) the crystal is built and has no contacts.
    void crystalAtTinyPhi() {
        const QString why = badInput([] { hexagonalCrystal<double>({4, 4, 1e-300, 2, 1}); });
        QVERIFY2(why.contains("cannot be represented"), qPrintable(why));
        const auto p = hexagonalCrystal<double>({4, 4, 1e-200, 2, 1});
        QVERIFY(p.box.Lx > 1e100);
        QVERIFY(findPairs(p, 0.1).empty());
        Interaction<double> i;
        QCOMPARE(i.energy(p), 0.0);
    }

    // Item 20: two disks at one position have a force without direction (measure gave pressure
    // null, minimize "position of disk 0 is not finite"): refused, naming both.
    void coincidentDisks_data() {
        QTest::addColumn<double>("x1");
        QTest::addColumn<double>("y1");
        QTest::newRow("same position") << 1.0 << 1.0;
        QTest::newRow("one period apart") << 5.0 << 1.0;
        QTest::newRow("1e-200 apart") << 1.0 << 1.0 + 1e-200;
    }
    void coincidentDisks() {
        QFETCH(double, x1);
        QFETCH(double, y1);
        const QString why = badInput([&] { twoDisks(4, 4, 0, 1, 1, x1, y1).validate(); });
        QVERIFY2(why.contains("disks 0 and 1 are at the same position (1, 1)"), qPrintable(why));
        // Apart by a representable distance, they are a packing.
        twoDisks(4, 4, 0, 1, 1, 1, 1 + 1e-12).validate();
    }

    // Item 16: sizes are checked against the file and kMaxDisks before anything is allocated.
    void declaredSizesBeyondTheFile_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("message");
        QTest::newRow("H5MD, 4e6 disks") << "h5md/claims-4000000-disks.h5"
                                         << "the 0 bytes the file stores for it";
        QTest::newRow("H5MD, 1e9 disks") << "h5md/claims-1000000000-disks.h5"
                                         << "N = 1000000000 disks is more than the 4194304";
        QTest::newRow("H5MD, 2^62 disks") << "h5md/claims-4611686018427387904-disks.h5"
                                          << "more than the 4194304";
        QTest::newRow("H5MD, external /dev/zero") << "h5md/external-dev-zero.h5"
                                                  << "is stored in external files";
        QTest::newRow("trajectory, 1e9 frames") << "trajectory/claims-1000000000-frames.h5"
                                                << "bytes the file stores for it";
        QTest::newRow("trajectory, 1e8 disks") << "trajectory/claims-1e8-disks.h5"
                                               << "disks is more than the 4194304";
        QTest::newRow("trajectory, 4e6 disks") << "trajectory/claims-4e6-disks.h5"
                                               << "bytes the file stores for it";
        QTest::newRow("xyz, N = 1e9") << "xyz/n-1000000000.xyz"
                                      << "has N = 1000000000 but only 18 lines follow";
    }
    void declaredSizesBeyondTheFile() { refusedFile(); }

    void crystalBeyondTheDiskLimit() {
        const QString why = badInput([] { hexagonalCrystal<double>({10000, 10000, 0.9, 2, 1}); });
        QVERIFY2(why.contains("100000000 disks is more than the 4194304"), qPrintable(why));
    }

    // /dev/zero named .xyz (and as a preset) is refused after one line of 1 MiB, not read forever.
    void endlessStreamAsATextFile() {
        QTemporaryDir dir;
        const std::string xyz = dir.filePath("zero.xyz").toStdString();
        std::filesystem::create_symlink("/dev/zero", xyz);
        QString why = badInput([&] { readPacking<double>(xyz); });
        QVERIFY2(why.contains("a line longer than 1048576 characters"), qPrintable(why));
        std::filesystem::create_symlink("/dev/zero", dir.filePath("zero.preset").toStdString());
        why = badInput([&] { loadPreset("zero", dir.path().toStdString()); });
        QVERIFY2(why.contains("line longer than 1048576 characters"), qPrintable(why));
    }

    // Item 21: a seed of -5 became 0; duplicate keys were accepted with the last one winning.
    void negativeSeedAndDuplicateKeys_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("message");
        QTest::newRow("H5MD seed -5") << "h5md/seed-minus-5.h5"
                                      << "'parameters/seed' is -5, expected a non-negative";
        QTest::newRow("H5MD seed -5 (int8)") << "h5md/seed-minus-5-int8.h5"
                                             << "'parameters/seed' is -5, expected a non-negative";
        QTest::newRow("trajectory seed -5") << "trajectory/seed-minus-5.h5"
                                            << "'parameters/seed' is -5, expected a non-negative";
        QTest::newRow("xyz seed twice") << "xyz/duplicate-seed.xyz"
                                        << "the key 'seed' appears twice";
        QTest::newRow("xyz Lattice twice") << "xyz/duplicate-lattice.xyz"
                                           << "the key 'lattice' appears twice";
        QTest::newRow("xyz seed and SEED") << "xyz/duplicate-key-case.xyz"
                                           << "the key 'seed' appears twice";
    }
    void negativeSeedAndDuplicateKeys() { refusedFile(); }

    void duplicatePresetKeys() {
        const std::string folder = kCorpus + "/preset";
        const QString why = badInput([&] { loadPreset("duplicate-step", folder); });
        QVERIFY2(why.contains("'step' is given twice"), qPrintable(why));
        QVERIFY(badInput([&] { loadPreset("seed-point", folder); }).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestHostileInput)
#include "test_hostile_input.moc"
