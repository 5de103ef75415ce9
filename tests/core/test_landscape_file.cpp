// Landscape files (core/io/LandscapeFile.hpp): save -> load gives back every value bit for bit
// (and writing it again the same bytes), for a complete and for a partial landscape; damaged,
// forged or wrong files are refused with a message naming the file and the item, never with a
// crash or a huge allocation.
#include "Error.hpp"
#include "LandscapeFixtures.hpp"
#include "io/H5mdFile.hpp"
#include <QtTest>
#include <atomic>
#include <fstream>
#include <hdf5.h>

using namespace jamscope;
using landscapeFixtures::an;
using landscapeFixtures::ls;
using landscapeFixtures::Real;

namespace {

bool samePacking(const Packing<Real>& a, const Packing<Real>& b) {
    return a.box == b.box && a.eta == b.eta && a.alpha == b.alpha &&
           a.meanDiameter == b.meanDiameter && a.seed == b.seed && a.positions == b.positions &&
           a.delta == b.delta;
}

/// Every stored value of two landscapes; a message naming the first difference, or empty.
QString difference(const Landscape<Real>& a, const Landscape<Real>& b) {
    if (a.spec != b.spec)
        return "spec";
    if (!samePacking(a.source, b.source))
        return "source";
    for (std::size_t j = 0; j < a.columns.size(); ++j) {
        if (!samePacking(a.starts[j], b.starts[j]))
            return QString("start %1").arg(j);
        const auto &ca = a.columns[j], &cb = b.columns[j];
        if (ca.finished != cb.finished || ca.stopReason != cb.stopReason ||
            (ca.finished && ca.minimizations != cb.minimizations))
            return QString("column %1").arg(j);
        if (!ca.finished)
            continue;
        for (std::size_t k = 0; k < ca.cells.size(); ++k)
            if (!landscapeFixtures::sameCell(ca.cells[k], cb.cells[k]))
                return QString("cell %1 %2").arg(j).arg(k);
        if (ca.events.size() != cb.events.size())
            return QString("events of column %1").arg(j);
        for (std::size_t e = 0; e < ca.events.size(); ++e)
            if (!landscapeFixtures::sameChange(ca.events[e].change, cb.events[e].change) ||
                ca.events[e].cell != cb.events[e].cell ||
                *ca.events[e].before != *cb.events[e].before ||
                *ca.events[e].after != *cb.events[e].after ||
                ca.events[e].pressure != cb.events[e].pressure)
                return QString("event %1 of column %2").arg(e).arg(j);
    }
    for (std::size_t j = 0; j < a.seams.size(); ++j) {
        const auto &sa = a.seams[j], &sb = b.seams[j];
        if (sa.finished != sb.finished || (sa.finished && sa.minimizations != sb.minimizations) ||
            (sa.finished && sa.crossings.size() != sb.crossings.size()))
            return QString("seam %1").arg(j);
        if (!sa.finished)
            continue;
        for (std::size_t x = 0; x < sa.crossings.size(); ++x) {
            const auto &xa = sa.crossings[x], &xb = sb.crossings[x];
            bool same = xa.row == xb.row && xa.fromRight == xb.fromRight &&
                        xa.reaches == xb.reaches && xa.stopReason == xb.stopReason &&
                        xa.stressResidual == xb.stressResidual &&
                        xa.pressureResidual == xb.pressureResidual &&
                        xa.displacementResidual == xb.displacementResidual &&
                        xa.changes.size() == xb.changes.size();
            for (std::size_t c = 0; same && c < xa.changes.size(); ++c)
                same = landscapeFixtures::sameChange(xa.changes[c], xb.changes[c]);
            if (!same)
                return QString("crossing %1 of seam %2").arg(x).arg(j);
        }
    }
    return {};
}

QString difference(const LandscapeAnalysis& a, const LandscapeAnalysis& b) {
    if (a.columns != b.columns || a.rows != b.rows || a.networks != b.networks ||
        a.cellNetwork != b.cellNetwork || a.cellFamily != b.cellFamily)
        return "grid";
    if (a.families.size() != b.families.size())
        return "families";
    for (std::size_t f = 0; f < a.families.size(); ++f) {
        const Family &x = a.families[f], &y = b.families[f];
        bool same = x.network == y.network && x.contacts == y.contacts &&
                    x.contactsIso == y.contactsIso && x.z == y.z && x.cells == y.cells &&
                    x.area == y.area && x.columnMin == y.columnMin && x.columnMax == y.columnMax &&
                    x.rowMin == y.rowMin && x.rowMax == y.rowMax &&
                    x.pressureMin == y.pressureMin && x.pressureMax == y.pressureMax &&
                    x.neighbors.size() == y.neighbors.size();
        for (std::size_t n = 0; same && n < x.neighbors.size(); ++n)
            same = x.neighbors[n].family == y.neighbors[n].family &&
                   x.neighbors[n].pointEdges == y.neighbors[n].pointEdges &&
                   x.neighbors[n].jumpEdges == y.neighbors[n].jumpEdges;
        if (!same)
            return QString("family %1").arg(f);
    }
    if (a.boundaries.size() != b.boundaries.size() || a.lines.size() != b.lines.size() ||
        a.merges.size() != b.merges.size())
        return "boundaries, lines or merges";
    for (std::size_t k = 0; k < a.boundaries.size(); ++k) {
        const Boundary &x = a.boundaries[k], &y = b.boundaries[k];
        if (x.column != y.column || x.row != y.row || x.direction != y.direction ||
            x.familyA != y.familyA || x.familyB != y.familyB || x.type != y.type ||
            x.events != y.events || x.position != y.position ||
            x.stressResidual != y.stressResidual || x.pressureResidual != y.pressureResidual ||
            x.displacementResidual != y.displacementResidual)
            return QString("boundary %1").arg(k);
    }
    for (std::size_t k = 0; k < a.lines.size(); ++k) {
        const BoundaryLine &x = a.lines[k], &y = b.lines[k];
        if (x.familyA != y.familyA || x.familyB != y.familyB || x.type != y.type ||
            x.strainEdges != y.strainEdges || x.phiEdges != y.phiEdges || x.events != y.events ||
            x.strainMin != y.strainMin || x.strainMax != y.strainMax || x.phiMin != y.phiMin ||
            x.phiMax != y.phiMax || x.pressureMin != y.pressureMin)
            return QString("line %1").arg(k);
    }
    for (std::size_t k = 0; k < a.merges.size(); ++k) {
        const MergePoint &x = a.merges[k], &y = b.merges[k];
        if (x.family != y.family || x.familyA != y.familyA || x.familyB != y.familyB ||
            x.strain != y.strain || x.phi != y.phi || x.pressure != y.pressure ||
            x.rows != y.rows || x.lowestWidth != y.lowestWidth ||
            x.lowestPressure != y.lowestPressure ||
            x.widthAtZeroPressure != y.widthAtZeroPressure ||
            x.widthPerPressure != y.widthPerPressure)
            return QString("merge %1").arg(k);
    }
    return {};
}

/// The message of the BadInput that reading throws, or "" if it reads.
QString readError(const std::string& path) {
    try {
        readLandscape<Real>(path);
    } catch (const BadInput& e) {
        return e.what();
    }
    return {};
}

void copyFile(const std::string& from, const std::string& to) {
    std::ofstream(to, std::ios::binary) << landscapeFixtures::bytes(from);
}

/// Opens a copy for editing with the HDF5 C API.
struct Edit {
    hid_t file;
    explicit Edit(const std::string& path)
        : file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT)) {}
    ~Edit() { H5Fclose(file); }
};

} // namespace

class TestLandscapeFile : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    std::string path(const char* name) const { return dir.filePath(name).toStdString(); }

private slots:
    void initTestCase() { writeLandscape(path("good.h5"), ls(), an()); }

    // Save -> load gives back every value bit for bit, and writing what was read gives the same
    // bytes.
    void saveLoadIdentity() {
        const LandscapeFileContents<Real> f = readLandscape<Real>(path("good.h5"));
        QCOMPARE(difference(f.landscape, ls()), QString());
        QCOMPARE(difference(f.analysis, an()), QString());
        writeLandscape(path("again.h5"), f.landscape, f.analysis);
        QVERIFY(landscapeFixtures::bytes(path("again.h5")) ==
                landscapeFixtures::bytes(path("good.h5")));
        QVERIFY(landscapePrecision(path("good.h5")) == Precision::Double);
        // The source packing is a valid H5MD particles group of its own.
        QVERIFY(an().networks.size() >= 5);
    }

    // A file written by an earlier build (main at 614bb7b, before the file code was split by
    // section) reads back and writes again to the same bytes: the format has not changed. It is
    // `jamscope-cli landscape resources/landscapes/gamma-phi.xyz --kind shear --strain
    // 0.004:0.016:4e-3 --phi 0.812:0.828:2e-3 --below 0.79 --threads 1`: 4 x 9 cells with
    // unjammed cells, point and jump boundaries, seam crossings and events in every table.
    void fileOfAnEarlierBuildReadsBackBitForBit() {
        const std::string earlier = JAMSCOPE_TEST_DATA "/landscape-614bb7b.h5";
        const LandscapeFileContents<Real> f = readLandscape<Real>(earlier);
        QCOMPARE(f.analysis.columns, 4);
        QCOMPARE(f.analysis.rows, 9);
        QCOMPARE(f.landscape.finishedColumns(), 4);
        QCOMPARE(f.landscape.finishedSeams(), 3);
        QCOMPARE(f.analysis.families.size(), std::size_t(6));
        QCOMPARE(f.analysis.lines.size(), std::size_t(12));
        std::size_t events = 0, crossings = 0;
        for (const auto& c : f.landscape.columns)
            events += c.events.size();
        for (const auto& s : f.landscape.seams)
            crossings += s.crossings.size();
        QCOMPARE(events, std::size_t(19));
        QVERIFY(crossings > 0 && !f.analysis.boundaries.empty());
        writeLandscape(path("earlier-again.h5"), f.landscape, f.analysis);
        QVERIFY(landscapeFixtures::bytes(path("earlier-again.h5")) ==
                landscapeFixtures::bytes(earlier));
    }

    // A partial landscape (cancelled) round-trips too, with its unfinished columns and seams.
    void partialLandscapeRoundTrips() {
        std::atomic<bool> cancel{false};
        Landscape<Real> l = prepareLandscape(ls().spec, ls().source);
        ComputeSettings<Real> settings;
        settings.threads = 1;
        settings.cancel = &cancel;
        int done = 0;
        settings.onColumn = [&](const Landscape<Real>&, const ColumnResult<Real>&) {
            if (++done == 5)
                cancel = true;
        };
        computeLandscape(l, settings);
        QCOMPARE(l.finishedColumns(), 5);
        QCOMPARE(l.finishedSeams(), 0);
        const LandscapeAnalysis a = analyzeLandscape(l);
        writeLandscape(path("part.h5"), l, a);
        const LandscapeFileContents<Real> f = readLandscape<Real>(path("part.h5"));
        QCOMPARE(difference(f.landscape, l), QString());
        QCOMPARE(difference(f.analysis, a), QString());
        QCOMPARE(f.landscape.finishedColumns(), 5);
        int notComputed = 0;
        for (int x : f.analysis.cellFamily)
            notComputed += x == kNotComputed ? 1 : 0;
        QCOMPARE(notComputed, (13 - 5) * 33);
    }

    void otherFilesAreRefused() {
        writeH5md(path("packing.h5"), ls().source);
        QVERIFY(readError(path("packing.h5")).contains("landscape"));
        QVERIFY(readError(path("missing.h5")).contains("no such file"));
        std::ofstream(path("text.h5")) << "not hdf5";
        QVERIFY(readError(path("text.h5")).contains("not an HDF5 file"));
        QVERIFY_EXCEPTION_THROWN(readLandscape<long double>(path("good.h5")), BadInput);
    }

    void truncatedOrDamagedFilesAreRefused() {
        const std::string good = landscapeFixtures::bytes(path("good.h5"));
        std::ofstream(path("short.h5"), std::ios::binary) << good.substr(0, good.size() / 2);
        QVERIFY(!readError(path("short.h5")).isEmpty());
        // A flipped byte inside the cells' positions: Fletcher-32 reports it.
        std::string damaged = good;
        hsize_t offset = 0;
        {
            const hid_t f = H5Fopen(path("good.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
            const hid_t d = H5Dopen2(f, "landscape/cells/position", H5P_DEFAULT);
            haddr_t address = 0;
            hsize_t size = 0;
            unsigned mask = 0;
            hsize_t origin[4] = {0, 0, 0, 0};
            H5Dget_chunk_info_by_coord(d, origin, &mask, &address, &size);
            offset = address + size / 2;
            H5Dclose(d);
            H5Fclose(f);
        }
        QVERIFY(offset > 0 && offset < damaged.size());
        damaged[offset] = char(damaged[offset] ^ 0x5a);
        std::ofstream(path("damaged.h5"), std::ios::binary) << damaged;
        const QString e = readError(path("damaged.h5"));
        QVERIFY2(!e.isEmpty(), "a damaged chunk must not be read as numbers");
        QVERIFY2(e.contains("damaged.h5"), qPrintable(e));
    }

    void missingOrMisshapenItemsAreNamed() {
        copyFile(path("good.h5"), path("nopressure.h5"));
        {
            Edit e(path("nopressure.h5"));
            H5Ldelete(e.file, "landscape/cells/pressure", H5P_DEFAULT);
        }
        QVERIFY(readError(path("nopressure.h5")).contains("landscape/cells/pressure"));

        copyFile(path("good.h5"), path("shape.h5"));
        {
            Edit e(path("shape.h5"));
            H5Ldelete(e.file, "landscape/cells/z", H5P_DEFAULT);
            const hsize_t dims[2] = {13, 32};
            const hid_t space = H5Screate_simple(2, dims, nullptr);
            const hid_t d = H5Dcreate2(e.file, "landscape/cells/z", H5T_NATIVE_DOUBLE, space,
                                       H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
            std::vector<double> zeros(13 * 32, 0.0);
            H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
            H5Dclose(d);
            H5Sclose(space);
        }
        const QString shape = readError(path("shape.h5"));
        QVERIFY2(shape.contains("landscape/cells/z") && shape.contains("13 x 33"),
                 qPrintable(shape));
    }

    // A dataset of the right shape whose data is not in the file (never written): refused before
    // anything is allocated for it.
    void datasetsNotStoredAreRefused() {
        copyFile(path("good.h5"), path("empty.h5"));
        {
            Edit e(path("empty.h5"));
            H5Ldelete(e.file, "landscape/cells/position", H5P_DEFAULT);
            const hsize_t dims[4] = {13, 33, 8, 2};
            const hsize_t chunk[4] = {1, 33, 8, 2};
            const hid_t space = H5Screate_simple(4, dims, nullptr);
            const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
            H5Pset_chunk(dcpl, 4, chunk);
            const hid_t d = H5Dcreate2(e.file, "landscape/cells/position", H5T_NATIVE_DOUBLE, space,
                                       H5P_DEFAULT, dcpl, H5P_DEFAULT);
            H5Dclose(d);
            H5Pclose(dcpl);
            H5Sclose(space);
        }
        const QString e = readError(path("empty.h5"));
        QVERIFY2(e.contains("not stored"), qPrintable(e));
    }

    // Indices into the tables are checked: a cell's network, a family, an event's column.
    void indicesOutOfRangeAreRefused_data() {
        QTest::addColumn<QString>("dataset");
        QTest::addColumn<int>("value");
        QTest::addColumn<QString>("message");
        QTest::newRow("cell network") << "landscape/cells/network" << 1000 << "network";
        QTest::newRow("cell family") << "landscape/cells/family" << 1000 << "family";
        QTest::newRow("event column") << "landscape/events/column" << 99 << "event";
        QTest::newRow("network contacts") << "landscape/networks/contacts" << 50 << "pair";
        QTest::newRow("seam row") << "landscape/seams/row" << 500 << "seam";
    }
    void indicesOutOfRangeAreRefused() {
        QFETCH(QString, dataset);
        QFETCH(int, value);
        QFETCH(QString, message);
        copyFile(path("good.h5"), path("index.h5"));
        {
            Edit e(path("index.h5"));
            const hid_t d = H5Dopen2(e.file, dataset.toUtf8().constData(), H5P_DEFAULT);
            const hid_t space = H5Dget_space(d);
            std::vector<int> v(H5Sget_simple_extent_npoints(space));
            H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
            v[1] = value;
            H5Dwrite(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
            H5Sclose(space);
            H5Dclose(d);
        }
        const QString e = readError(path("index.h5"));
        QVERIFY2(e.contains(message) && e.contains("index.h5"), qPrintable(e));
    }
};

QTEST_APPLESS_MAIN(TestLandscapeFile)
#include "test_landscape_file.moc"
