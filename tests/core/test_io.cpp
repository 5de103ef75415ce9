// The packing file formats (core/io): exact round trips in both precisions, conversions between
// formats and precisions, files written by other tools, every kind of bad input, and the
// no-partial-file guarantee of the writers.
#include "Error.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "io/AtomicFile.hpp"
#include "io/ExtendedXyzFile.hpp"
#include "io/H5mdFile.hpp"
#include "io/Hdf5Handles.hpp"
#include "io/PackingFile.hpp"

#include "FileChecks.hpp"
#include "Hdf5Editing.hpp"

#include <QTemporaryDir>
#include <QtTest>

#include <charconv>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <locale>
#include <random>
#include <regex>
#include <sys/resource.h>

using namespace jamscope;
namespace fs = std::filesystem;
using checks::digits;
using checks::entries;
using checks::messageOf;
using checks::readText;
using checks::writeText;
using hdf5edit::openForEditing;
using hdf5edit::removeLink;
using hdf5edit::replaceDataset;
using hdf5edit::replaceParameter;

namespace {

/// A 16-disk crystal made irregular: eta, gamma, alpha and the mean diameter are values whose
/// every digit matters, positions carry pseudo-random displacements, and three disks sit outside
/// the primary cell (files must keep them there, not wrap them).
template <class Real>
Packing<Real> fixture() {
    CrystalSpec spec;
    spec.nx = 4;
    spec.ny = 4;
    spec.phi = 0.83;
    spec.seed = 0xF00DFACECAFEBEEFull; // above 2^63: the seed must survive as unsigned 64-bit
    Packing<Real> p = hexagonalCrystal<Real>(spec);
    p.eta = Real(3) / Real(10);
    p.box.gamma = Real(137) / Real(1000);
    p.alpha = Real(7) / Real(3);
    p.meanDiameter = Real(1) + Real(1) / Real(37);
    std::mt19937_64 rng(20240611);
    for (Eigen::Index k = 0; k < p.positions.size(); ++k)
        p.positions[k] +=
            (static_cast<Real>(rng() >> 11) / Real(9007199254740992.0) - Real(0.5)) / Real(7);
    p.positions[0] += Real(3) * p.box.Lx;
    p.positions[3] -= Real(2) * p.box.Ly;
    p.positions[4] -= Real(3) / Real(2) * p.box.Lx;
    p.validate();
    return p;
}

/// For its lifetime, limits the size of the files this process writes: writes beyond the limit
/// then fail (EFBIG) where they would fail on a full disk (ENOSPC).
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &old_);
        oldHandler_ = std::signal(SIGXFSZ, SIG_IGN); // get EFBIG instead of being killed
        rlimit lim = old_;
        lim.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &lim);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, oldHandler_);
    }

private:
    rlimit old_{};
    void (*oldHandler_)(int) = nullptr;
};

} // namespace

class TestIo : public QObject {
    Q_OBJECT

    /// Runs the body of a data-driven test for the row's precision.
    template <class F>
    void forPrecision(F&& f) {
        QFETCH(bool, longDouble);
        if (longDouble)
            f(static_cast<long double>(0));
        else
            f(0.0);
    }
    void precisionRows() {
        QTest::addColumn<bool>("longDouble");
        QTest::newRow("double") << false;
        QTest::newRow("long double") << true;
    }

    QTemporaryDir dir_;
    std::string file(const char* name) const { return dir_.filePath(name).toStdString(); }

private slots:
    void init() { QVERIFY(dir_.isValid()); }
    void cleanup() {
        for (const QString& f : entries(dir_))
            QFile::remove(dir_.filePath(f));
    }

    void fixtureIsDemanding_data() { precisionRows(); }
    void fixtureIsDemanding() {
        forPrecision([&](auto zero) {
            using Real = decltype(zero);
            const Packing<Real> p = fixture<Real>();
            QVERIFY(p.box.fractional(p.position(0)).x() > 1);
            QVERIFY(p.box.fractional(p.position(1)).y() < 0);
            QVERIFY(p.box.fractional(p.position(2)).x() < 0);
            QVERIFY(p.seed > (std::uint64_t(1) << 63));
        });
    }

    void h5mdRoundTrip_data() { precisionRows(); }
    void h5mdRoundTrip() {
        forPrecision([&](auto zero) {
            using Real = decltype(zero);
            const Packing<Real> p = fixture<Real>();
            writeH5md(file("p.h5"), p);
            QVERIFY(h5mdPrecision(file("p.h5")) == precisionOf<Real>());
            COMPARE_PACKINGS(readH5md<Real>(file("p.h5")), p);
            QCOMPARE(entries(dir_), QStringList{"p.h5"});
        });
    }

    void xyzRoundTrip_data() { precisionRows(); }
    void xyzRoundTrip() {
        forPrecision([&](auto zero) {
            using Real = decltype(zero);
            const Packing<Real> p = fixture<Real>();
            writeExtendedXyz(file("p.xyz"), p);
            QVERIFY(extendedXyzPrecision(file("p.xyz")) == precisionOf<Real>());
            COMPARE_PACKINGS(readExtendedXyz<Real>(file("p.xyz")), p);
            const std::string text = readText(file("p.xyz"));
            QVERIFY(text.rfind("16\nLattice=\"", 0) == 0);
            QVERIFY(
                text.find("Properties=species:S:1:pos:R:3:radius:R:1:delta:R:1 pbc=\"T T F\"") !=
                std::string::npos);
            QCOMPARE(entries(dir_), QStringList{"p.xyz"});
        });
    }

    void formatChains_data() { precisionRows(); }
    void formatChains() {
        forPrecision([&](auto zero) {
            using Real = decltype(zero);
            const Packing<Real> p = fixture<Real>();
            // H5MD -> XYZ -> H5MD
            writeH5md(file("a.h5"), p);
            writeExtendedXyz(file("b.xyz"), readH5md<Real>(file("a.h5")));
            writeH5md(file("c.h5"), readExtendedXyz<Real>(file("b.xyz")));
            COMPARE_PACKINGS(readH5md<Real>(file("c.h5")), p);
            // No time stamps: the same packing gives the same bytes.
            QVERIFY(readText(file("c.h5")) == readText(file("a.h5")));
            // XYZ -> H5MD -> XYZ, down to the bytes of the text
            writeExtendedXyz(file("d.xyz"), p);
            writeH5md(file("e.h5"), readExtendedXyz<Real>(file("d.xyz")));
            writeExtendedXyz(file("f.xyz"), readH5md<Real>(file("e.h5")));
            COMPARE_PACKINGS(readExtendedXyz<Real>(file("f.xyz")), p);
            QVERIFY(readText(file("f.xyz")) == readText(file("d.xyz")));
        });
    }

    void dispatchByExtension_data() { precisionRows(); }
    void dispatchByExtension() {
        forPrecision([&](auto zero) {
            using Real = decltype(zero);
            const Packing<Real> p = fixture<Real>();
            for (const char* name : {"p.h5", "p.h5md", "p.HDF5", "p.xyz", "p.extxyz"}) {
                writePacking(file(name), p);
                QVERIFY(packingFilePrecision(file(name)) == precisionOf<Real>());
                COMPARE_PACKINGS(readPacking<Real>(file(name)), p);
            }
            QVERIFY(packingFormatOf(file("p.h5md")) == PackingFormat::H5md);
            QVERIFY(packingFormatOf(file("p.extxyz")) == PackingFormat::ExtendedXyz);
            QVERIFY(readText(file("p.h5")).rfind("\x89HDF", 0) == 0);
            QVERIFY(readText(file("p.extxyz")).rfind("16\n", 0) == 0);
            EXPECT_THROW_WITH(BadInput, writePacking(file("p.dat"), p), ".h5", ".xyz", "p.dat");
            EXPECT_THROW_WITH(BadInput, readPacking<Real>(file("p")), ".h5md", ".extxyz");
            QVERIFY(!fs::exists(file("p.dat")));
        });
    }

    void longDoubleReadAsDouble() {
        const Packing<long double> p = fixture<long double>();
        const Packing<double> rounded = convertPacking<double>(p);
        // The fixture's digits beyond double must exist, or this test would prove nothing.
        QVERIFY(static_cast<long double>(rounded.positions[1]) != p.positions[1]);
        QVERIFY(static_cast<long double>(rounded.eta) != p.eta);
        for (const char* name : {"p.h5", "p.xyz"}) {
            writePacking(file(name), p);
            QVERIFY(packingFilePrecision(file(name)) == Precision::LongDouble);
            COMPARE_PACKINGS(readPacking<double>(file(name)), rounded);
        }
    }

    void doubleReadAsLongDouble() {
        const Packing<double> p = fixture<double>();
        for (const char* name : {"p.h5", "p.xyz"}) {
            writePacking(file(name), p);
            COMPARE_PACKINGS(readPacking<long double>(file(name)), convertPacking<long double>(p));
        }
    }

    void externalXyzKeepsDiameters_data() {
        QTest::addColumn<bool>("longDouble");
        QTest::addColumn<QString>("sizeColumn");
        QTest::addColumn<bool>("sheared");
        for (bool ld : {false, true})
            for (const char* column : {"radius", "diameter"})
                for (bool sheared : {false, true})
                    QTest::addRow("%s %s %s", ld ? "long" : "double", column,
                                  sheared ? "sheared" : "rectangular")
                        << ld << QString(column) << sheared;
    }
    void externalXyzKeepsDiameters() {
        QFETCH(QString, sizeColumn);
        QFETCH(bool, sheared);
        forPrecision([&](auto zero) {
            using Real = decltype(zero);
            Packing<Real> p = fixture<Real>();
            if (!sheared)
                p.box.gamma = 0;
            const bool radius = sizeColumn == "radius";
            // As OVITO or ASE would write it: other column order, no delta, eta, alpha, seed or
            // precision, an extra column, decimal points in the zeros, CRLF line ends.
            std::string text = std::to_string(p.size()) + "\r\nLattice=\"" + digits(p.box.Lx) +
                               " 0.0 0.0 " + digits(p.box.gamma * p.box.Lx) + " " +
                               digits(p.box.Ly) +
                               " 0.0 0.0 0.0 10.0\" Properties=id:I:1:" + sizeColumn.toStdString() +
                               ":R:1:pos:R:3:species:S:1 pbc=\"T T T\" Time=0.0\r\n";
            for (int i = 0; i < p.size(); ++i)
                text += std::to_string(i + 1) + " " +
                        digits(radius ? p.diameter(i) / Real(2) : p.diameter(i)) + " " +
                        digits(p.positions[2 * i]) + " " + digits(p.positions[2 * i + 1]) +
                        " 0.0 Si\r\n";
            writeText(file("ext.xyz"), text);
            QVERIFY(extendedXyzPrecision(file("ext.xyz")) == Precision::Double);
            const Packing<Real> q = readExtendedXyz<Real>(file("ext.xyz"));
            QCOMPARE(q.size(), p.size());
            QVERIFY(q.positions == p.positions);
            QVERIFY(q.box.Lx == p.box.Lx);
            QVERIFY(q.box.Ly == p.box.Ly);
            const Real tilt = p.box.gamma * p.box.Lx;
            QVERIFY(q.box.gamma == tilt / p.box.Lx);
            QVERIFY(q.eta == Real(1));
            QVERIFY(q.alpha == Real(2));
            QVERIFY(q.seed == 0);
            for (int i = 0; i < p.size(); ++i) {
                const Real rel = std::abs(q.diameter(i) - p.diameter(i)) / p.diameter(i);
                QVERIFY2(rel <= Real(1e-15),
                         qPrintable(QString("disk %1: %2").arg(i).arg(double(rel))));
            }
            Real sum = 0;
            for (int i = 0; i < p.size(); ++i)
                sum += p.diameter(i);
            QVERIFY(std::abs(q.meanDiameter - sum / Real(p.size())) <=
                    Real(1e-15) * q.meanDiameter);
        });
    }

    void xyzRewrittenByAse() {
        // What ASE 3.22's write() makes of one of our files: keys kept (pbc moved last), cell in
        // full precision with "0.0", per-disk columns in %16.8f. It must still read, as the same
        // polydisperse packing to 8 decimals.
        const Packing<double> p = fixture<double>();
        char line[256];
        std::string text = "16\nLattice=\"" + digits(p.box.Lx) + " 0.0 0.0 " +
                           digits(p.box.gamma * p.box.Lx) + " " + digits(p.box.Ly) +
                           " 0.0 0.0 0.0 1.0\" Properties=species:S:1:pos:R:3:radius:R:1:delta:R:1 "
                           "gamma=0.137 alpha=" +
                           digits(p.alpha) + " eta=" + digits(p.eta) +
                           " mean_diameter=" + digits(p.meanDiameter) +
                           " seed=" + std::to_string(p.seed) + " precision=double pbc=\"T T F\"\n";
        for (int i = 0; i < p.size(); ++i) {
            std::snprintf(line, sizeof line, "X %16.8f %16.8f %16.8f %16.8f %16.8f\n",
                          p.positions[2 * i], p.positions[2 * i + 1], 0.0, p.diameter(i) / 2,
                          p.delta[i]);
            text += line;
        }
        writeText(file("ase.xyz"), text);
        const Packing<double> q = readExtendedXyz<double>(file("ase.xyz"));
        QVERIFY(q.box == p.box);
        QVERIFY(q.eta == p.eta && q.alpha == p.alpha && q.meanDiameter == p.meanDiameter);
        QVERIFY(q.seed == p.seed);
        QVERIFY((q.positions - p.positions).cwiseAbs().maxCoeff() < 1e-8);
        QVERIFY((q.delta - p.delta).cwiseAbs().maxCoeff() < 1e-8);
    }

    void xyzLocaleIndependent() {
        // A process locale with a decimal comma must neither change what is written nor what is
        // read (Qt applications adopt the user's locale).
        struct Comma : std::numpunct<char> {
            char do_decimal_point() const override { return ','; }
        };
        const std::locale old = std::locale::global(std::locale(std::locale::classic(), new Comma));
        const Packing<double> p = fixture<double>();
        writeExtendedXyz(file("p.xyz"), p);
        const Packing<double> q = readExtendedXyz<double>(file("p.xyz"));
        std::locale::global(old);
        COMPARE_PACKINGS(q, p);
        QVERIFY(readText(file("p.xyz")).find(',') == std::string::npos);
    }

    // ---- bad inputs -------------------------------------------------------------------------

    void badEtaMakesNonPositiveDiameter_data() { precisionRows(); }
    void badEtaMakesNonPositiveDiameter() {
        forPrecision([&](auto zero) {
            using Real = decltype(zero);
            Packing<Real> p = fixture<Real>();
            // 1 + eta delta_min = -1/2: the smallest disk gets a negative diameter.
            const Real eta = Real(-1.5) / p.delta.minCoeff();
            writeH5md(file("p.h5"), p);
            replaceParameter<Real>(file("p.h5"), "eta", eta);
            EXPECT_THROW_WITH(BadInput, readH5md<Real>(file("p.h5")), "diameter", "<= 0", "p.h5");

            writeExtendedXyz(file("p.xyz"), p);
            const std::string text = readText(file("p.xyz"));
            writeText(file("p.xyz"),
                      std::regex_replace(text, std::regex(" eta=[^ ]+"), " eta=" + digits(eta)));
            EXPECT_THROW_WITH(BadInput, readExtendedXyz<Real>(file("p.xyz")), "diameter", "<= 0",
                              "p.xyz");

            // Such a packing is never written either.
            p.eta = eta;
            EXPECT_THROW_WITH(BadInput, writeH5md(file("q.h5"), p), "diameter");
            EXPECT_THROW_WITH(BadInput, writeExtendedXyz(file("q.xyz"), p), "diameter");
            QVERIFY(!fs::exists(file("q.h5")) && !fs::exists(file("q.xyz")));
        });
    }

    void noDisks() {
        writeText(file("empty.xyz"),
                  "0\nLattice=\"2 0 0 0 2 0 0 0 1\" Properties=pos:R:3:radius:R:1\n");
        EXPECT_THROW_WITH(BadInput, readExtendedXyz<double>(file("empty.xyz")), "line 1",
                          "positive");
        writeH5md(file("p.h5"), fixture<double>());
        replaceDataset<double>(file("p.h5"), "particles/all/position", {}, {0, 2});
        replaceDataset<double>(file("p.h5"), "particles/all/delta", {}, {0});
        replaceDataset<double>(file("p.h5"), "particles/all/diameter", {}, {0});
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "N = 0");
        Packing<double> none = fixture<double>();
        none.positions.resize(0);
        none.delta.resize(0);
        EXPECT_THROW_WITH(BadInput, writeH5md(file("q.h5"), none), "N = 0");
    }

    void nanPosition_data() { precisionRows(); }
    void nanPosition() {
        forPrecision([&](auto zero) {
            using Real = decltype(zero);
            const Packing<Real> p = fixture<Real>();
            writeH5md(file("p.h5"), p);
            std::vector<Real> pos(p.positions.data(), p.positions.data() + p.positions.size());
            pos[7] = std::numeric_limits<Real>::quiet_NaN();
            replaceDataset<Real>(file("p.h5"), "particles/all/position", pos,
                                 {hsize_t(p.size()), 2});
            EXPECT_THROW_WITH(BadInput, readH5md<Real>(file("p.h5")), "position", "finite");

            writeExtendedXyz(file("p.xyz"), p);
            std::string text = readText(file("p.xyz"));
            const std::size_t line5 =
                text.find("\nX ", text.find("\nX ", text.find("\nX ") + 1) + 1);
            text.replace(line5 + 3, text.find(' ', line5 + 3) - line5 - 3, "nan");
            writeText(file("p.xyz"), text);
            EXPECT_THROW_WITH(BadInput, readExtendedXyz<Real>(file("p.xyz")), "line 5", "finite");
            writeText(file("p.xyz"), std::regex_replace(text, std::regex("nan"), "inf"));
            EXPECT_THROW_WITH(BadInput, readExtendedXyz<Real>(file("p.xyz")), "line 5", "finite");
        });
    }

    void boxTooSmall() {
        Packing<double> p = fixture<double>();
        writeH5md(file("p.h5"), p);
        // A 1.1 x 1.1 cell is shorter than the largest diameter: disks overlap their own images.
        replaceParameter<double>(file("p.h5"), "Lx", 1.1);
        replaceParameter<double>(file("p.h5"), "Ly", 1.1);
        replaceDataset<double>(file("p.h5"), "particles/all/box/edges",
                               {1.1, 0, p.box.gamma * 1.1, 1.1}, {2, 2});
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "too small", "image");

        writeExtendedXyz(file("p.xyz"), p);
        const std::string text = readText(file("p.xyz"));
        writeText(file("p.xyz"), std::regex_replace(text, std::regex("Lattice=\"[^\"]*\""),
                                                    "Lattice=\"1.1 0 0 0 1.1 0 0 0 1\""));
        EXPECT_THROW_WITH(BadInput, readExtendedXyz<double>(file("p.xyz")), "too small");

        p.box.Lx = p.box.Ly = 1.1;
        EXPECT_THROW_WITH(BadInput, writePacking(file("q.xyz"), p), "too small");
        QCOMPARE(entries(dir_), (QStringList{"p.h5", "p.xyz"}));
    }

    void truncatedH5md() {
        writeH5md(file("p.h5"), fixture<long double>());
        fs::resize_file(file("p.h5"), fs::file_size(file("p.h5")) / 2);
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "truncated", "p.h5");
        EXPECT_THROW_WITH(BadInput, h5mdPrecision(file("p.h5")), "truncated");
    }

    void truncatedXyz() {
        writeExtendedXyz(file("p.xyz"), fixture<double>());
        writeExtendedXyz(file("q.xyz"), fixture<double>());
        std::string text = readText(file("p.xyz"));
        for (int cut = 0; cut < 3; ++cut)
            text.erase(text.rfind('\n', text.size() - 2) + 1);
        writeText(file("p.xyz"), text);
        EXPECT_THROW_WITH(BadInput, readExtendedXyz<double>(file("p.xyz")), "end of file", "16",
                          "line 16");
        // Cut inside the last line: it lacks columns.
        const std::string full = readText(file("q.xyz"));
        writeText(file("p.xyz"), full.substr(0, full.rfind('\n', full.size() - 2) + 10));
        EXPECT_THROW_WITH(BadInput, readExtendedXyz<double>(file("p.xyz")), "line 18", "columns");
    }

    void garbageFiles() {
        std::string garbage;
        std::mt19937 rng(7);
        for (int i = 0; i < 4096; ++i)
            garbage += static_cast<char>(rng() & 0xff);
        writeText(file("g.h5"), garbage);
        EXPECT_THROW_WITH(BadInput, readPacking<double>(file("g.h5")), "not an HDF5 file", "g.h5");
        EXPECT_THROW_WITH(BadInput, packingFilePrecision(file("g.h5")), "not an HDF5 file");
        writeText(file("g.xyz"), garbage);
        EXPECT_THROW_WITH(BadInput, readPacking<double>(file("g.xyz")), "line 1", "g.xyz");
        writeText(file("e.h5"), "");
        EXPECT_THROW_WITH(BadInput, readPacking<double>(file("e.h5")), "not an HDF5 file");
        writeText(file("e.xyz"), "");
        EXPECT_THROW_WITH(BadInput, readPacking<double>(file("e.xyz")), "line 1", "missing");
        EXPECT_THROW_WITH(BadInput, readPacking<double>(file("absent.h5")), "no such file");
        EXPECT_THROW_WITH(BadInput, readPacking<double>(file("absent.xyz")), "cannot open");
    }

    void missingH5mdItems_data() {
        QTest::addColumn<QString>("link");
        QTest::addColumn<QString>("word");
        QTest::newRow("delta") << "particles/all/delta"
                               << "missing dataset 'particles/all/delta'";
        QTest::newRow("diameter") << "particles/all/diameter"
                                  << "particles/all/diameter";
        QTest::newRow("position") << "particles/all/position"
                                  << "particles/all/position";
        QTest::newRow("edges") << "particles/all/box/edges"
                               << "edges";
        QTest::newRow("box") << "particles/all/box"
                             << "missing group 'particles/all/box'";
        QTest::newRow("h5md") << "h5md"
                              << "missing group 'h5md'";
        QTest::newRow("parameters") << "parameters"
                                    << "parameters";
    }
    void missingH5mdItems() {
        QFETCH(QString, link);
        QFETCH(QString, word);
        writeH5md(file("p.h5"), fixture<double>());
        removeLink(file("p.h5"), link.toStdString());
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), word, "p.h5");
    }

    void missingH5mdAttributes_data() {
        QTest::addColumn<QString>("object");
        QTest::addColumn<QString>("name");
        for (const char* n :
             {"alpha", "eta", "mean_diameter", "gamma", "Lx", "Ly", "seed", "precision"})
            QTest::newRow(n) << "parameters" << n;
        QTest::newRow("version") << "h5md"
                                 << "version";
        QTest::newRow("dimension") << "particles/all/box"
                                   << "dimension";
        QTest::newRow("boundary") << "particles/all/box"
                                  << "boundary";
    }
    void missingH5mdAttributes() {
        QFETCH(QString, object);
        QFETCH(QString, name);
        writeH5md(file("p.h5"), fixture<double>());
        {
            const hdf5::File f = openForEditing(file("p.h5"));
            const hdf5::Group g = hdf5::openGroup(f, object.toStdString());
            hdf5::check(H5Adelete(g, name.toLatin1().constData()), "delete");
        }
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")),
                          "missing attribute '" + object + "/" + name + "'");
    }

    void badH5mdShapes() {
        const Packing<double> p = fixture<double>();
        const hsize_t n = hsize_t(p.size());
        std::vector<double> pos(p.positions.data(), p.positions.data() + p.positions.size());
        std::vector<double> delta(p.delta.data(), p.delta.data() + p.size());

        writeH5md(file("p.h5"), p);
        replaceDataset<double>(file("p.h5"), "particles/all/diameter",
                               std::vector<double>(n - 1, 1.0), {n - 1});
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "inconsistent N", "diameter");

        writeH5md(file("p.h5"), p);
        delta.push_back(0);
        replaceDataset<double>(file("p.h5"), "particles/all/delta", delta, {n + 1});
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "inconsistent N", "delta");

        writeH5md(file("p.h5"), p);
        replaceDataset<double>(file("p.h5"), "particles/all/position", pos, {n * 2 / 3, 3});
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "position", "shape");

        writeH5md(file("p.h5"), p);
        replaceDataset<double>(file("p.h5"), "particles/all/box/edges", {p.box.Lx, p.box.Ly}, {2});
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "edges", "shape");

        // Edges that contradict the parameters.
        writeH5md(file("p.h5"), p);
        replaceDataset<double>(file("p.h5"), "particles/all/box/edges", {p.box.Lx, 0, 0, p.box.Ly},
                               {2, 2});
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "edges", "gamma");

        // Diameters that contradict delta and eta.
        writeH5md(file("p.h5"), p);
        replaceDataset<double>(file("p.h5"), "particles/all/diameter", std::vector<double>(n, 1.0),
                               {n});
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "diameter", "disagrees");

        // A non-finite parameter.
        writeH5md(file("p.h5"), p);
        replaceParameter<double>(file("p.h5"), "alpha", std::numeric_limits<double>::infinity());
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("p.h5")), "alpha");

        // A precision nobody knows.
        writeH5md(file("p.h5"), p);
        {
            const hdf5::File f = openForEditing(file("p.h5"));
            const hdf5::Group g = hdf5::openGroup(f, "parameters");
            hdf5::check(H5Adelete(g, "precision"), "delete");
            hdf5::writeStringAttribute(g, "precision", "quad");
        }
        EXPECT_THROW_WITH(BadInput, h5mdPrecision(file("p.h5")), "precision", "quad");
    }

    void badXyzHeaders_data() {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("word");
        // Each row edits a good file: the first match of the regular expression "from" becomes
        // "to", and the error must contain "word".
        const struct {
            const char *name, *from, *to, *word;
        } rows[] = {
            {"N not a number", "^16\n", "sixteen\n", "line 1"},
            {"N negative", "^16\n", "-3\n", "positive"},
            {"N fractional", "^16\n", "16.5\n", "positive integer"},
            {"N missing", "^16\n", "\n", "missing the number"},
            {"no Lattice", "Lattice=\"[^\"]*\"", "", "missing Lattice"},
            {"no Properties", "Properties=[^ ]*", "", "missing Properties"},
            {"no pos", ":pos:R:3", ":where:R:3", "no pos column"},
            {"bad Properties", "species:S:1", "species:S", "Properties"},
            {"bad column type", "species:S:1", "species:Q:1", "type must be"},
            {"pos not real", "pos:R:3", "pos:S:3", "pos column must be real"},
            {"rotated Lattice", "Lattice=\"([^ ]*) 0 0", "Lattice=\"$1 0.5 0", "Lattice must be"},
            {"short Lattice", "Lattice=\"[^ ]* ", "Lattice=\"", "9 numbers"},
            {"malformed Lattice", "Lattice=\"[^ ]* ", "Lattice=\"1.2.3 ",
             "malformed number '1.2.3'"},
            {"malformed key", " alpha=[^ ]*", " alpha=two", "malformed number"},
            {"nan eta", " eta=[^ ]*", " eta=nan", "not finite"},
            {"bad seed", " seed=[^ ]*", " seed=-1", "seed"},
            {"bad precision", "precision=long", "precision=quad", "precision"},
            {"not periodic", "pbc=\"T T F\"", "pbc=\"T F F\"", "pbc"},
            {"unterminated quote", "pbc=\"T T F\"", "pbc=\"T T F", "unterminated"},
            {"malformed number", "\nX ([^ ]*) ", "\nX 0.5x ", "line 3"},
            {"extra column", "\nX ([^\n]*)\n", "\nX $1 7\n", "columns"},
        };
        for (const auto& r : rows)
            QTest::newRow(r.name) << QString(r.from) << QString(r.to) << QString(r.word);
    }
    void badXyzHeaders() {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, word);
        writeExtendedXyz(file("p.xyz"), fixture<long double>());
        const std::string text = readText(file("p.xyz"));
        const std::string bad =
            std::regex_replace(text, std::regex(from.toStdString()), to.toStdString(),
                               std::regex_constants::format_first_only);
        QVERIFY(bad != text);
        writeText(file("p.xyz"), bad);
        EXPECT_THROW_WITH(BadInput, readExtendedXyz<long double>(file("p.xyz")), word, "p.xyz");
    }

    // ---- failures while writing -------------------------------------------------------------

    void writeIntoMissingDirectory() {
        const Packing<double> p = fixture<double>();
        const std::string path = file("no/such/dir/p.h5");
        EXPECT_THROW_WITH(IoError, writeH5md(path, p), "no/such/dir/p.h5", "No such file");
        EXPECT_THROW_WITH(IoError, writeExtendedXyz(file("nodir/p.xyz"), p), "nodir/p.xyz");
        QVERIFY(!fs::exists(file("no")) && !fs::exists(file("nodir")));
        QVERIFY(entries(dir_).isEmpty());
    }

    void failedWriterLeavesNothing() {
        const std::string target = file("p.h5");
        // No target before: none after.
        EXPECT_THROW_WITH(IoError,
                          writeAtomically(target,
                                          [](const std::string& tmp) {
                                              writeText(tmp, "half a file");
                                              throw std::runtime_error("boom");
                                          }),
                          "boom", "p.h5");
        QVERIFY(entries(dir_).isEmpty());

        // An existing target stays as it was, whichever exception the writer throws.
        const Packing<double> p = fixture<double>();
        writeH5md(target, p);
        const std::string before = readText(target);
        EXPECT_THROW_WITH(IoError, writeAtomically(target, [](const std::string& tmp) {
                              writeText(tmp, "half a file");
                              throw 42;
                          }));
        EXPECT_THROW_WITH(BadInput,
                          writeAtomically(target,
                                          [](const std::string& tmp) {
                                              writeText(tmp, "half a file");
                                              throw BadInput("bad content");
                                          }),
                          "bad content");
        QCOMPARE(entries(dir_), QStringList{"p.h5"});
        QVERIFY(readText(target) == before);
        COMPARE_PACKINGS(readH5md<double>(target), p);

        // A successful rewrite replaces it.
        writeAtomically(target, [](const std::string& tmp) { writeText(tmp, "new"); });
        QVERIFY(readText(target) == "new");
        QCOMPARE(entries(dir_), QStringList{"p.h5"});
    }

    void fullDiskLeavesNothing_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("H5MD") << "big.h5";
        QTest::newRow("XYZ") << "big.xyz";
    }
    void fullDiskLeavesNothing() {
        QFETCH(QString, name);
        CrystalSpec spec;
        spec.nx = 40;
        spec.ny = 40;
        const Packing<long double> p = hexagonalCrystal<long double>(spec);
        const std::string target = file(name.toLatin1().constData());
        writeText(target, "old contents");
        QString msg;
        {
            const FileSizeLimit limit(8192);
            msg = messageOf<IoError>([&] { writePacking(target, p); });
        }
        QVERIFY2(msg.contains(name) && !msg.startsWith('<'), qPrintable(msg));
        QCOMPARE(entries(dir_), QStringList{name});
        QVERIFY(readText(target) == "old contents");
        writePacking(target, p); // and with room it works
        COMPARE_PACKINGS(readPacking<long double>(target), p);
    }
};

QTEST_APPLESS_MAIN(TestIo)
#include "test_io.moc"
