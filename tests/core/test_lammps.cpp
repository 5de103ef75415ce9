// LAMMPS data and dump files (io/LammpsDataFile.hpp, io/LammpsDumpFile.hpp): the export read by
// LAMMPS itself (the Debian `lmp`, which CI installs: the test fails without it), the export ->
// import round trip bit for bit, files in the documented formats as LAMMPS and others write them,
// and every malformed file refused with its line.
#include "FileChecks.hpp"
#include "ProtocolFixtures.hpp"
#include "io/LammpsDataFile.hpp"
#include "io/LammpsDumpFile.hpp"
#include "io/PackingFile.hpp"
#include "packing/ContactNetwork.hpp"
#include "packing/Interaction.hpp"
#include "packing/Strain.hpp"

#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <random>
#include <set>
#include <sstream>
#include <tuple>

using namespace jamscope;

namespace {

using fixtures::Real;

/// The 16-disk jammed packing sheared affinely to gamma = 0.01, irregular parameters whose every
/// digit matters, and disks moved by whole periods out of the cell (LAMMPS wraps them back).
template <class R>
Packing<R> fixture() {
    Packing<R> p = convertPacking<R>(fixtures::jammed(1e-3));
    applyAffineStrain(p, Strain::Shear, R(0.01));
    p.alpha = R(7) / R(3);
    p.seed = 0xF00DFACECAFEBEEFull;
    p.positions[0] += 2 * p.box.Lx;
    p.positions[7] -= p.box.Ly;
    p.positions[6] -= p.box.gamma * p.box.Lx;
    p.validate();
    return p;
}

/// The two values agree up to a whole lattice vector of the box.
template <class R>
bool sameModuloLattice(const Box<R>& box, R x, R y, R u, R v, R tol) {
    const Vec2<R> s = box.fractional({x - u, y - v});
    return std::abs(s.x() - std::round(s.x())) < tol && std::abs(s.y() - std::round(s.y())) < tol;
}

std::vector<std::vector<double>> numbersAfter(const std::string& text, const std::string& item) {
    std::istringstream in(text);
    std::vector<std::vector<double>> rows;
    bool inside = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("ITEM:", 0) == 0) {
            inside = line.rfind(item, 0) == 0;
            continue;
        }
        if (!inside)
            continue;
        std::istringstream words(line);
        std::vector<double> row;
        for (double v; words >> v;)
            row.push_back(v);
        rows.push_back(row);
    }
    return rows;
}

const char* const kInput = R"(units lj
dimension 2
boundary p p p
atom_style hybrid sphere bond
read_data p.data
pair_style zero 1.0
pair_coeff * *
bond_style zero
bond_coeff *
compute d all bond/local dist
compute a all property/local batom1 batom2
dump b all local 1 bonds.txt c_a[1] c_a[2] c_d
dump_modify b format float %.17g
dump x all custom 1 atoms.dump id type x y z diameter
dump_modify x format float %.17g sort id
run 0
write_data written.data
)";

} // namespace

class TestLammps : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string file(const char* name) const { return dir_.filePath(name).toStdString(); }

    /// The data row's text, written to name, is refused by read with the row's words, and by
    /// the fuzz entry point tryRead.
    template <class Read, class TryRead>
    void expectRefused(const char* name, Read read, TryRead tryRead) {
        QFETCH(QString, text);
        QFETCH(QStringList, words);
        checks::writeText(file(name), text.toStdString());
        const QString msg = checks::messageOf<BadInput>([&] { read(file(name)); });
        QVERIFY2(!msg.startsWith('<') && msg.contains(name), qPrintable(msg));
        for (const QString& w : words)
            QVERIFY2(msg.contains(w), qPrintable(QString("'%1' not in: %2").arg(w, msg)));
        QVERIFY(!tryRead(text.toStdString()));
    }

private slots:
    // Export -> import: identical, bit for bit, in both precisions.
    void dataRoundTrip() {
        const Packing<Real> p = fixture<Real>();
        writeLammpsData(file("l.data"), p);
        COMPARE_PACKINGS(readLammpsData<Real>(file("l.data")), p);
        COMPARE_PACKINGS(readPacking<Real>(file("l.data")), p);
        QVERIFY(packingFilePrecision(file("l.data")) == Precision::LongDouble);
        const Packing<double> d = fixture<double>();
        writePacking(file("d.lmp"), d);
        COMPARE_PACKINGS(readPacking<double>(file("d.lmp")), d);
        // Read in the other precision: rounded once, as H5MD files are.
        COMPARE_PACKINGS(readLammpsData<double>(file("l.data")), convertPacking<double>(p));
    }

    // The layout the documentation gives: header, hybrid sphere bond atoms, contacts as bonds.
    void dataLayout() {
        const Packing<double> p = fixture<double>();
        const std::string text = lammpsDataText(p);
        const ContactNetwork<double> network(p.size(),
                                             contactsAmong(p, findPairs(p, 0.05 * p.meanDiameter)));
        for (const std::string& line :
             {std::string("16 atoms\n"), std::string("1 atom types\n"),
              std::to_string(network.contacts().size()) + " bonds\n", std::string("2 bond types\n"),
              std::string("-0.5 0.5 zlo zhi\n"), std::string("\nAtoms # hybrid sphere bond\n\n"),
              std::string("\nBonds\n\n"), std::string("# jamscope eta=")})
            QVERIFY2(text.find(line) != std::string::npos, line.c_str());
        QVERIFY(text.find(checks::text(p.box.gamma * p.box.Lx).toStdString() + " 0 0 xy xz yz\n") !=
                std::string::npos);
        // Every line within LAMMPS's 254 characters.
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            QVERIFY2(line.size() < 254, line.c_str());
    }

    // LAMMPS itself reads the export: the atom and bond counts, positions (wrapped by LAMMPS,
    // the same modulo the cell), diameters, the tilt, and every bond at the contact's distance.
    // Its own write_data and dump files of the packing read back here.
    void lammpsReadsTheExport() {
        const QString lmp = QStandardPaths::findExecutable("lmp");
        QVERIFY2(!lmp.isEmpty(), "LAMMPS's lmp is not on PATH (Debian package lammps)");
        const Packing<double> p = fixture<double>();
        writeLammpsData(file("p.data"), p);
        checks::writeText(file("in.test"), kInput);
        QProcess run;
        run.setWorkingDirectory(dir_.path());
        run.start(lmp, {"-in", "in.test", "-log", "none", "-nocite"});
        QVERIFY(run.waitForFinished(120000));
        const QString out =
            QString::fromUtf8(run.readAllStandardOutput() + run.readAllStandardError());
        QVERIFY2(run.exitCode() == 0 && !out.contains("ERROR"), qPrintable(out));
        const ContactNetwork<double> network(p.size(),
                                             contactsAmong(p, findPairs(p, 0.05 * p.meanDiameter)));
        QVERIFY2(out.contains("  16 atoms"), qPrintable(out));
        QVERIFY2(out.contains(QString("  %1 bonds").arg(network.contacts().size())),
                 qPrintable(out));

        const std::string atoms = checks::readText(file("atoms.dump"));
        const auto rows = numbersAfter(atoms, "ITEM: ATOMS");
        QCOMPARE(rows.size(), std::size_t(16));
        for (int i = 0; i < 16; ++i) {
            QCOMPARE(int(rows[i][0]), i + 1);
            QVERIFY(sameModuloLattice(p.box, rows[i][2], rows[i][3], p.positions[2 * i],
                                      p.positions[2 * i + 1], 1e-13));
            QCOMPARE(rows[i][4], 0.0);
            QCOMPARE(rows[i][5], p.diameter(i));
        }
        const auto bounds = numbersAfter(atoms, "ITEM: BOX BOUNDS xy xz yz pp pp pp");
        QCOMPARE(bounds[0][2], p.box.gamma * p.box.Lx);
        // Bonds at the contacts' distances (LAMMPS takes the nearest image; these are).
        const auto bonds = numbersAfter(checks::readText(file("bonds.txt")), "ITEM: ENTRIES");
        QCOMPARE(bonds.size(), network.contacts().size());
        std::multiset<std::tuple<int, int, long long>> expected, found;
        for (const auto& c : network.contacts())
            expected.insert({std::min(c.pair.i, c.pair.j) + 1, std::max(c.pair.i, c.pair.j) + 1,
                             std::llround(c.r * 1e12)});
        for (const auto& b : bonds)
            found.insert(
                {int(std::min(b[0], b[1])), int(std::max(b[0], b[1])), std::llround(b[2] * 1e12)});
        QVERIFY(found == expected);

        // LAMMPS's own files: its dump, and its write_data (which names the style "hybrid" only).
        const Packing<double> dumped = readLammpsDump<double>(file("atoms.dump"));
        const Packing<double> written = [&] {
            LammpsOptions o;
            o.atomStyle = "hybrid sphere bond";
            return readLammpsData<double>(file("written.data"), o);
        }();
        EXPECT_THROW_WITH(BadInput, readLammpsData<double>(file("written.data")), "written.data",
                          "hybrid", "sub-styles");
        for (const Packing<double>* q : {&dumped, &written}) {
            QCOMPARE(q->size(), 16);
            QCOMPARE(q->box.Lx, p.box.Lx);
            QCOMPARE(q->box.Ly, p.box.Ly);
            QVERIFY(std::abs(q->box.gamma - p.box.gamma) < 1e-15);
            for (int i = 0; i < 16; ++i) {
                QVERIFY(std::abs(q->diameter(i) - p.diameter(i)) < 1e-15);
                QVERIFY(sameModuloLattice(p.box, q->positions[2 * i], q->positions[2 * i + 1],
                                          p.positions[2 * i], p.positions[2 * i + 1], 1e-13));
            }
        }
    }

    // ---- files of the documented formats, written by hand --------------------------------------

    // atom_style sphere with image flags and a tilt, atoms out of order.
    void handWrittenSphereData() {
        checks::writeText(file("s.data"), R"(LAMMPS data file from somewhere else

3 atoms
1 atom types
0.5 4.5 xlo xhi
-1 2 ylo yhi
-0.5 0.5 zlo zhi
0.8 0 0 xy xz yz

Masses

1 1.0

Atoms # sphere

2 1 1.2 2.0 1.5 0.5 0 1 0 0
1 1 1.0 2.0 0.5 0.5 0.0
3 1 0.8 1.0 1.0 0.0 0 -1 1 0

Velocities

1 0 0 0
2 0 0 0
3 0 0 0
)");
        const Packing<double> p = readLammpsData<double>(file("s.data"));
        QCOMPARE(p.size(), 3);
        QCOMPARE(p.box.Lx, 4.0);
        QCOMPARE(p.box.Ly, 3.0);
        QCOMPARE(p.box.gamma, 0.2);
        // By ID; images unwrapped: atom 2 by a1 = (4, 0), atom 3 by -a1 + a2 = (-3.2, 3).
        const double expected[3][3] = {{0.5, 0.5, 1.0}, {5.5, 0.5, 1.2}, {-2.2, 3.0, 0.8}};
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(p.positions[2 * i], expected[i][0]);
            QCOMPARE(p.positions[2 * i + 1], expected[i][1]);
            QVERIFY(std::abs(p.diameter(i) - expected[i][2]) < 1e-15);
        }
        QCOMPARE(p.eta, 1.0); // the file's sizes kept as they are, around their mean
        QCOMPARE(p.meanDiameter, 1.0);
        QCOMPARE(p.alpha, 2.0);
    }

    // atom_style atomic sizes come by type; a type without a size is named.
    void handWrittenAtomicDataWithTypeSizes() {
        checks::writeText(file("a.data"), R"(two types, no comment on Atoms

4 atoms
2 atom types
0 4 xlo xhi
0 4 ylo yhi

Atoms

1 1 0.5 0.5 0
2 2 2.5 0.5 0
3 1 0.5 2.5 0
4 2 2.5 2.5 0
)");
        LammpsOptions o;
        o.typeDiameters = parseTypeDiameters("1:1.0,2:1.4");
        const Packing<double> p = readLammpsData<double>(file("a.data"), o);
        QCOMPARE(p.box.gamma, 0.0);
        for (int i = 0; i < 4; ++i)
            QVERIFY(std::abs(p.diameter(i) - (i % 2 ? 1.4 : 1.0)) < 1e-15);
        EXPECT_THROW_WITH(BadInput, readLammpsData<double>(file("a.data")), "a.data", "no sizes",
                          "--type-diameter");
        o.typeDiameters = parseTypeDiameters("1:1.0");
        EXPECT_THROW_WITH(BadInput, readLammpsData<double>(file("a.data"), o), "line 11",
                          "atom type 2", "--type-diameter 2:D");
        EXPECT_THROW_WITH(BadInput, parseTypeDiameters("1:1.0,x:2"), "'x:2'", "TYPE:DIAMETER");
        EXPECT_THROW_WITH(BadInput, parseTypeDiameters("1:1.0,1:2"), "type 1 twice");
        EXPECT_THROW_WITH(BadInput, parseTypeDiameters("1:-1"), "diameter > 0");
    }

    // Other styles: full (molecule and charge before x), hybrid in either order.
    void otherAtomStyles() {
        const char* const header = "styles\n\n2 atoms\n1 atom types\n0 3 xlo xhi\n0 3 ylo yhi\n\n";
        checks::writeText(file("f.data"),
                          std::string(header) +
                              "Atoms # full\n\n1 7 1 -0.5 1 1 0\n2 7 1 0.5 2 2 0\n");
        LammpsOptions o;
        o.typeDiameters = {{1, 1.0}};
        QCOMPARE(readLammpsData<double>(file("f.data"), o).positions[2], 2.0);
        checks::writeText(
            file("h.data"),
            std::string(header) +
                "Atoms # hybrid bond sphere\n\n1 1 1 1 0 5 0.9 1\n2 1 2 2 0 5 1.1 1\n");
        const Packing<double> h = readLammpsData<double>(file("h.data"));
        QVERIFY(std::abs(h.diameter(0) - 0.9) < 1e-15 && std::abs(h.diameter(1) - 1.1) < 1e-15);
        checks::writeText(file("u.data"),
                          std::string(header) +
                              "Atoms # ellipsoid\n\n1 1 1 1 1 0 0\n2 1 1 1 2 2 0\n");
        EXPECT_THROW_WITH(BadInput, readLammpsData<double>(file("u.data"), o), "line 8",
                          "unsupported atom style 'ellipsoid'", "sphere");
    }

    void handWrittenDump() {
        // Two snapshots; the second tilted (xy < 0), radius column, scaled coordinates; the
        // first orthogonal with wrapped x y and image flags.
        checks::writeText(file("t.dump"), R"(ITEM: TIMESTEP
0
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS pp pp pp
0 4 
0 2
-0.5 0.5
ITEM: ATOMS id type x y z ix iy radius
2 1 1.0 1.5 0 1 0 0.6
1 1 3.0 0.5 0 0 -1 0.5
ITEM: TIMESTEP
100
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS xy xz yz pp pp pp
-1 4 -1
0 2 0
-0.5 0.5 0
ITEM: ATOMS id xs ys zs diameter
1 0.25 0.5 0.5 1.0
2 0.75 0.5 0.5 1.2
)");
        QCOMPARE(lammpsDumpFrameCount(file("t.dump")), std::size_t(2));
        const Packing<double> first = readLammpsDump<double>(file("t.dump"), 0);
        QCOMPARE(first.box.Lx, 4.0);
        QCOMPARE(first.box.gamma, 0.0);
        QCOMPARE(first.positions[0], 3.0); // atom 1: y unwrapped by -Ly
        QCOMPARE(first.positions[1], -1.5);
        QCOMPARE(first.positions[2], 5.0); // atom 2: x by +Lx
        QVERIFY(std::abs(first.diameter(0) - 1.0) < 1e-15);
        QVERIFY(std::abs(first.diameter(1) - 1.2) < 1e-15);
        // The last by default: xlo = -1 - min(0, xy) = 0, xhi = 4 - max(0, xy) = 4.
        const Packing<double> last = readLammpsDump<double>(file("t.dump"));
        QCOMPARE(last.box.Lx, 4.0);
        QCOMPARE(last.box.Ly, 2.0);
        QCOMPARE(last.box.gamma, -0.25);
        QCOMPARE(last.positions[0], 0.25 * 4 + 0.5 * -1); // xlo + xs Lx + ys xy
        QCOMPARE(last.positions[1], 1.0);
        PackingReadOptions o;
        o.frame = -2;
        COMPARE_PACKINGS(readPacking<double>(file("t.dump"), o), first);
        EXPECT_THROW_WITH(BadInput, readLammpsDump<double>(file("t.dump"), 2), "no frame 2",
                          "2 frames");
    }

    void dumpWithTypeSizes() {
        checks::writeText(file("a.lammpstrj"), "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\n"
                                               "ITEM: BOX BOUNDS pp pp ff\n0 3\n0 3\n-1 1\n"
                                               "ITEM: ATOMS id type xu yu zu\n1 1 0.5 0.5 0\n"
                                               "2 2 2 2 0\n");
        PackingReadOptions o;
        o.lammps.typeDiameters = {{1, 1.0}, {2, 1.4}};
        const Packing<double> p = readPacking<double>(file("a.lammpstrj"), o);
        QVERIFY(std::abs(p.diameter(1) - 1.4) < 1e-15);
        QCOMPARE(p.positions[3], 2.0);
    }

    // ---- malformed files: the line and the problem ---------------------------------------------

    void malformedData_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QStringList>("words");
        const QString head = "t\n\n2 atoms\n1 atom types\n0 3 xlo xhi\n0 3 ylo yhi\n\n";
        const QString atoms = "Atoms # sphere\n\n1 1 1 1 1 1 0\n2 1 1 1 2 2 0\n";
        QTest::newRow("no box") << "t\n\n2 atoms\n\nAtoms # sphere\n\n1 1 1 1 1 1 0\n"
                                << QStringList{"line 5", "xlo xhi"};
        QTest::newRow("bad count") << "t\n\ntwo atoms\n" << QStringList{"line 3"};
        QTest::newRow("bad bound") << "t\n\n2 atoms\n0 x3 xlo xhi\n" << QStringList{"line 4", "x3"};
        QTest::newRow("bad number") << head + "Atoms # sphere\n\n1 1 1 1 1 1 0\n2 1 1 1 2e 2 0\n"
                                    << QStringList{"line 11", "'2e'", "x"};
        QTest::newRow("columns") << head + "Atoms # sphere\n\n1 1 1 1 1 1 0\n2 1 1 1 2 2\n"
                                 << QStringList{"line 11", "6 columns", "7"};
        QTest::newRow("no style") << head + "Atoms\n\n1 1 1 1 1 1 0\n2 1 1 1 2 2 0\n"
                                  << QStringList{"line 10", "does not name its atom style"};
        QTest::newRow("truncated") << head + "Atoms # sphere\n\n1 1 1 1 1 1 0\n"
                                   << QStringList{"line 11", "end of file", "Atoms", "2 lines"};
        QTest::newRow("absurd N") << "t\n\n100000000000 atoms\n1 atom types\n0 3 xlo xhi\n0 3 "
                                     "ylo yhi\n\nAtoms # sphere\n\n1 1 1 1 1 1 0\n"
                                  << QStringList{"too large"};
        QTest::newRow("many atoms, few lines")
            << "t\n\n1000000000 atoms\n1 atom types\n0 3 xlo xhi\n0 3 ylo yhi\n\n" + atoms
            << QStringList{"end of file", "1000000000 lines"};
        QTest::newRow("3D") << head + "Atoms # sphere\n\n1 1 1 1 1 1 0\n2 1 1 1 2 2 0.5\n"
                            << QStringList{"line 11", "z = 0.5", "2D"};
        QTest::newRow("tilt in z") << head.left(head.size() - 1) + "0 0.1 0 xy xz yz\n\n" + atoms
                                   << QStringList{"xz or yz"};
        QTest::newRow("duplicate id")
            << head + "Atoms # sphere\n\n1 1 1 1 1 1 0\n1 1 1 1 2 2 0\n"
            << QStringList{"line 11", "atom ID 1 appears twice", "line 10"};
        QTest::newRow("unknown section") << head + "Atoms # sphere\n\n1 1 1 1 1 1 0\n2 1 1 1 2 2 "
                                                   "0\n\nWidgets\n\n1\n"
                                         << QStringList{"line 13", "unknown section 'Widgets'"};
        QTest::newRow("no atoms section") << head + "Masses\n\n1 1\n"
                                          << QStringList{"no Atoms section"};
        QTest::newRow("general triclinic") << "t\n\n2 atoms\n1 0 0 avec\n"
                                           << QStringList{"line 4", "general triclinic"};
        QTest::newRow("overlapping disks")
            << head + "Atoms # sphere\n\n1 1 1 1 1 1 0\n2 1 5 1 1 1 0\n"
            << QStringList{"image"};
        QTest::newRow("forged jamscope keys")
            << "t\n# jamscope alpha=2\n\n2 atoms\n1 atom types\n0 3 xlo xhi\n0 3 ylo yhi\n\n" +
                   atoms
            << QStringList{"lack 'eta'"};
        QTest::newRow("a binary file")
            << QString::fromLatin1(QByteArray("\x7f"
                                              "ELF\x01\x02\x03\n\x00\x01garbage\n",
                                              18))
            << QStringList{"line 2"};
    }
    void malformedData() {
        expectRefused(
            "bad.data", [&](const std::string& f) { readLammpsData<double>(f); },
            [](const std::string& b) { return tryReadLammpsData(b).has_value(); });
    }

    void malformedDump_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QStringList>("words");
        const QString head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\n";
        const QString box = "ITEM: BOX BOUNDS pp pp pp\n0 3\n0 3\n-1 1\n";
        QTest::newRow("not an item") << "hello\n" << QStringList{"line 1", "ITEM:"};
        QTest::newRow("unknown item") << "ITEM: WHATEVER\n" << QStringList{"line 1", "WHATEVER"};
        QTest::newRow("absurd N") << "ITEM: NUMBER OF ATOMS\n99999999999\n" + box +
                                         "ITEM: ATOMS x y\n1 1\n"
                                  << QStringList{"99999999999 atoms", "end of file"};
        QTest::newRow("atoms first") << box + "ITEM: ATOMS x y\n1 1\n"
                                     << QStringList{"line 5", "before"};
        QTest::newRow("not periodic")
            << head + "ITEM: BOX BOUNDS pp ff pp\n0 3\n0 3\n-1 1\nITEM: ATOMS x y diameter\n1 1 "
                      "1\n2 2 1\n"
            << QStringList{"line 5", "periodic in y"};
        QTest::newRow("columns") << head + box + "ITEM: ATOMS x y diameter\n1 1 1\n2 2\n"
                                 << QStringList{"line 11", "2 columns", "3"};
        QTest::newRow("no positions") << head + box + "ITEM: ATOMS id diameter\n1 1\n2 1\n"
                                      << QStringList{"line 9", "no positions"};
        QTest::newRow("bad bounds")
            << head + "ITEM: BOX BOUNDS pp pp pp\n0 3 1\n0 3\n-1 1\nITEM: ATOMS x y\n1 1\n2 2\n"
            << QStringList{"line 6", "two numbers"};
        QTest::newRow("radius and diameter")
            << head + box + "ITEM: ATOMS x y radius diameter\n1 1 1 1\n2 2 1 1\n"
            << QStringList{"line 9", "both diameter and radius"};
        QTest::newRow("no sizes") << head + box + "ITEM: ATOMS x y\n1 1\n2 2\n"
                                  << QStringList{"no sizes"};
        QTest::newRow("empty") << "" << QStringList{"no snapshot"};
    }
    void malformedDump() {
        expectRefused(
            "bad.dump", [&](const std::string& f) { readLammpsDump<double>(f); },
            [](const std::string& b) { return tryReadLammpsDump(b).has_value(); });
    }

    // The fuzz entry points never throw nor crash on damaged files: every prefix of valid files
    // and random byte changes (fixed seed).
    void damagedFilesNeverCrash() {
        const std::string data = lammpsDataText(fixture<double>());
        checks::writeText(file("v.dump"), "");
        const std::string dump = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS "
                                 "xy xz yz pp pp pp\n0 4 0.5\n0 3 0\n-1 1 0\nITEM: ATOMS id x y "
                                 "radius\n1 1 1 0.5\n2 3 2 0.5\n";
        QVERIFY(tryReadLammpsData(data).has_value());
        QVERIFY(tryReadLammpsDump(dump).has_value());
        int parsed = 0;
        for (std::size_t n = 0; n < data.size(); n += 7)
            parsed += tryReadLammpsData(data.substr(0, n)).has_value();
        for (std::size_t n = 0; n < dump.size(); ++n)
            parsed += tryReadLammpsDump(dump.substr(0, n)).has_value();
        std::mt19937 rng(20260611);
        for (int k = 0; k < 2000; ++k) {
            std::string d = data, u = dump;
            for (int c = 0; c < 3; ++c) {
                d[rng() % d.size()] = static_cast<char>(rng() % 256);
                u[rng() % u.size()] = static_cast<char>(rng() % 256);
            }
            parsed += tryReadLammpsData(d).has_value() + tryReadLammpsDump(u).has_value();
        }
        QVERIFY(parsed > 0); // some damage leaves a valid file (a changed digit)
    }
};

QTEST_GUILESS_MAIN(TestLammps)
#include "test_lammps.moc"
