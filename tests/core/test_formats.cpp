// Trajectories read back everywhere (issue 9, data files): any frame of an H5MD trajectory, the
// run's events stored in it (also by the app's Save session), the multi-frame extended XYZ and
// CSV exports, and readPacking choosing a frame of every kind of file.
#include "FileChecks.hpp"
#include "ProtocolFixtures.hpp"
#include "io/CsvFile.hpp"
#include "io/ExtendedXyzFile.hpp"
#include "io/ExtendedXyzTrajectory.hpp"
#include "io/Hdf5Handles.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include "session/Session.hpp"
#include "session/StoredFrame.hpp"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>

using namespace jamscope;

namespace {

using fixtures::Real;

/// Shear at fixed phi of the 16-disk packing through its jump near gamma = 0.0046
/// (ProtocolFixtures.hpp): 7 frames and one event.
struct ShearRun {
    ProtocolSpec spec = fixtures::spec(Protocol::Shear, Ensemble::FixedPhi);
    RunResult<Real> run;
};

const ShearRun& shearRun() {
    static const ShearRun r = [] {
        ShearRun s;
        QuasistaticProtocol<Real> protocol(fixtures::jammed(1e-3), s.spec);
        s.run = runStrain(protocol, fixtures::run(0.006, 0.001));
        return s;
    }();
    return r;
}

/// The same event, field by field ("" when equal).
QString eventDifference(const ContactChange& a, const ContactChange& b) {
    auto samePairs = [](const std::vector<PairImage>& x, const std::vector<PairImage>& y) {
        return x == y;
    };
    if (a.strain != b.strain || a.bracketLow != b.bracketLow || a.bracketHigh != b.bracketHigh)
        return "strain or bracket";
    if (a.type != b.type || a.stepIndex != b.stepIndex)
        return "type or step";
    if (a.dEnergy != b.dEnergy || a.dModulus != b.dModulus ||
        a.displacementExcess != b.displacementExcess)
        return "dU, dG or the displacement excess";
    if (!samePairs(a.added, b.added) || !samePairs(a.removed, b.removed))
        return "the pairs";
    return {};
}

/// key=value pairs of an extended XYZ comment line (values bare or "quoted").
std::map<std::string, std::string> commentKeys(const std::string& line) {
    std::map<std::string, std::string> keys;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && line[i] == ' ')
            ++i;
        const std::size_t eq = line.find('=', i);
        if (eq == std::string::npos)
            break;
        const std::string key = line.substr(i, eq - i);
        std::size_t end;
        std::string value;
        if (line[eq + 1] == '"') {
            end = line.find('"', eq + 2);
            value = line.substr(eq + 2, end - eq - 2);
            ++end;
        } else {
            end = std::min(line.find(' ', eq), line.size());
            value = line.substr(eq + 1, end - eq - 1);
        }
        if (!keys.emplace(key, value).second)
            keys["<duplicate>"] = key;
        i = end;
    }
    return keys;
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

std::vector<std::string> splitCells(const std::string& line) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = line.find(',', start);
        out.push_back(line.substr(start, end == std::string::npos ? end : end - start));
        if (end == std::string::npos)
            return out;
        start = end + 1;
    }
}

template <class T>
T parsed(const std::string& s) {
    T v{};
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        qFatal("not a number: '%s'", s.c_str());
    return v;
}

} // namespace

class TestFormats : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string file(const char* name) const { return dir_.filePath(name).toStdString(); }
    /// The shear run written as a trajectory and read back.
    Trajectory<Real> written() const {
        writeTrajectory(file("t.h5"), shearRun().spec, shearRun().run);
        return readTrajectory<Real>(file("t.h5"));
    }

private slots:
    void theRunHasAnEvent() {
        const ShearRun& s = shearRun();
        QCOMPARE(s.run.states.size(), std::size_t(7));
        QCOMPARE(s.run.events.size(), std::size_t(1));
        QVERIFY(s.run.events[0].type == ChangeType::Jump);
    }

    // H5MD trajectory -> frame K identical to the state written, K from either end.
    void trajectoryFrameIsTheStateWritten() {
        const ShearRun& s = shearRun();
        writeTrajectory(file("t.h5"), s.spec, s.run);
        QVERIFY(isTrajectoryFile(file("t.h5")));
        const long count = static_cast<long>(s.run.states.size());
        for (long k : {0L, 3L, count - 1, -1L, -count}) {
            const auto& state = s.run.states[static_cast<std::size_t>(k < 0 ? count + k : k)];
            COMPARE_PACKINGS(readTrajectoryFrame<Real>(file("t.h5"), k), state);
            PackingReadOptions o;
            o.frame = k;
            COMPARE_PACKINGS(readPacking<Real>(file("t.h5"), o), state);
        }
        // The default is the last frame; the packing file of a state is not a trajectory.
        COMPARE_PACKINGS(readPacking<Real>(file("t.h5")), s.run.states.back());
        writePacking(file("p.h5"), s.run.states[2]);
        QVERIFY(!isTrajectoryFile(file("p.h5")));
        COMPARE_PACKINGS(readPacking<Real>(file("p.h5")), s.run.states[2]);
    }

    void frameOutOfRangeSaysTheRange() {
        const ShearRun& s = shearRun();
        writeTrajectory(file("t.h5"), s.spec, s.run);
        for (long k : {7L, -8L, 1000000L})
            EXPECT_THROW_WITH(BadInput, readTrajectoryFrame<Real>(file("t.h5"), k),
                              "no frame " + QString::number(k), "7 frames", "0 to 6", "-7 to -1",
                              "t.h5");
        PackingReadOptions o;
        o.frame = 1;
        writePacking(file("p.h5"), s.run.states[2]);
        EXPECT_THROW_WITH(BadInput, readPacking<Real>(file("p.h5"), o), "no frame 1",
                          "1 frame (0 to 0");
    }

    // The events are stored with the trajectory and read back field by field.
    void eventsRoundTrip() {
        const ShearRun& s = shearRun();
        const Trajectory<Real> t = written();
        QVERIFY(t.hasEvents);
        QCOMPARE(t.events.size(), s.run.events.size());
        for (std::size_t k = 0; k < t.events.size(); ++k)
            QVERIFY2(eventDifference(t.events[k], s.run.events[k]).isEmpty(),
                     qPrintable(eventDifference(t.events[k], s.run.events[k])));
        // The frame the app shows for a step carries the events found in it.
        const int step = t.events[0].stepIndex;
        QCOMPARE(trajectoryFrame(t, static_cast<std::size_t>(step)).events.size(), std::size_t(1));
        QCOMPARE(trajectoryFrame(t, static_cast<std::size_t>(step - 1)).events.size(),
                 std::size_t(0));
        // In double the same.
        RunResult<double> d;
        for (const auto& p : s.run.states)
            d.states.push_back(convertPacking<double>(p));
        d.records.resize(d.states.size());
        d.events = s.run.events;
        writeTrajectory(file("d.h5"), s.spec, d);
        QCOMPARE(readTrajectory<double>(file("d.h5")).events.size(), std::size_t(1));
    }

    // A run without events stores that none happened; a file written before events were stored
    // (no /events group) reads with hasEvents false.
    void noEventsAndOldFiles() {
        const ShearRun& s = shearRun();
        RunResult<Real> quiet = s.run;
        quiet.events.clear();
        writeTrajectory(file("q.h5"), s.spec, quiet);
        Trajectory<Real> t = readTrajectory<Real>(file("q.h5"));
        QVERIFY(t.hasEvents && t.events.empty());
        {
            const hdf5::QuietErrors quietErrors;
            const hid_t f = H5Fopen(file("q.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
            QVERIFY(f >= 0);
            QVERIFY(H5Ldelete(f, "events", H5P_DEFAULT) >= 0);
            H5Fclose(f);
        }
        t = readTrajectory<Real>(file("q.h5"));
        QVERIFY(!t.hasEvents && t.events.empty());
        QCOMPARE(t.frames.size(), s.run.states.size());
    }

    // An interrupted run may hold an event of the step it did not finish: it reached no frame.
    void eventOfAnUnfinishedStepIsLeftOut() {
        const ShearRun& s = shearRun();
        RunResult<Real> cut = s.run;
        const int step = s.run.events[0].stepIndex;
        cut.states.resize(static_cast<std::size_t>(step));
        cut.records.resize(static_cast<std::size_t>(step));
        writeTrajectory(file("c.h5"), s.spec, cut);
        const Trajectory<Real> t = readTrajectory<Real>(file("c.h5"));
        QVERIFY(t.hasEvents && t.events.empty());
    }

    void badEventsAreRefused() {
        const ShearRun& s = shearRun();
        RunResult<Real> bad = s.run;
        bad.events[0].stepIndex = 0;
        EXPECT_THROW_WITH(BadInput, writeTrajectory(file("b.h5"), s.spec, bad), "event 0",
                          "before the first step");
        bad = s.run;
        bad.events[0].added.push_back({3, 16, 0, 0});
        EXPECT_THROW_WITH(BadInput, writeTrajectory(file("b.h5"), s.spec, bad), "event 0",
                          "outside 0 to 15");
        // Damaged in the file: a step beyond the frames, a disk beyond N, a wrong count.
        auto edit = [&](const char* dataset, int value, int row) {
            writeTrajectory(file("e.h5"), s.spec, s.run);
            const hdf5::QuietErrors quietErrors;
            const hid_t f = H5Fopen(file("e.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
            const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
            std::vector<int> v(static_cast<std::size_t>(
                H5Sget_simple_extent_npoints(hdf5::Dataspace(H5Dget_space(d), "space"))));
            H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
            v[static_cast<std::size_t>(row)] = value;
            H5Dwrite(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
            H5Dclose(d);
            H5Fclose(f);
        };
        edit("events/step", 7, 0);
        EXPECT_THROW_WITH(BadInput, readTrajectory<Real>(file("e.h5")), "e.h5", "event 0", "step 7",
                          "1 to 6");
        edit("events/added", 99, 1);
        EXPECT_THROW_WITH(BadInput, readTrajectory<Real>(file("e.h5")), "events/added", "disk 99");
        edit("events/added_count", 1000, 0);
        EXPECT_THROW_WITH(BadInput, readTrajectory<Real>(file("e.h5")), "events/added", "shape");
        edit("events/added_count", -1, 0);
        EXPECT_THROW_WITH(BadInput, readTrajectory<Real>(file("e.h5")), "negative pair count");
    }

    // The app's Save session writes the events of the steps it keeps, numbered by their frames.
    void savedSessionKeepsItsEvents() {
        SessionSettings settings;
        settings.spec = fixtures::spec(Protocol::Shear, Ensemble::FixedPhi);
        settings.step = 1e-3;
        settings.content.motion = false;
        settings.precision = Precision::LongDouble;
        auto session = Session::create(fixtures::jammed(1e-3), settings);
        QVERIFY(session->advance(0.003, nullptr, {}).empty());
        QVERIFY(session->advance(0.006, nullptr, {}).empty()); // a second advance: steps renumber
        session->saveTrajectory(file("s.h5"));
        const Trajectory<Real> t = readTrajectory<Real>(file("s.h5"));
        QCOMPARE(t.frames.size(), std::size_t(7));
        QCOMPARE(t.events.size(), std::size_t(1));
        const ContactChange& e = t.events[0];
        // The event lies between its step's two frames, and the network changed there.
        const std::size_t k = static_cast<std::size_t>(e.stepIndex);
        QVERIFY(t.observables[k - 1].strain < e.strain && e.strain < t.observables[k].strain);
        QVERIFY(t.observables[k - 1].network != t.observables[k].network);
    }

    // ---- multi-frame extended XYZ ---------------------------------------------------------------

    void multiFrameXyzRoundTrip() {
        const Trajectory<Real> t = written();
        writeExtendedXyzTrajectory(file("t.xyz"), t);
        QCOMPARE(extendedXyzFrameCount(file("t.xyz")), t.frames.size());
        for (long k = 0; k < static_cast<long>(t.frames.size()); ++k) {
            COMPARE_PACKINGS(readExtendedXyzFrame<Real>(file("t.xyz"), k),
                             t.frames[static_cast<std::size_t>(k)]);
            PackingReadOptions o;
            o.frame = k - static_cast<long>(t.frames.size());
            COMPARE_PACKINGS(readPacking<Real>(file("t.xyz"), o),
                             t.frames[static_cast<std::size_t>(k)]);
        }
        // In double, rounded once.
        COMPARE_PACKINGS(readExtendedXyzFrame<double>(file("t.xyz"), 2),
                         convertPacking<double>(t.frames[2]));
        EXPECT_THROW_WITH(BadInput, readExtendedXyzFrame<Real>(file("t.xyz"), 7), "no frame 7",
                          "7 frames");
    }

    // Each frame's comment line: the single-frame keys, the strain and the observables, every key
    // once, with U and H named.
    void multiFrameXyzKeys() {
        const Trajectory<Real> t = written();
        const std::vector<std::string> lines = splitLines(extendedXyzTrajectoryText(t));
        const std::size_t block = 16 + 2;
        QCOMPARE(lines.size(), block * t.frames.size());
        for (std::size_t k = 0; k < t.frames.size(); ++k) {
            QCOMPARE(lines[k * block], std::string("16"));
            const auto keys = commentKeys(lines[k * block + 1]);
            QVERIFY(!keys.count("<duplicate>"));
            QCOMPARE(keys.at("Properties"),
                     std::string("species:S:1:pos:R:3:radius:R:1:delta:R:1"));
            QCOMPARE(keys.at("frame"), std::to_string(k));
            QCOMPARE(keys.at("protocol"), std::string("shear"));
            QCOMPARE(keys.at("strain_name"), std::string("gamma"));
            QCOMPARE(parsed<double>(keys.at("strain")), t.observables[k].strain);
            QCOMPARE(parsed<Real>(keys.at("potential_energy_U")), t.observables[k].potentialEnergy);
            QVERIFY(!keys.count("enthalpy_H")); // fixed phi: the energy is U
            QCOMPARE(parsed<Real>(keys.at("shear_modulus")), t.observables[k].modulus);
            QCOMPARE(keys.at("network"), t.observables[k].network);
            QCOMPARE(parsed<int>(keys.at("contacts")), t.observables[k].contacts);
        }
    }

    void multiFrameXyzMalformed() {
        const ShearRun& s = shearRun();
        writeTrajectory(file("t.h5"), s.spec, s.run);
        const std::string text = extendedXyzTrajectoryText(readTrajectory<Real>(file("t.h5")));
        // Cut inside frame 3: the error names the line where frame 3 starts.
        checks::writeText(file("cut.xyz"), text.substr(0, text.size() * 7 / 14));
        EXPECT_THROW_WITH(BadInput, readExtendedXyzFrame<Real>(file("cut.xyz"), 0),
                          "unexpected end of file", "the frame at line 55", "N = 16");
        // A frame whose first line is not a count.
        const std::vector<std::string> lines = splitLines(text);
        std::string broken;
        for (std::size_t k = 0; k < lines.size(); ++k)
            broken += (k == 36 ? std::string("sixteen") : lines[k]) + "\n";
        checks::writeText(file("b.xyz"), broken);
        EXPECT_THROW_WITH(BadInput, readExtendedXyzFrame<Real>(file("b.xyz"), 0), "line 37",
                          "number of disks N", "sixteen");
        // A bad value inside frame 5 is reported with its line in the file.
        broken.clear();
        for (std::size_t k = 0; k < lines.size(); ++k)
            broken += (k == 5 * 18 + 4 ? std::string("X 1 nope 0 0.5 0") : lines[k]) + "\n";
        checks::writeText(file("v.xyz"), broken);
        EXPECT_THROW_WITH(BadInput, readExtendedXyzFrame<Real>(file("v.xyz"), 5), "line 95",
                          "nope");
    }

    // ---- CSV ------------------------------------------------------------------------------------

    void observablesCsvColumns() {
        const Trajectory<Real> t = written();
        const std::vector<std::string> rows = splitLines(observablesCsv(t));
        QCOMPARE(rows.size(), t.frames.size() + 1);
        const std::vector<std::string> header = splitCells(rows[0]);
        const std::vector<std::string> expected = {"step",
                                                   "gamma",
                                                   "potential_energy_U",
                                                   "pressure",
                                                   "phi",
                                                   "area",
                                                   "shear_stress",
                                                   "shear_modulus",
                                                   "shear_modulus_affine",
                                                   "contacts",
                                                   "contacts_iso",
                                                   "rattlers",
                                                   "z",
                                                   "force_balance",
                                                   "network"};
        QCOMPARE(header, expected);
        for (std::size_t k = 0; k < t.frames.size(); ++k) {
            const std::vector<std::string> cells = splitCells(rows[k + 1]);
            QCOMPARE(cells.size(), header.size());
            const StateRecord<Real>& r = t.observables[k];
            QCOMPARE(parsed<long>(cells[0]), long(k));
            QCOMPARE(parsed<double>(cells[1]), r.strain);
            QCOMPARE(parsed<Real>(cells[2]), r.potentialEnergy);
            QCOMPARE(parsed<Real>(cells[3]), r.pressure);
            QCOMPARE(parsed<Real>(cells[7]), r.modulus);
            QCOMPARE(parsed<int>(cells[9]), r.contacts);
            QCOMPARE(cells[14], r.network);
        }
    }

    // At fixed pressure the protocol's energy is H, and says so beside U.
    void csvNamesHAtFixedPressure() {
        Trajectory<Real> t;
        t.protocol = Protocol::Polydispersity;
        t.ensemble = Ensemble::FixedPressure;
        StateRecord<Real> r;
        r.potentialEnergy = 2;
        r.energy = 5;
        t.observables = {r};
        const std::vector<std::string> header = splitCells(splitLines(observablesCsv(t))[0]);
        QCOMPARE(header[1], std::string("eta"));
        QCOMPARE(header[2], std::string("potential_energy_U"));
        QCOMPARE(header[3], std::string("enthalpy_H"));
        QCOMPARE(splitCells(splitLines(observablesCsv(t))[1])[3], std::string("5"));
        QVERIFY(std::find(header.begin(), header.end(), "poly_modulus") != header.end());
        const std::string events = eventsCsv(Protocol::Polydispersity, Ensemble::FixedPressure, {});
        QVERIFY(events.find("delta_enthalpy_H") != std::string::npos);
        QVERIFY(events.find("delta_poly_modulus") != std::string::npos);
    }

    void eventsCsvValues() {
        const ShearRun& s = shearRun();
        const std::vector<std::string> rows =
            splitLines(eventsCsv(Protocol::Shear, Ensemble::FixedPhi, s.run.events));
        QCOMPARE(rows.size(), std::size_t(2));
        QCOMPARE(rows[0], std::string("step,strain,bracket_low,bracket_high,type,"
                                      "delta_potential_energy_U,delta_shear_modulus,"
                                      "displacement_excess,added,removed,added_pairs,"
                                      "removed_pairs,jamming"));
        const ContactChange& e = s.run.events[0];
        const std::vector<std::string> cells = splitCells(rows[1]);
        QCOMPARE(parsed<int>(cells[0]), e.stepIndex);
        QCOMPARE(parsed<double>(cells[1]), e.strain);
        QCOMPARE(cells[4], std::string("jump"));
        QCOMPARE(parsed<double>(cells[5]), e.dEnergy);
        QCOMPARE(parsed<std::size_t>(cells[8]), e.added.size());
        // The pairs as i:j:n1:n2, separated by spaces.
        std::string added;
        for (const PairImage& q : e.added)
            added += (added.empty() ? "" : " ") + std::to_string(q.i) + ":" + std::to_string(q.j) +
                     ":" + std::to_string(q.n1) + ":" + std::to_string(q.n2);
        QCOMPARE(cells[10], added);
    }
};

QTEST_GUILESS_MAIN(TestFormats)
#include "test_formats.moc"
