// The VTK XML exports for ParaView (io/VtpFile.hpp, io/PvdFile.hpp), read back with VTK's own
// vtkXMLPolyDataReader: points, radii, the contact lines to the right periodic image, forces and
// overlaps, the cell; a trajectory as a .pvd series with the strain as its time.
#include "FileChecks.hpp"
#include "ProtocolFixtures.hpp"
#include "io/PackingFile.hpp"
#include "io/PvdFile.hpp"
#include "io/TrajectoryFile.hpp"
#include "io/VtpFile.hpp"
#include "packing/Strain.hpp"
#include "session/StoredFrame.hpp"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <set>

using namespace jamscope;

namespace {

using fixtures::Real;

/// The 16-disk jammed packing sheared affinely to gamma = 0.01 (a tilted cell, contacts across
/// every side of it), with some disks moved by whole periods away from the cell: files must wrap
/// them for display and keep the contacts.
Packing<Real> sheared() {
    Packing<Real> p = fixtures::jammed(1e-3);
    applyAffineStrain(p, Strain::Shear, Real(0.01));
    p.positions[0] += 2 * p.box.Lx;
    p.positions[7] -= p.box.Ly;
    p.positions[6] -= p.box.gamma * p.box.Lx;
    p.validate();
    return p;
}

struct Read {
    vtkNew<vtkXMLPolyDataReader> reader;
    vtkPolyData* data = nullptr;
    explicit Read(const std::string& path) {
        reader->SetFileName(path.c_str());
        reader->Update();
        data = reader->GetOutput();
    }
    vtkDataArray* points(const char* name) const { return data->GetPointData()->GetArray(name); }
    vtkDataArray* cells(const char* name) const { return data->GetCellData()->GetArray(name); }
    double field(const char* name) const {
        vtkDataArray* a = data->GetFieldData()->GetArray(name);
        return a ? a->GetTuple1(0) : std::nan("");
    }
};

} // namespace

class TestVtk : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string file(const QString& name) const { return dir_.filePath(name).toStdString(); }

private slots:
    void vtpReadBackByVtk() {
        const Packing<Real> p = sheared();
        ProtocolSpec spec;
        const Frame f = stateFrame(p, spec, 0, true);
        QVERIFY(f.contacts.size() >= 15);
        writeVtp(file("p.vtp"), f);
        const Read r(file("p.vtp"));
        QVERIFY(r.data);
        const int n = f.size();
        QVERIFY(r.data->GetNumberOfPoints() > n); // images of disks across the cell's sides
        QCOMPARE(r.data->GetNumberOfLines(), static_cast<vtkIdType>(f.contacts.size()));

        // Disks: wrapped into the cell (fractional coordinates in [0, 1)), the same disk modulo
        // the lattice, z = 0, radius, diameter, delta and the disk's data.
        const Box<double> box{f.Lx, f.Ly, f.gamma};
        for (int i = 0; i < n; ++i) {
            double x[3];
            r.data->GetPoint(i, x);
            QCOMPARE(x[2], 0.0);
            const Vec2<double> s = box.fractional({x[0], x[1]});
            QVERIFY(s.x() >= 0 && s.x() < 1 && s.y() >= 0 && s.y() < 1);
            const Vec2<double> shift = box.fractional({x[0] - f.x[i], x[1] - f.y[i]});
            QVERIFY(std::abs(shift.x() - std::round(shift.x())) < 1e-12);
            QVERIFY(std::abs(shift.y() - std::round(shift.y())) < 1e-12);
            QCOMPARE(r.points("radius")->GetTuple1(i), f.diameter[i] / 2);
            QCOMPARE(r.points("diameter")->GetTuple1(i), f.diameter[i]);
            QCOMPARE(r.points("delta")->GetTuple1(i), f.delta[i]);
            QCOMPARE(r.points("pressure")->GetTuple1(i), f.diskPressure[i]);
            QCOMPARE(int(r.points("contact_number")->GetTuple1(i)), f.contactNumber[i]);
            QCOMPARE(int(r.points("rattler")->GetTuple1(i)), int(f.rattler[i]));
            QCOMPARE(int(r.points("disk")->GetTuple1(i)), i);
            QCOMPARE(int(r.points("image")->GetTuple1(i)), 0);
            QCOMPARE(r.points("motion")->GetComponent(i, 0), f.motionX[i]);
        }
        // Image points copy the disk they are an image of, by a whole lattice vector.
        for (vtkIdType k = n; k < r.data->GetNumberOfPoints(); ++k) {
            const int d = int(r.points("disk")->GetTuple1(k));
            QCOMPARE(int(r.points("image")->GetTuple1(k)), 1);
            QCOMPARE(r.points("radius")->GetTuple1(k), f.diameter[d] / 2);
            double x[3], y[3];
            r.data->GetPoint(k, x);
            r.data->GetPoint(d, y);
            const Vec2<double> shift = box.fractional({x[0] - y[0], x[1] - y[1]});
            QVERIFY(std::abs(shift.x() - std::round(shift.x())) < 1e-12);
            QVERIFY(std::abs(shift.y() - std::round(shift.y())) < 1e-12);
            QVERIFY(std::round(shift.x()) != 0 || std::round(shift.y()) != 0);
        }
        // Lines: contact k from disk i to the image of j that it touches: the line's vector is
        // the contact's separation d, force and overlap its own.
        vtkNew<vtkIdList> ids;
        int crossing = 0;
        for (vtkIdType k = 0; k < r.data->GetNumberOfLines(); ++k) {
            const FrameContact& c = f.contacts[static_cast<std::size_t>(k)];
            r.data->GetLines()->GetCellAtId(k, ids);
            QCOMPARE(ids->GetNumberOfIds(), vtkIdType(2));
            QCOMPARE(ids->GetId(0), vtkIdType(c.i));
            QCOMPARE(int(r.points("disk")->GetTuple1(ids->GetId(1))), c.j);
            crossing += ids->GetId(1) >= n;
            double a[3], b[3];
            r.data->GetPoint(ids->GetId(0), a);
            r.data->GetPoint(ids->GetId(1), b);
            QVERIFY(std::abs(b[0] - a[0] - c.dx) < 1e-12 && std::abs(b[1] - a[1] - c.dy) < 1e-12);
            QCOMPARE(r.cells("force")->GetTuple1(k), c.force);
            QCOMPARE(r.cells("overlap")->GetTuple1(k), c.overlap);
            QCOMPARE(int(r.cells("i")->GetTuple1(k)), c.i);
            QCOMPARE(int(r.cells("j")->GetTuple1(k)), c.j);
            QCOMPARE(int(r.cells("n1")->GetTuple1(k)), c.n1);
            QCOMPARE(int(r.cells("n2")->GetTuple1(k)), c.n2);
            QCOMPARE(int(r.cells("backbone")->GetTuple1(k)), int(c.backbone));
        }
        QVERIFY(crossing > 0);
        // The cell and the observables.
        QCOMPARE(r.field("Lx"), f.Lx);
        QCOMPARE(r.field("gamma"), f.gamma);
        QCOMPARE(r.field("TimeValue"), f.strain);
        QCOMPARE(r.field("potential_energy_U"), f.potentialEnergy);
        QCOMPARE(r.field("shear_modulus"), f.modulus);
        vtkDataArray* cell = r.data->GetFieldData()->GetArray("cell");
        QCOMPARE(cell->GetNumberOfComponents(), 3);
        QCOMPARE(cell->GetComponent(1, 0), f.gamma * f.Lx);
        QCOMPARE(cell->GetComponent(1, 1), f.Ly);
    }

    // A packing written as .vtp is its frame as it is (writePacking), no minimization.
    void vtpOfAPacking() {
        const Packing<Real> p = sheared();
        writePacking(file("w.vtp"), p);
        const Read r(file("w.vtp"));
        const Frame f = stateFrame(p, ProtocolSpec{}, 0);
        QCOMPARE(r.data->GetNumberOfLines(), static_cast<vtkIdType>(f.contacts.size()));
        QCOMPARE(r.field("pressure"), f.pressure);
        EXPECT_THROW_WITH(BadInput, readPacking<double>(file("w.vtp")), "does not read");
    }

    // A trajectory as .pvd: one DataSet per frame with the strain as timestep, each file read by
    // VTK with its own frame's time; an earlier series is replaced, a folder of other files kept.
    void pvdSeries() {
        RunResult<Real> run;
        const ProtocolSpec spec = fixtures::spec(Protocol::Shear, Ensemble::FixedPhi);
        QuasistaticProtocol<Real> protocol(fixtures::jammed(1e-3), spec);
        run = runStrain(protocol, fixtures::run(0.003, 0.001));
        writeTrajectory(file("t.h5"), spec, run);
        const Trajectory<Real> t = readTrajectory<Real>(file("t.h5"));
        auto frame = [&](std::size_t k) { return trajectoryFrame(t, k); };
        for (int pass = 0; pass < 2; ++pass) { // the second replaces the first
            writePvd(file("series.pvd"), t.frames.size(), frame);
            QFile collection(dir_.filePath("series.pvd"));
            QVERIFY(collection.open(QIODevice::ReadOnly));
            const QString xml = QString::fromUtf8(collection.readAll());
            const QRegularExpression dataset(
                "<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"0\" file=\"([^\"]+)\"/>");
            auto it = dataset.globalMatch(xml);
            std::size_t k = 0;
            for (; it.hasNext(); ++k) {
                const auto m = it.next();
                QCOMPARE(m.captured(2), QString("series/series_%1.vtp").arg(k, 6, 10, QChar('0')));
                QCOMPARE(m.captured(1).toDouble(), t.observables[k].strain);
                const Read r(file(m.captured(2)));
                QCOMPARE(r.field("TimeValue"), t.observables[k].strain);
                QCOMPARE(r.data->GetNumberOfLines(),
                         static_cast<vtkIdType>(frame(k).contacts.size()));
            }
            QCOMPARE(k, t.frames.size());
            QCOMPARE(QDir(dir_.filePath("series")).entryList(QDir::Files).size(),
                     int(t.frames.size()));
        }
        QVERIFY(QDir(dir_.path()).entryList({".*tmp*"}, QDir::AllEntries | QDir::Hidden).isEmpty());
        // A folder holding something else is not replaced.
        QVERIFY(QDir(dir_.path()).mkdir("other"));
        checks::writeText(file("other/notes.txt"), "mine");
        EXPECT_THROW_WITH(BadInput, writePvd(file("other.pvd"), t.frames.size(), frame),
                          "notes.txt", "not a frame");
        QCOMPARE(checks::readText(file("other/notes.txt")), std::string("mine"));
        QVERIFY(!QFile::exists(dir_.filePath("other.pvd")));
    }

    // A run whose strain does not increase (a reversal) is timed by its frame index: ParaView
    // sorts by time.
    void pvdOfAReversedRunUsesTheIndex() {
        Frame f;
        f.x = {0.5};
        f.y = {0.5};
        f.diameter = {0.5};
        f.delta = {0};
        f.rattler = {1};
        f.contactNumber = {0};
        f.diskPressure = {0};
        const std::vector<double> strains = {0.002, 0.001, 0.002};
        const std::string text = writePvdFrames(file("rev"), strains.size(), [&](std::size_t k) {
            Frame g = f;
            g.strain = strains[k];
            return g;
        });
        QVERIFY(text.find("timestep=\"0\"") != std::string::npos);
        QVERIFY(text.find("timestep=\"2\"") != std::string::npos);
        QCOMPARE(Read(file("rev/rev_000001.vtp")).field("TimeValue"), 0.001);
    }
};

QTEST_GUILESS_MAIN(TestVtk)
#include "test_vtk.moc"
