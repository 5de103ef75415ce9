// The trajectory file (core/io/TrajectoryFile): exact round trips of real strain runs in both
// precisions, the H5MD structure other readers rely on (checked with the HDF5 C API alone), every
// kind of bad input, and the no-partial-file guarantee of the writer.
#include "Error.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "generation/JammingGenerator.hpp"
#include "io/H5mdFile.hpp"
#include "io/Hdf5Handles.hpp"
#include "io/TrajectoryFile.hpp"
#include "protocols/QuasistaticProtocol.hpp"
#include "protocols/StrainRun.hpp"

#include "FileChecks.hpp"
#include "Hdf5Editing.hpp"

#include <QTemporaryDir>
#include <QtTest>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <random>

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

// ---- the runs --------------------------------------------------------------------------------

struct Case {
    ProtocolSpec spec;
    RunSettings settings;
};

/// Polydispersity strain at fixed phi of the 16-disk crystal: eta grows from 0, so the diameters
/// change from frame to frame while the box stays.
Case polyCase() {
    Case c;
    c.spec.protocol = Protocol::Polydispersity;
    c.settings.target = 0.05;
    c.settings.step = 0.01;
    return c;
}

/// Shear at fixed pressure: gamma and the box area change from frame to frame. Of a jammed
/// disordered packing: the perfect crystal does not take a sheared fixed-pressure step (the
/// minimizer stops at its iteration limit on the first one).
Case shearCase() {
    Case c;
    c.spec.protocol = Protocol::Shear;
    c.spec.ensemble = Ensemble::FixedPressure;
    c.spec.targetPressure = 1e-3;
    c.settings.target = 0.02;
    c.settings.step = 0.005;
    return c;
}

Case caseNamed(const QString& name) {
    return name == "poly" ? polyCase() : shearCase();
}

/// The initial packing of a case: the default 16-disk crystal for poly, a jammed 16-disk packing
/// (p = 1e-3, the one of the protocol tests) for shear.
template <class Real>
Packing<Real> initialOf(const QString& name) {
    if (name == "poly")
        return hexagonalCrystal<Real>(CrystalSpec{});
    JammingSpec j;
    j.n = 16;
    j.pressure = 1e-3;
    j.seed = 5;
    return generateJammed<Real>(j).packing;
}

/// The run of a case, computed once per precision and case.
template <class Real>
const RunResult<Real>& runOf(const QString& name) {
    static std::map<QString, RunResult<Real>> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        const Case c = caseNamed(name);
        QuasistaticProtocol<Real> proto(initialOf<Real>(name), c.spec);
        it = cache.emplace(name, runStrain(proto, c.settings)).first;
    }
    return it->second;
}

// ---- comparing -------------------------------------------------------------------------------

/// Equal bit for bit: == and the same sign (two NaNs from the same computation count as equal).
template <class Real>
bool same(Real x, Real y) {
    return (x == y && std::signbit(x) == std::signbit(y)) || (std::isnan(x) && std::isnan(y));
}

/// The first difference between what was read and the run that was written, or "".
template <class Real>
QString difference(const Trajectory<Real>& t, const ProtocolSpec& spec,
                   const RunResult<Real>& run) {
    if (t.protocol != spec.protocol || t.ensemble != spec.ensemble ||
        !same(t.targetPressure, spec.targetPressure))
        return "protocol, ensemble or target pressure";
    if (t.frames.size() != run.states.size() || t.observables.size() != run.records.size())
        return QString("%1 frames and %2 observables read, %3 states written")
            .arg(t.frames.size())
            .arg(t.observables.size())
            .arg(run.states.size());
    auto real = [](const QString& what, std::size_t k, auto x, auto y) {
        return same(x, y) ? QString()
                          : QString("frame %1: %2: %3 vs %4")
                                .arg(k)
                                .arg(what, QString::fromStdString(digits(x)),
                                     QString::fromStdString(digits(y)));
    };
    for (std::size_t k = 0; k < t.frames.size(); ++k) {
        const Packing<Real>& a = t.frames[k];
        const Packing<Real>& b = run.states[k];
        for (const QString& s :
             {real("Lx", k, a.box.Lx, b.box.Lx), real("Ly", k, a.box.Ly, b.box.Ly),
              real("gamma", k, a.box.gamma, b.box.gamma), real("eta", k, a.eta, b.eta),
              real("meanDiameter", k, a.meanDiameter, b.meanDiameter),
              real("alpha", k, a.alpha, b.alpha)})
            if (!s.isEmpty())
                return s;
        if (a.seed != b.seed)
            return QString("frame %1: seed").arg(k);
        if (a.size() != b.size() || a.positions.size() != b.positions.size())
            return QString("frame %1: N %2 vs %3").arg(k).arg(a.size()).arg(b.size());
        for (Eigen::Index i = 0; i < a.positions.size(); ++i)
            if (const QString s =
                    real(QString("position %1").arg(i), k, a.positions[i], b.positions[i]);
                !s.isEmpty())
                return s;
        for (Eigen::Index i = 0; i < a.delta.size(); ++i)
            if (const QString s = real(QString("delta %1").arg(i), k, a.delta[i], b.delta[i]);
                !s.isEmpty())
                return s;

        const StateRecord<Real>& r = t.observables[k];
        const StateRecord<Real>& q = run.records[k];
        for (const QString& s :
             {real("strain", k, r.strain, q.strain), real("energy", k, r.energy, q.energy),
              real("potentialEnergy", k, r.potentialEnergy, q.potentialEnergy),
              real("pressure", k, r.pressure, q.pressure), real("phi", k, r.phi, q.phi),
              real("area", k, r.area, q.area), real("stress", k, r.stress, q.stress),
              real("modulus", k, r.modulus, q.modulus),
              real("modulusAffine", k, r.modulusAffine, q.modulusAffine), real("z", k, r.z, q.z),
              real("gradient", k, r.gradient, q.gradient)})
            if (!s.isEmpty())
                return s;
        if (r.contacts != q.contacts || r.contactsIso != q.contactsIso || r.rattlers != q.rattlers)
            return QString("frame %1: contact counts").arg(k);
        if (r.network != q.network)
            return QString("frame %1: network %2 vs %3")
                .arg(k)
                .arg(QString::fromStdString(r.network), QString::fromStdString(q.network));
    }
    return {};
}

#define COMPARE_TRAJECTORY(t, spec, run)                                                           \
    do {                                                                                           \
        const QString diff_ = difference(t, spec, run);                                            \
        QVERIFY2(diff_.isEmpty(), qPrintable(diff_));                                              \
    } while (false)

// ---- the structure, with the HDF5 C API only ---------------------------------------------------

struct Extent {
    std::vector<hsize_t> dims, maxDims;
};

Extent extentOf(hid_t dataset) {
    const hdf5::Dataspace space(H5Dget_space(dataset), "space");
    const int rank = H5Sget_simple_extent_ndims(space);
    Extent e{std::vector<hsize_t>(std::max(rank, 0)), std::vector<hsize_t>(std::max(rank, 0))};
    if (rank > 0)
        H5Sget_simple_extent_dims(space, e.dims.data(), e.maxDims.data());
    return e;
}

QString shapeText(const std::vector<hsize_t>& dims) {
    QStringList parts;
    for (hsize_t d : dims)
        parts << (d == H5S_UNLIMITED ? QString("unlimited") : QString::number(d));
    return "[" + parts.join(", ") + "]";
}

/// The first structural problem of a trajectory of F frames of N disks stored with the native
/// type real, or "".
QString structureProblem(const std::string& path, hsize_t F, hsize_t N, hid_t real) {
    const hdf5::QuietErrors quiet;
    const hdf5::File f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
    auto isGroup = [&](const std::string& name) {
        return H5Lexists(f, name.c_str(), H5P_DEFAULT) > 0 &&
               hdf5::objectType(f, name) == H5O_TYPE_GROUP;
    };
    // A dataset of the given shape, its first dimension unlimited if it is time-dependent, of the
    // given type (or of the class if type < 0).
    auto dataset = [&](const std::string& name, const std::vector<hsize_t>& dims, bool series,
                       hid_t type, H5T_class_t cls) -> QString {
        const QString q = QString::fromStdString(name);
        if (H5Lexists(f, name.c_str(), H5P_DEFAULT) <= 0 ||
            hdf5::objectType(f, name) != H5O_TYPE_DATASET)
            return "no dataset " + q;
        const hdf5::Dataset d = hdf5::openDataset(f, name);
        const Extent e = extentOf(d);
        if (e.dims != dims)
            return q + " has shape " + shapeText(e.dims) + ", expected " + shapeText(dims);
        if (series && e.maxDims[0] != H5S_UNLIMITED)
            return q + " is not extensible in time: maximum shape " + shapeText(e.maxDims);
        if (!series && e.maxDims != e.dims)
            return q + " should not be extensible";
        const hdf5::Datatype t(H5Dget_type(d), "type");
        if (type >= 0 && H5Tequal(t, type) <= 0)
            return q + " is not stored with the expected native type";
        if (type < 0 && H5Tget_class(t) != cls)
            return q + " has the wrong type class";
        return {};
    };
    // A time-dependent element: step (int), time (real) and value.
    auto element = [&](const std::string& name, std::vector<hsize_t> frameDims, hid_t type,
                       H5T_class_t cls = H5T_FLOAT) -> QString {
        if (!isGroup(name))
            return "no group " + QString::fromStdString(name);
        frameDims.insert(frameDims.begin(), F);
        for (const QString& s : {dataset(name + "/step", {F}, true, H5T_NATIVE_INT, H5T_INTEGER),
                                 dataset(name + "/time", {F}, true, real, H5T_FLOAT),
                                 dataset(name + "/value", frameDims, true, type, cls)})
            if (!s.isEmpty())
                return s;
        return {};
    };
    auto attribute = [&](const std::string& object, const std::string& name,
                         H5T_class_t cls) -> QString {
        const hdf5::Group g = hdf5::openGroup(f, object);
        const QString q = QString::fromStdString(object + "/" + name);
        if (H5Aexists(g, name.c_str()) <= 0)
            return "no attribute " + q;
        const hdf5::Attribute a = hdf5::openAttribute(g, name);
        if (hdf5::typeClass(a, true) != cls)
            return q + " has the wrong type class";
        return {};
    };

    for (const char* g : {"h5md", "h5md/author", "h5md/creator", "particles", "particles/all",
                          "particles/all/box", "observables", "parameters"})
        if (!isGroup(g))
            return QString("no group %1").arg(g);
    {
        const hdf5::Group h5md = hdf5::openGroup(f, "h5md");
        const auto version = hdf5::readAttribute<int>(hdf5::openAttribute(h5md, "version"), "v");
        if (version != std::vector<int>{1, 1})
            return "h5md/version is not [1, 1]";
        const hdf5::Group creator = hdf5::openGroup(f, "h5md/creator");
        if (hdf5::readStringAttribute(hdf5::openAttribute(creator, "name"), "name") !=
            std::vector<std::string>{"Jamscope"})
            return "h5md/creator/name is not Jamscope";
    }
    {
        const hdf5::Group box = hdf5::openGroup(f, "particles/all/box");
        if (hdf5::readAttribute<int>(hdf5::openAttribute(box, "dimension"), "d") !=
            std::vector<int>{2})
            return "box/dimension is not 2";
        if (hdf5::readStringAttribute(hdf5::openAttribute(box, "boundary"), "b") !=
            std::vector<std::string>{"periodic", "periodic"})
            return "box/boundary is not periodic";
    }
    std::vector<QString> problems = {
        element("particles/all/position", {N, 2}, real),
        element("particles/all/box/edges", {2, 2}, real),
        element("particles/all/diameter", {N}, real),
        dataset("particles/all/delta", {N}, false, real, H5T_FLOAT),
        element("observables/strain", {}, H5T_NATIVE_DOUBLE),
        element("observables/z", {}, H5T_NATIVE_DOUBLE),
        element("observables/network", {}, -1, H5T_STRING),
    };
    for (const char* name : {"energy", "potential_energy", "pressure", "phi", "area", "stress",
                             "modulus", "modulus_affine", "force_balance", "eta", "gamma"})
        problems.push_back(element(std::string("observables/") + name, {}, real));
    for (const char* name : {"contacts", "contacts_iso", "rattlers"})
        problems.push_back(element(std::string("observables/") + name, {}, H5T_NATIVE_INT));
    for (const char* name : {"protocol", "ensemble", "strain_name", "precision"})
        problems.push_back(attribute("parameters", name, H5T_STRING));
    for (const char* name : {"target_pressure", "alpha", "mean_diameter"})
        problems.push_back(attribute("parameters", name, H5T_FLOAT));
    problems.push_back(attribute("parameters", "seed", H5T_INTEGER));
    for (const QString& s : problems)
        if (!s.isEmpty())
            return s;
    // step counts the frames.
    const auto step =
        hdf5::readDataset<int>(hdf5::openDataset(f, "particles/all/position/step"), "step");
    for (hsize_t k = 0; k < F; ++k)
        if (step[k] != static_cast<int>(k))
            return QString("step[%1] = %2").arg(k).arg(step[k]);
    return {};
}

} // namespace

class TestTrajectory : public QObject {
    Q_OBJECT

    /// Runs the body of a data-driven test for the row's precision and case.
    template <class F>
    void forRow(F&& f) {
        QFETCH(bool, longDouble);
        QFETCH(QString, run);
        if (longDouble)
            f(static_cast<long double>(0), run);
        else
            f(0.0, run);
    }
    void rows() {
        QTest::addColumn<bool>("longDouble");
        QTest::addColumn<QString>("run");
        for (const char* run : {"poly", "shear"}) {
            QTest::newRow(qPrintable(QString("%1, double").arg(run))) << false << QString(run);
            QTest::newRow(qPrintable(QString("%1, long double").arg(run))) << true << QString(run);
        }
    }

    QTemporaryDir dir_;
    std::string file(const char* name) const { return dir_.filePath(name).toStdString(); }

    /// The double poly trajectory in t.h5, and its run.
    const RunResult<double>& writeSample() {
        const RunResult<double>& run = runOf<double>("poly");
        writeTrajectory(file("t.h5"), polyCase().spec, run);
        return run;
    }

private slots:
    void initTestCase() {
        // The file records its author: fix it, so the bytes (and where corruptAnywhere hits them)
        // do not depend on who runs the tests.
        qputenv("USER", "jamscope-test");
        qputenv("LOGNAME", "jamscope-test");
    }
    void init() { QVERIFY(dir_.isValid()); }
    void cleanup() {
        for (const QString& f : entries(dir_))
            QFile::remove(dir_.filePath(f));
    }

    /// The runs are what the round trip claims to test: several frames, each changing what the
    /// protocol changes, all converged.
    void runsAreDemanding_data() { rows(); }
    void runsAreDemanding() {
        forRow([&](auto zero, const QString& name) {
            using Real = decltype(zero);
            const RunResult<Real>& run = runOf<Real>(name);
            QVERIFY2(run.stopReason.empty(), run.stopReason.c_str());
            QVERIFY(run.records.size() >= 5);
            QCOMPARE(run.records.size(), run.states.size());
            const Packing<Real>& a = run.states.front();
            const Packing<Real>& b = run.states.back();
            if (name == "poly") {
                QVERIFY(a.eta == 0 && b.eta > Real(0.049));
            } else {
                QVERIFY(a.box.gamma == 0 && b.box.gamma > Real(0.019));
                QVERIFY(a.box.area() != b.box.area());
                QVERIFY(a.eta == b.eta);
            }
            for (std::size_t k = 1; k < run.records.size(); ++k)
                QVERIFY(run.records[k].strain > run.records[k - 1].strain);
            QVERIFY(a.positions != b.positions);
        });
    }

    void roundTrip_data() { rows(); }
    void roundTrip() {
        forRow([&](auto zero, const QString& name) {
            using Real = decltype(zero);
            const Case c = caseNamed(name);
            const RunResult<Real>& run = runOf<Real>(name);
            writeTrajectory(file("t.h5"), c.spec, run);
            QCOMPARE(entries(dir_), QStringList{"t.h5"});
            QVERIFY(trajectoryPrecision(file("t.h5")) == precisionOf<Real>());
            const Trajectory<Real> t = readTrajectory<Real>(file("t.h5"));
            QCOMPARE(t.frames.size(), run.records.size());
            COMPARE_TRAJECTORY(t, c.spec, run);
        });
    }

    void structure_data() { rows(); }
    void structure() {
        forRow([&](auto zero, const QString& name) {
            using Real = decltype(zero);
            const RunResult<Real>& run = runOf<Real>(name);
            writeTrajectory(file("t.h5"), caseNamed(name).spec, run);
            const QString problem = structureProblem(
                file("t.h5"), run.records.size(), run.states[0].size(), hdf5::nativeType<Real>());
            QVERIFY2(problem.isEmpty(), qPrintable(problem));

            // The parameters and the time axis say what was strained.
            const hdf5::File f(H5Fopen(file("t.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
            const hdf5::Group par = hdf5::openGroup(f, "parameters");
            auto text = [&](const char* a) {
                return hdf5::readStringAttribute(hdf5::openAttribute(par, a), a).at(0);
            };
            QCOMPARE(text("protocol"), std::string(name == "poly" ? "poly" : "shear"));
            QCOMPARE(text("ensemble"), std::string(name == "poly" ? "phi" : "pressure"));
            QCOMPARE(text("strain_name"), std::string(name == "poly" ? "eta" : "gamma"));
            QCOMPARE(text("precision"), toString(precisionOf<Real>()));
            const auto time =
                hdf5::readDataset<Real>(hdf5::openDataset(f, "observables/energy/time"), "time");
            for (std::size_t k = 0; k < run.states.size(); ++k)
                QVERIFY(time[k] == (name == "poly" ? run.states[k].eta : run.states[k].box.gamma));
            const auto edges = hdf5::readDataset<Real>(
                hdf5::openDataset(f, "particles/all/box/edges/value"), "edges");
            const Box<Real>& last = run.states.back().box;
            const std::size_t e = 4 * (run.states.size() - 1);
            QVERIFY(edges[e] == last.Lx && edges[e + 1] == 0 &&
                    edges[e + 2] == last.gamma * last.Lx && edges[e + 3] == last.Ly);
        });
    }

    void deterministic() {
        writeSample();
        const std::string first = readText(file("t.h5"));
        writeSample();
        QVERIFY(readText(file("t.h5")) == first);
        // Not bloated by the in-memory file's growth steps: the bulk is positions and diameters.
        const RunResult<double>& run = runOf<double>("poly");
        const std::size_t bulk = run.states.size() * run.states[0].size() * 3 * sizeof(double);
        QVERIFY2(first.size() < bulk + 200000, qPrintable(QString::number(first.size())));
    }

    void otherPrecision() {
        const RunResult<long double>& run = runOf<long double>("shear");
        writeTrajectory(file("t.h5"), shearCase().spec, run);
        const Trajectory<double> t = readTrajectory<double>(file("t.h5"));
        QCOMPARE(t.frames.size(), run.states.size());
        for (std::size_t k = 0; k < t.frames.size(); ++k) {
            const Packing<double> expected = convertPacking<double>(run.states[k]);
            QVERIFY(t.frames[k].positions == expected.positions);
            QVERIFY(t.frames[k].box == expected.box);
            QVERIFY(t.observables[k].energy == static_cast<double>(run.records[k].energy));
            QVERIFY(t.observables[k].strain == run.records[k].strain);
            QCOMPARE(t.observables[k].network, run.records[k].network);
        }
    }

    // ---- bad input --------------------------------------------------------------------------

    void garbageFiles() {
        std::string garbage;
        std::mt19937 rng(7);
        for (int i = 0; i < 4096; ++i)
            garbage += static_cast<char>(rng() & 0xff);
        writeText(file("g.h5"), garbage);
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("g.h5")), "not an HDF5 file",
                          "g.h5");
        EXPECT_THROW_WITH(BadInput, trajectoryPrecision(file("g.h5")), "not an HDF5 file");
        writeText(file("e.h5"), "");
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("e.h5")), "not an HDF5 file");
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("absent.h5")), "no such file");
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(dir_.path().toStdString()), "directory");
    }

    void truncated() {
        const RunResult<long double>& run = runOf<long double>("poly");
        writeTrajectory(file("t.h5"), polyCase().spec, run);
        fs::resize_file(file("t.h5"), fs::file_size(file("t.h5")) / 2);
        EXPECT_THROW_WITH(BadInput, readTrajectory<long double>(file("t.h5")), "truncated", "t.h5");
        EXPECT_THROW_WITH(BadInput, trajectoryPrecision(file("t.h5")), "truncated");
    }

    void corruptSuperblock() {
        writeSample();
        std::string bytes = readText(file("t.h5"));
        for (std::size_t i = 8; i < 96; ++i)
            bytes[i] = static_cast<char>(0xA5 ^ i);
        writeText(file("t.h5"), bytes);
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "t.h5");
    }

    /// Damaged bytes anywhere: the reader either notices (BadInput) or, where only raw numbers
    /// were hit, returns frames that still pass validation; it never throws anything else.
    void corruptAnywhere() {
        writeSample();
        const std::string good = readText(file("t.h5"));
        std::mt19937_64 rng(2024);
        int noticed = 0;
        for (int trial = 0; trial < 60; ++trial) {
            std::string bytes = good;
            const std::size_t at = 96 + rng() % (bytes.size() - 160);
            for (std::size_t i = at; i < at + 64; ++i)
                bytes[i] = static_cast<char>(rng() & 0xff);
            writeText(file("c.h5"), bytes);
            try {
                readTrajectory<double>(file("c.h5"));
            } catch (const BadInput& e) {
                ++noticed;
                QVERIFY2(QString(e.what()).contains("c.h5"), e.what());
            }
        }
        QVERIFY(noticed > 0);
    }

    void packingIsNotATrajectory() {
        writeH5md(file("p.h5"), runOf<double>("poly").states.back());
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("p.h5")),
                          "this is a packing, not a trajectory", "p.h5");
        EXPECT_THROW_WITH(BadInput, trajectoryPrecision(file("p.h5")), "packing, not a trajectory");
        // And the other way round: the packing reader refuses a trajectory.
        writeSample();
        EXPECT_THROW_WITH(BadInput, readH5md<double>(file("t.h5")), "t.h5");
    }

    void missingItems_data() {
        QTest::addColumn<QString>("link");
        QTest::addColumn<QString>("word");
        const char* elements[] = {
            "particles/all/position", "particles/all/box/edges",   "particles/all/diameter",
            "observables/strain",     "observables/energy",        "observables/potential_energy",
            "observables/pressure",   "observables/phi",           "observables/area",
            "observables/stress",     "observables/modulus",       "observables/modulus_affine",
            "observables/z",          "observables/contacts",      "observables/contacts_iso",
            "observables/rattlers",   "observables/force_balance", "observables/eta",
            "observables/gamma",      "observables/network"};
        for (const char* e : elements)
            QTest::newRow(e) << e << QString("missing element '%1'").arg(e);
        for (const char* d : {"particles/all/position/step", "particles/all/position/time",
                              "particles/all/position/value", "observables/energy/step",
                              "observables/energy/time", "particles/all/diameter/value"})
            QTest::newRow(d) << d << QString("missing dataset '%1'").arg(d);
        QTest::newRow("delta") << "particles/all/delta"
                               << "missing dataset 'particles/all/delta'";
        for (const char* g :
             {"particles/all/box", "particles/all", "observables", "h5md", "parameters"})
            QTest::newRow(g) << g << QString("missing group '%1'").arg(g);
    }
    void missingItems() {
        QFETCH(QString, link);
        QFETCH(QString, word);
        writeSample();
        removeLink(file("t.h5"), link.toStdString());
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), word, "t.h5");
    }

    void missingAttributes_data() {
        QTest::addColumn<QString>("object");
        QTest::addColumn<QString>("name");
        for (const char* n : {"protocol", "ensemble", "target_pressure", "strain_name", "alpha",
                              "mean_diameter", "seed", "precision"})
            QTest::newRow(n) << "parameters" << n;
        QTest::newRow("version") << "h5md"
                                 << "version";
        QTest::newRow("dimension") << "particles/all/box"
                                   << "dimension";
        QTest::newRow("boundary") << "particles/all/box"
                                  << "boundary";
    }
    void missingAttributes() {
        QFETCH(QString, object);
        QFETCH(QString, name);
        writeSample();
        {
            const hdf5::File f = openForEditing(file("t.h5"));
            const hdf5::Group g = hdf5::openGroup(f, object.toStdString());
            hdf5::check(H5Adelete(g, name.toLatin1().constData()), "delete");
        }
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")),
                          "missing attribute '" + object + "/" + name + "'", "t.h5");
    }

    void inconsistentFrames() {
        const RunResult<double>& run = runOf<double>("poly");
        const hsize_t F = run.states.size(), N = run.states[0].size();

        // An observable one frame short.
        writeSample();
        replaceDataset<double>(file("t.h5"), "observables/energy/value",
                               std::vector<double>(F - 1, 1.0), {F - 1});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")),
                          "inconsistent frame count", "observables/energy");

        // A clock one frame long (the other elements keep their own link to the old step).
        writeSample();
        std::vector<int> step(F + 1);
        std::iota(step.begin(), step.end(), 0);
        replaceDataset<int>(file("t.h5"), "particles/all/position/step", step, {F + 1});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")),
                          "inconsistent frame count", "particles/all/position/step");

        // An element sampled at other steps.
        writeSample();
        std::vector<int> other(F);
        std::iota(other.begin(), other.end(), 10);
        replaceDataset<int>(file("t.h5"), "observables/pressure/step", other, {F});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "observables/pressure",
                          "step");

        // Diameters of N - 1 disks, delta of N + 1.
        writeSample();
        replaceDataset<double>(file("t.h5"), "particles/all/diameter/value",
                               std::vector<double>(F * (N - 1), 1.0), {F, N - 1});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "inconsistent N",
                          "diameter");
        writeSample();
        replaceDataset<double>(file("t.h5"), "particles/all/delta", std::vector<double>(N + 1, 0.0),
                               {N + 1});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "inconsistent N",
                          "delta");

        // Positions that are not F x N x 2.
        writeSample();
        replaceDataset<double>(file("t.h5"), "particles/all/position/value",
                               std::vector<double>(F * N * 3, 0.5), {F, N, 3});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "position", "shape");

        // No frames at all.
        writeSample();
        replaceDataset<int>(file("t.h5"), "particles/all/position/step", {}, {0});
        replaceDataset<double>(file("t.h5"), "particles/all/position/time", {}, {0});
        replaceDataset<double>(file("t.h5"), "particles/all/position/value", {}, {0, N, 2});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "no frames");
    }

    void badContents() {
        const RunResult<double>& run = runOf<double>("poly");
        const hsize_t F = run.states.size();

        // A time-dependent observable stored as a plain dataset.
        writeSample();
        replaceDataset<double>(file("t.h5"), "observables/energy", std::vector<double>(F, 1.0),
                               {F});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "observables/energy",
                          "time-dependent");

        // Counts that are not integers.
        writeSample();
        replaceDataset<double>(file("t.h5"), "observables/contacts/value",
                               std::vector<double>(F, 1.5), {F});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")),
                          "observables/contacts/value", "integers");

        // Edges that contradict gamma.
        writeSample();
        std::vector<double> edges(4 * F);
        for (hsize_t k = 0; k < F; ++k) {
            const Box<double>& b = run.states[k].box;
            const double e[4] = {b.Lx, 0, 0.25 * b.Lx, b.Ly};
            std::copy_n(e, 4, edges.begin() + 4 * k);
        }
        replaceDataset<double>(file("t.h5"), "particles/all/box/edges/value", edges, {F, 2, 2});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "edges", "gamma");

        // Diameters that contradict delta and eta.
        writeSample();
        const hsize_t N = run.states[0].size();
        replaceDataset<double>(file("t.h5"), "particles/all/diameter/value",
                               std::vector<double>(F * N, 1.0), {F, N});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "diameter", "disagrees");

        // A non-finite position.
        writeSample();
        std::vector<double> pos;
        for (const auto& p : run.states)
            pos.insert(pos.end(), p.positions.data(), p.positions.data() + p.positions.size());
        pos[2 * N + 5] = std::numeric_limits<double>::quiet_NaN();
        replaceDataset<double>(file("t.h5"), "particles/all/position/value", pos, {F, N, 2});
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "frame 1", "finite");

        // Parameters nobody knows, or that contradict each other.
        writeSample();
        replaceParameter<std::string>(file("t.h5"), "protocol", "twist");
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "parameters/protocol",
                          "twist");
        writeSample();
        replaceParameter<std::string>(file("t.h5"), "ensemble", "volume");
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "parameters/ensemble");
        writeSample();
        replaceParameter<std::string>(file("t.h5"), "strain_name", "gamma");
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "strain_name", "eta");
        writeSample();
        replaceParameter<std::string>(file("t.h5"), "precision", "quad");
        EXPECT_THROW_WITH(BadInput, trajectoryPrecision(file("t.h5")), "precision", "quad");
        writeSample();
        replaceParameter<std::string>(file("t.h5"), "ensemble",
                                      "pressure"); // with target_pressure 0
        EXPECT_THROW_WITH(BadInput, readTrajectory<double>(file("t.h5")), "pressure");
    }

    /// A network written by another tool as variable-length strings reads the same.
    void variableLengthNetwork() {
        const RunResult<double>& run = writeSample();
        {
            const hdf5::File f = openForEditing(file("t.h5"));
            hdf5::check(H5Ldelete(f, "observables/network/value", H5P_DEFAULT), "delete");
            hdf5::Datatype t(H5Tcopy(H5T_C_S1), "type");
            hdf5::check(H5Tset_size(t, H5T_VARIABLE), "size");
            std::vector<const char*> ptrs;
            for (const auto& r : run.records)
                ptrs.push_back(r.network.c_str());
            const hdf5::Dataspace space = hdf5::makeSpace({ptrs.size()});
            const hdf5::Dataset d(H5Dcreate2(f, "observables/network/value", t, space, H5P_DEFAULT,
                                             H5P_DEFAULT, H5P_DEFAULT),
                                  "create");
            hdf5::check(H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), "write");
        }
        COMPARE_TRAJECTORY(readTrajectory<double>(file("t.h5")), polyCase().spec, run);
    }

    // ---- writing ----------------------------------------------------------------------------

    void refusesBadRuns() {
        const ProtocolSpec spec = polyCase().spec;
        RunResult<double> run = runOf<double>("poly");
        run.records.pop_back();
        EXPECT_THROW_WITH(BadInput, writeTrajectory(file("t.h5"), spec, run), "t.h5", "records",
                          "states");

        run = runOf<double>("poly");
        Packing<double>& p = run.states[2];
        p.delta.conservativeResize(p.size() - 1);
        p.positions.conservativeResize(2 * p.size());
        p.validate();
        EXPECT_THROW_WITH(BadInput, writeTrajectory(file("t.h5"), spec, run), "state 2", "N");

        run = runOf<double>("poly");
        run.states[1].alpha = 2.5;
        EXPECT_THROW_WITH(BadInput, writeTrajectory(file("t.h5"), spec, run), "state 1");

        run = runOf<double>("poly");
        run.states[3].positions[0] = std::numeric_limits<double>::infinity();
        EXPECT_THROW_WITH(BadInput, writeTrajectory(file("t.h5"), spec, run), "state 3");

        EXPECT_THROW_WITH(BadInput, writeTrajectory(file("t.h5"), spec, RunResult<double>{}),
                          "no states");

        ProtocolSpec pressureWithout = spec;
        pressureWithout.ensemble = Ensemble::FixedPressure;
        EXPECT_THROW_WITH(BadInput,
                          writeTrajectory(file("t.h5"), pressureWithout, runOf<double>("poly")),
                          "pressure");
        QVERIFY(entries(dir_).isEmpty());
    }

    void writeIntoMissingDirectory() {
        const std::string path = file("no/such/dir/t.h5");
        EXPECT_THROW_WITH(IoError, writeTrajectory(path, polyCase().spec, runOf<double>("poly")),
                          "no/such/dir/t.h5", "No such file");
        QVERIFY(!fs::exists(file("no")));
        QVERIFY(entries(dir_).isEmpty());
    }

    void overwriteReplacesWhole() {
        writeText(file("t.h5"), std::string(1 << 20, 'x'));
        const RunResult<double>& run = writeSample();
        QCOMPARE(entries(dir_), QStringList{"t.h5"});
        COMPARE_TRAJECTORY(readTrajectory<double>(file("t.h5")), polyCase().spec, run);
    }
};

QTEST_APPLESS_MAIN(TestTrajectory)
#include "test_trajectory.moc"
