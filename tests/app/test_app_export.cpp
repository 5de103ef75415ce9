// The app's side of issue 9: a trajectory opens (File > Open, drag and drop) with its timeline,
// plots and events, saves again as the same trajectory and goes on from its last state; File >
// Export writes the packing view at any size (not a screen grab), as SVG and PDF, and the plots;
// movies are recorded while running or made from a saved trajectory in a thread of their own,
// with progress and cancel, leaving no file when cancelled.
#include "../common/ImageDifference.hpp"
#include "EventTable.hpp"
#include "ExportMenu.hpp"
#include "MainWindow.hpp"
#include "PackingView.hpp"
#include "PlotPanel.hpp"
#include "ProcessRun.hpp"
#include "Timeline.hpp"
#include "io/TrajectoryFile.hpp"
#include <QDropEvent>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeData>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace jamscope;

namespace {

/// The jump preset's strain run (21 states, one jump change), written by jamscope-cli.
bool writeJumpTrajectory(const QString& path) {
    const ProcessRun r =
        runProgram(QStringLiteral(JAMSCOPE_CLI), {"strain", "--preset", "jump", "-o", path});
    if (r.code != 0)
        qWarning("%s", qPrintable(r.err));
    return r.code == 0;
}

/// A window showing the file's last state, with all its frames in the plots (null if they do
/// not come).
std::unique_ptr<MainWindow> windowOnFile(const QString& path, long frames) {
    auto w = std::make_unique<MainWindow>();
    w->setHeadless(true);
    w->resize(1000, 700);
    w->show();
    w->openFile(path);
    const bool shown = QTest::qWaitFor(
        [&] {
            return w->shownFrame() && w->shownFrame()->index == frames - 1 &&
                   w->plots()->frameCount() == frames;
        },
        60000);
    return shown ? std::move(w) : nullptr;
}

template <class Real>
void compareTrajectories(const Trajectory<Real>& a, const Trajectory<Real>& b) {
    QCOMPARE(int(a.protocol), int(b.protocol));
    QCOMPARE(int(a.ensemble), int(b.ensemble));
    QCOMPARE(a.targetPressure, b.targetPressure);
    QCOMPARE(a.frames.size(), b.frames.size());
    for (std::size_t k = 0; k < a.frames.size(); ++k) {
        const Packing<Real>&p = a.frames[k], &q = b.frames[k];
        QVERIFY(p.positions == q.positions); // bit for bit
        QVERIFY(p.delta == q.delta);
        QVERIFY(p.box.Lx == q.box.Lx && p.box.Ly == q.box.Ly && p.box.gamma == q.box.gamma);
        QVERIFY(p.eta == q.eta && p.alpha == q.alpha && p.meanDiameter == q.meanDiameter);
        const StateRecord<Real>&r = a.observables[k], &s = b.observables[k];
        QVERIFY(r.strain == s.strain && r.energy == s.energy &&
                r.potentialEnergy == s.potentialEnergy && r.pressure == s.pressure &&
                r.phi == s.phi && r.area == s.area && r.stress == s.stress &&
                r.modulus == s.modulus && r.modulusAffine == s.modulusAffine);
        QVERIFY(r.contacts == s.contacts && r.contactsIso == s.contactsIso &&
                r.rattlers == s.rattlers && r.z == s.z && r.gradient == s.gradient);
        QCOMPARE(r.network, s.network);
    }
    QCOMPARE(a.hasEvents, b.hasEvents);
    QCOMPARE(a.events.size(), b.events.size());
    for (std::size_t k = 0; k < a.events.size(); ++k) {
        const ContactChange &e = a.events[k], &f = b.events[k];
        QCOMPARE(e.stepIndex, f.stepIndex);
        QCOMPARE(int(e.type), int(f.type));
        QCOMPARE(e.strain, f.strain);
        QVERIFY(e.added == f.added && e.removed == f.removed);
    }
}

QJsonObject probe(const QString& movie) {
    const ProcessRun r = runProgram(
        "ffprobe", {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                    "stream=width,height,nb_read_frames", "-of", "json", movie});
    return QJsonDocument::fromJson(r.out.toUtf8())
        .object()
        .value("streams")
        .toArray()
        .at(0)
        .toObject();
}

/// Waits for the next movieFinished of the window; {path, error, frames}.
QList<QVariant> waitForMovie(QSignalSpy& done) {
    if (done.isEmpty() && !done.wait(120000))
        return {};
    return done.takeFirst();
}

} // namespace

class TestAppExport : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    QString traj;
    QString path(const QString& name) const { return dir.filePath(name); }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        traj = path("jump.h5");
        QVERIFY(writeJumpTrajectory(traj));
    }

    // The strain run opens as the session: 21 states on the timeline and in the plots, its jump
    // in the events table and on the timeline, the protocol, ensemble and precision of the file;
    // Save session writes the same trajectory, bit for bit, which opens the same way again.
    void trajectoryOpensAndSavesIdentical() {
        const auto w = windowOnFile(traj, 21);
        QVERIFY(w);
        QVERIFY2(w->errors().isEmpty(), qPrintable(w->errors().join("; ")));
        QCOMPARE(w->engine().worker()->frameCount(), 21L);
        QCOMPARE(w->events()->eventCount(), 1);
        QCOMPARE(w->shownFrame()->strainName, std::string("eta"));
        QCOMPARE(int(w->shownFrame()->ensemble), int(Ensemble::FixedPressure));
        QVERIFY(std::abs(w->shownFrame()->strain - 0.4) < 1e-12);
        QVERIFY(w->guideText().contains("A trajectory of 21 states of 6 disks"));
        QVERIFY(w->guideText().contains("with 1 contact changes"));
        const QString saved = path("saved.h5");
        w->engine().saveSession(saved);
        QVERIFY(QTest::qWaitFor([&] { return QFile::exists(saved); }, 30000));
        QVERIFY(trajectoryPrecision(saved.toStdString()) ==
                trajectoryPrecision(traj.toStdString()));
        compareTrajectories(readTrajectory<long double>(traj.toStdString()),
                            readTrajectory<long double>(saved.toStdString()));
        const auto again = windowOnFile(saved, 21);
        QVERIFY(again);
        QCOMPARE(again->events()->eventCount(), 1);
    }

    // A step goes on from the last state of the file, in its protocol (eta grows).
    void aRunGoesOnFromTheLastState() {
        const auto w = windowOnFile(traj, 21);
        QVERIFY(w);
        w->engine().step();
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->index == 21; }, 60000));
        QVERIFY2(w->errors().isEmpty(), qPrintable(w->errors().join("; ")));
        QVERIFY(std::abs(w->shownFrame()->strain - 0.401) < 1e-9);
        QCOMPARE(w->plots()->frameCount(), 22L);
    }

    // A file dropped on the window opens as File > Open does.
    void dropOpensATrajectory() {
        MainWindow w;
        w.setHeadless(true);
        w.show();
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(traj)});
        // Qt delivers a drop to the widget that accepted the drag's entry.
        QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton,
                              Qt::NoModifier);
        QApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &drop);
        QVERIFY(QTest::qWaitFor([&] { return w.plots()->frameCount() == 21; }, 60000));
        QCOMPARE(w.events()->eventCount(), 1);
    }

    // The packing view as a 4K PNG from a small window, rendered offscreen (the same picture at
    // any window size), and as SVG with one circle per disk and PDF.
    void pictureAtAnySize() {
        const auto w = windowOnFile(traj, 21);
        QVERIFY(w);
        ExportMenu* e = w->exports();
        QVERIFY(e->exportPicture(path("v4k.png"), {3840, 2160}, 1));
        const QImage big(path("v4k.png"));
        QCOMPARE(big.size(), QSize(3840, 2160));
        w->resize(700, 500);
        QTest::qWait(100);
        QVERIFY(e->exportPicture(path("v4k-small.png"), {3840, 2160}, 1));
        const ImageDifference d = compareImages(QImage(path("v4k-small.png")), big);
        QVERIFY2(d.meanAbs < 1e-3, qPrintable(QString::number(d.meanAbs)));
        QVERIFY(e->exportPicture(path("v2x.png"), {640, 360}, 2));
        QCOMPARE(QImage(path("v2x.png")).size(), QSize(1280, 720));
        QVERIFY(e->exportPicture(path("v.svg"), {800, 600}, 1));
        QFile svg(path("v.svg"));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        QCOMPARE(svg.readAll().count("<circle"), qsizetype(6));
        QVERIFY(e->exportPicture(path("v.pdf"), {800, 600}, 1));
        QFile pdf(path("v.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QVERIFY(pdf.read(5) == "%PDF-");
        // A wrong extension or an unwritable folder is an error and leaves no file.
        QVERIFY(!e->exportPicture(path("v.jpg"), {800, 600}, 1));
        QVERIFY(!e->exportPicture(path("no/such/v.png"), {800, 600}, 1));
        QVERIFY(!QFile::exists(path("v.jpg")));
        QCOMPARE(w->errors().size(), 2);
    }

    void plotsExport() {
        const auto w = windowOnFile(traj, 21);
        QVERIFY(w);
        ExportMenu* e = w->exports();
        QVERIFY(e->exportPlots(path("p.png"), {1600, 1200}, 1));
        QCOMPARE(QImage(path("p.png")).size(), QSize(1600, 1200));
        QVERIFY(e->exportPlots(path("p.pdf"), {1600, 1200}, 1));
        QVERIFY(e->exportPlots(path("p.svg"), {1600, 1200}, 1));
        QVERIFY(e->exportPlots(path("p.csv"), {}, 1));
        QFile csv(path("p.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll().count('\n'), qsizetype(22)); // the header and 21 frames
    }

    // Record while running: the frames from the one shown when Record was checked, written in
    // the job's thread as a PNG sequence.
    void recordWhileRunning() {
        const auto w = windowOnFile(traj, 21);
        QVERIFY(w);
        ExportMenu* e = w->exports();
        QSignalSpy done(e, &ExportMenu::movieFinished);
        e->startRecording();
        QVERIFY(e->recording());
        w->engine().run(0.403);
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->index == 23; }, 60000));
        QVERIFY(QTest::qWaitFor([&] { return !w->engine().worker()->running(); }, 60000));
        QCOMPARE(e->recordedFrames(), 4L); // 20 (shown when Record began) to 23
        render::MovieSettings s = e->movieDefaults();
        s.size = {320, 240};
        e->stopRecording(path("recorded"), s);
        QVERIFY(!e->recording());
        const QList<QVariant> r = waitForMovie(done);
        QCOMPARE(r.size(), 3);
        QVERIFY2(r[1].toString().isEmpty(), qPrintable(r[1].toString()));
        QCOMPARE(r[2].toLongLong(), 4LL);
        const QStringList frames = QDir(path("recorded")).entryList({"frame-*.png"});
        QCOMPARE(frames.size(), 4);
        QCOMPARE(QImage(path("recorded/") + frames.first()).size(), QSize(320, 240));
    }

    // A saved trajectory as an MP4, with the progress dialog up while it is written: 21 frames
    // and 0.5 s at 10 fps held on the jump (ffprobe).
    void movieOfATrajectory() {
        const auto w = windowOnFile(traj, 21);
        QVERIFY(w);
        ExportMenu* e = w->exports();
        QSignalSpy done(e, &ExportMenu::movieFinished);
        render::MovieSettings s = e->movieDefaults();
        s.size = {640, 360};
        s.fps = 10;
        s.holdSeconds = 0.5;
        s.plots = true;
        e->movieOfFile(traj, path("t.mp4"), s);
        QVERIFY(e->movieProgress() && e->movieProgress()->isVisible());
        const QList<QVariant> r = waitForMovie(done);
        QCOMPARE(r.size(), 3);
        QVERIFY2(r[1].toString().isEmpty(), qPrintable(r[1].toString()));
        QVERIFY(QTest::qWaitFor([&] { return !e->movieProgress(); }, 5000)); // closed
        const QJsonObject v = probe(path("t.mp4"));
        QCOMPARE(v.value("width").toInt(), 640);
        QCOMPARE(v.value("height").toInt(), 360);
        QCOMPARE(v.value("nb_read_frames").toString(), QStringLiteral("26"));
    }

    // Cancel in the progress dialog stops the movie at the next frame and leaves no file, nor
    // any temporary.
    void cancelLeavesNoFile() {
        const auto w = windowOnFile(traj, 21);
        QVERIFY(w);
        ExportMenu* e = w->exports();
        QSignalSpy done(e, &ExportMenu::movieFinished);
        render::MovieSettings s = e->movieDefaults();
        s.size = {1280, 720};
        s.holdSeconds = 60; // 1821 frames: long enough to be cancelled on the way
        e->movieOfFile(traj, path("c.mp4"), s);
        QProgressDialog* progress = e->movieProgress();
        QVERIFY(progress);
        QVERIFY(QTest::qWaitFor([&] { return progress->value() >= 1; }, 60000));
        auto* button = progress->findChild<QPushButton*>();
        QVERIFY(button);
        QTest::mouseClick(button, Qt::LeftButton); // as a user does (cancel() emits nothing)
        const QList<QVariant> r = waitForMovie(done);
        QCOMPARE(r.size(), 3);
        QCOMPARE(r[1].toString(), QStringLiteral("cancelled"));
        QCOMPARE(r[2].toLongLong(), 0LL); // none written
        QVERIFY(!QFile::exists(path("c.mp4")));
        QVERIFY(
            QDir(dir.path()).entryList({".*.tmp-*"}, QDir::AllEntries | QDir::Hidden).isEmpty());
        QVERIFY(w->errors().isEmpty());
    }
};

int main(int argc, char** argv) {
    PackingView::setDefaultSurfaceFormat(); // as the app
    QApplication app(argc, argv);
    TestAppExport t;
    return QTest::qExec(&t, argc, argv);
}
#include "test_app_export.moc"
