// The landscape in the app: a click on a cell opens that cell's exact packing (its network is the
// stored one) and shows its family (region highlighted, contacts, neighbours and the type of each
// boundary); stepping moves the state marked on the landscape and draws the session's path;
// computing around the packing fills the view in, cancels keeping the finished columns, saves and
// resumes; files open from the menu's slot, by drag and drop and from the command line; bad files
// are errors, not crashes. Needs an X display: CI runs `xvfb-run -a ctest`.
//
// The landscape is the tests' shared one (tests/core/LandscapeFixtures.hpp): the shear preset's
// packing on a 13 x 33 grid.
#include "../core/LandscapeFixtures.hpp"
#include "LandscapeController.hpp"
#include "LandscapePanel.hpp"
#include "LandscapeView.hpp"
#include "MainWindow.hpp"
#include "ProcessRun.hpp"
#include "io/PackingFile.hpp"
#include "packing/ContactNetwork.hpp"
#include "packing/Interaction.hpp"
#include <QDockWidget>
#include <QDropEvent>
#include <QLineEdit>
#include <QMimeData>
#include <QPushButton>
#include <QTableWidget>
#include <QtTest>
#include <atomic>
#include <memory>
#include <mutex>

using namespace jamscope;
namespace fx = landscapeFixtures;

namespace {

/// The fixture landscape written to a file (once per run).
QString landscapeFile() {
    static QTemporaryDir dir;
    static const QString path = [] {
        const QString p = dir.filePath("fixture.h5");
        writeLandscape(p.toStdString(), fx::landscape(), fx::analysis());
        return p;
    }();
    return path;
}

/// A headless window with the fixture landscape open (null if it does not come).
std::unique_ptr<MainWindow> windowWithLandscape() {
    auto w = std::make_unique<MainWindow>();
    w->setHeadless(true);
    w->resize(1400, 900);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get()))
        return nullptr;
    w->openLandscape(landscapeFile());
    LandscapeController* c = w->landscape();
    const bool open =
        QTest::qWaitFor([&] { return !c->job()->busy() && c->view()->map() != nullptr; }, 60000);
    return open && w->errors().isEmpty() ? std::move(w) : nullptr;
}

/// The session's state, taken in the engine thread.
std::optional<Packing<long double>> sessionState(MainWindow& w) {
    auto result = std::make_shared<std::optional<Packing<long double>>>();
    auto mutex = std::make_shared<std::mutex>();
    w.engine().withState([result, mutex](const Packing<long double>& p) {
        const std::lock_guard<std::mutex> lock(*mutex);
        *result = p;
    });
    const bool taken = QTest::qWaitFor(
        [&] {
            const std::lock_guard<std::mutex> lock(*mutex);
            return result->has_value();
        },
        30000);
    if (!taken)
        return std::nullopt;
    const std::lock_guard<std::mutex> lock(*mutex);
    return *result;
}

std::vector<PairImage> networkOf(const Packing<long double>& p) {
    Interaction<long double> interaction;
    return ContactNetwork<long double>(p.size(), interaction.contacts(p)).pairs();
}

/// A jammed cell inside a family with neighbours of both boundary types if there is one.
std::pair<int, int> cellOfAFamily() {
    const LandscapeAnalysis& a = fx::analysis();
    int best = -1, score = -1;
    for (int f = 0; f < int(a.families.size()); ++f) {
        int point = 0, jump = 0;
        for (const FamilyNeighbor& n : a.families[f].neighbors)
            point += n.pointEdges > 0, jump += n.jumpEdges > 0;
        const int s = (point > 0) + (jump > 0) + (a.families[f].cells > 10);
        if (s > score)
            score = s, best = f;
    }
    // Its cell farthest from the grid's edge, so that a click lands in it.
    std::pair<int, int> cell{-1, -1};
    int margin = -1;
    for (int j = 0; j < a.columns; ++j)
        for (int k = 0; k < a.rows; ++k)
            if (a.family(j, k) == best) {
                const int m = std::min({j, k, a.columns - 1 - j, a.rows - 1 - k});
                if (m > margin)
                    margin = m, cell = {j, k};
            }
    return cell;
}

void click(LandscapeView* view, QPointF at) {
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at.toPoint());
}

} // namespace

class TestLandscapeApp : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // A click on a cell starts a session on its exact packing: the state's contact network is
    // the one stored for the cell, its positions are the cell's, it is stepped with the
    // landscape's strain at fixed phi, and the cell's family is highlighted and described.
    void clickOpensTheCellsExactState() {
        const auto w = windowWithLandscape();
        QVERIFY(w);
        LandscapeController* c = w->landscape();
        QVERIFY(c->dock()->isVisible());
        const auto [j, k] = cellOfAFamily();
        const LandscapeAnalysis& a = fx::analysis();
        const int family = a.family(j, k);
        QVERIFY(family >= 0);
        click(c->view(), c->view()->cellPosition(j, k));
        const double q = fx::landscape().spec.strainAxis.value(j);
        const double phi = fx::landscape().spec.phiAxis.value(k);
        QVERIFY(QTest::qWaitFor(
            [&] {
                const FramePtr f = w->shownFrame();
                return f && f->gamma == q && std::abs(f->phi - phi) < 1e-12;
            },
            60000));
        QVERIFY2(w->errors().isEmpty(), qPrintable(w->errors().join("; ")));
        QCOMPARE(c->inspectedCell(), QPoint(j, k));
        const std::optional<Packing<long double>> state = sessionState(*w);
        QVERIFY(state);
        const std::vector<PairImage> stored = a.networks[a.network(j, k)];
        QVERIFY(networkOf(*state) == stored);
        QCOMPARE(networkIdentity(networkOf(*state)), networkIdentity(stored));
        const Packing<double> cell = fx::landscape().cellPacking(j, k);
        for (int i = 0; i < cell.positions.size(); ++i)
            QVERIFY(std::abs(double(state->positions[i]) - cell.positions[i]) < 1e-12);
        QVERIFY(w->shownFrame()->protocol == Protocol::Shear);
        QCOMPARE(w->shownFrame()->precision, std::string("double"));
        // The family: highlighted, and the panel lists its contacts and neighbours.
        QCOMPARE(c->view()->picture().highlight(), family);
        QVERIFY(c->familyDock()->isVisible());
        LandscapePanel* panel = c->panel();
        QCOMPARE(panel->family(), family);
        const Family& f = a.families[family];
        QCOMPARE(panel->contacts()->rowCount(), int(stored.size()));
        QCOMPARE(panel->neighbors()->rowCount(), int(f.neighbors.size()));
        QVERIFY(panel->summary().contains(QString::fromStdString(networkIdentity(stored))));
        QVERIFY(panel->summary().contains(
            QString("N<sub>c</sub> − N<sub>c</sub><sup>iso</sup> = %1").arg(f.excess())));
        for (int r = 0; r < int(f.neighbors.size()); ++r) {
            const FamilyNeighbor& n = f.neighbors[r];
            const QString type = panel->neighbors()->item(r, 3)->text();
            QCOMPARE(type.startsWith("point"), n.pointEdges > 0);
            QCOMPARE(type.contains("jump"), n.jumpEdges > 0);
        }
        // With the family shown the window still fits a 1280 x 720 screen.
        const QSize least = w->minimumSizeHint().expandedTo(w->minimumSize());
        QVERIFY2(least.width() <= 1280 && least.height() <= 720,
                 qPrintable(QString("%1x%2").arg(least.width()).arg(least.height())));
        // A neighbour clicked in the panel is outlined on the landscape.
        int row = -1;
        for (int r = 0; r < int(f.neighbors.size()); ++r)
            if (f.neighbors[r].family >= 0)
                row = r;
        QVERIFY(row >= 0);
        panel->selectNeighbor(row);
        QCOMPARE(c->view()->picture().secondary(), f.neighbors[row].family);
    }

    // From the cell the user steps the strain (across the landscape) or phi (up it); the state
    // shown is marked where it is and the session's path is drawn.
    void steppingMovesTheStateOnTheLandscape() {
        const auto w = windowWithLandscape();
        QVERIFY(w);
        LandscapeController* c = w->landscape();
        const auto [j, k] = cellOfAFamily();
        const LandscapeSpec& spec = fx::landscape().spec;
        c->inspect(j, k);
        QVERIFY(QTest::qWaitFor(
            [&] { return w->shownFrame() && w->shownFrame()->gamma == spec.strainAxis.value(j); },
            60000));
        const long first = w->shownFrame()->index;
        w->engine().step();
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->index > first; }, 60000));
        QVERIFY(QTest::qWaitFor([&] { return !w->engine().worker()->running(); }, 60000));
        const FramePtr stepped = w->shownFrame();
        QVERIFY(std::abs(stepped->gamma - spec.strainAxis.value(j) - spec.strainAxis.step) < 1e-12);
        QVERIFY(std::abs(stepped->phi - spec.phiAxis.value(k)) < 1e-12);
        const std::optional<QPointF> state = c->view()->picture().state();
        QVERIFY(state);
        QCOMPARE(state->x(), stepped->gamma);
        QCOMPARE(state->y(), stepped->phi);
        QVERIFY(c->view()->picture().path().size() >= 2);
        // Along phi: compression at the landscape's phi step.
        c->panel()->findChild<QPushButton*>("alongPhi")->click();
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->protocol == Protocol::Compression; },
                                30000));
        const long before = w->shownFrame()->index;
        w->engine().step();
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->index > before; }, 60000));
        QVERIFY(QTest::qWaitFor([&] { return !w->engine().worker()->running(); }, 60000));
        const FramePtr up = w->shownFrame();
        QVERIFY(std::abs(up->phi - spec.phiAxis.value(k) - spec.phiAxis.step) < 1e-9);
        QCOMPARE(up->gamma, stepped->gamma);
        QCOMPARE(c->view()->picture().state()->y(), up->phi);
        QVERIFY(c->view()->picture().path().last() == QPointF(up->gamma, up->phi));
        QVERIFY(w->errors().isEmpty());
        // A session on other disks is not drawn on the landscape.
        w->openPreset("crystal");
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->size() == 16; }, 60000));
        QVERIFY(!c->view()->picture().state());
        QVERIFY(c->view()->picture().path().isEmpty());
    }

    // "Landscape around this packing": computed in the landscape's thread, filling the view in;
    // Cancel keeps the finished columns, which save and resume to a complete landscape.
    void computeCancelSaveAndResume() {
        auto w = std::make_unique<MainWindow>();
        w->setHeadless(true);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QTemporaryDir dir;
        const QString source = dir.filePath("source.h5");
        writePacking(source.toStdString(), convertPacking<long double>(fx::source()));
        w->openFile(source);
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame() != nullptr; }, 60000));
        LandscapeController* c = w->landscape();
        LandscapeRequest r;
        r.spec = fx::spec();
        r.spec.strainAxis = parseAxis("0.004:0.05:1e-3", "strain");
        r.threads = 1;
        // Cancel from the job's thread at the first snapshot after the prepared one (0 columns):
        // with interval 0 a snapshot follows every column, so the cancel comes right after a
        // column as soon as the GUI has taken the prepared snapshot, which it does while it
        // waits here, long before one thread has done 47 columns.
        c->job()->setSnapshotInterval(0);
        std::atomic<int> snapshots{0};
        QObject::connect(
            c->job(), &LandscapeJob::snapshotReady, c->job(),
            [&] {
                if (snapshots++ == 1)
                    c->job()->cancel();
            },
            Qt::DirectConnection);
        c->computeAround(r);
        QVERIFY(QTest::qWaitFor([&] { return c->job()->busy(); }, 30000));
        QVERIFY(QTest::qWaitFor([&] { return !c->job()->busy(); }, 120000));
        QVERIFY2(w->errors().isEmpty(), qPrintable(w->errors().join("; ")));
        QVERIFY(snapshots >= 2);
        QVERIFY(!c->job()->complete());
        QVERIFY(QTest::qWaitFor([&] { return c->view()->map() != nullptr; }, 30000));
        const int kept = c->view()->map()->finishedColumns;
        QVERIFY2(kept >= 1 && kept < r.spec.strainAxis.count, qPrintable(QString::number(kept)));
        QVERIFY(c->statusText().contains("Resume"));
        // Saved, the file has the finished columns.
        const QString saved = dir.filePath("partial.h5");
        c->saveLandscape(saved);
        QVERIFY(QTest::qWaitFor([&] { return !c->job()->busy(); }, 60000));
        QVERIFY(w->errors().isEmpty());
        QCOMPARE(readLandscape<double>(saved.toStdString()).landscape.finishedColumns(), kept);
        // Resumed, it completes, and is the same as computed without a break.
        c->resume();
        QVERIFY(QTest::qWaitFor([&] { return c->job()->busy(); }, 30000));
        QVERIFY(QTest::qWaitFor([&] { return !c->job()->busy(); }, 300000));
        QVERIFY(c->job()->complete());
        const LandscapeMapPtr m = c->view()->map();
        QVERIFY(m->complete());
        const std::optional<Packing<long double>> state = sessionState(*w);
        QVERIFY(state);
        const Landscape<double> whole = fx::compute(r.spec, 2, convertPacking<double>(*state));
        const LandscapeAnalysis a = analyzeLandscape(whole);
        QCOMPARE(m->analysis.families.size(), a.families.size());
        QVERIFY(m->analysis.cellFamily == a.cellFamily);
        for (int j = 0; j < m->columns; ++j)
            for (int k = 0; k < m->rows; ++k)
                QCOMPARE(m->stress[m->cell(j, k)], double(whole.cell(j, k).stress));
    }

    // Files: drag and drop of a landscape opens it; a file that is no landscape is an error
    // dialog and the landscape before stays; a packing file dropped still opens as a packing.
    void filesOpenByDropAndBadOnesAreErrors() {
        const auto w = windowWithLandscape();
        QVERIFY(w);
        LandscapeController* c = w->landscape();
        const LandscapeMapPtr before = c->view()->map();
        QVERIFY(LandscapeController::isLandscapeFile(landscapeFile()));
        QTemporaryDir dir;
        const QString packing = dir.filePath("p.h5");
        writePacking(packing.toStdString(), convertPacking<long double>(fx::source()));
        QVERIFY(!LandscapeController::isLandscapeFile(packing));
        c->openLandscape(packing);
        QVERIFY(QTest::qWaitFor([&] { return !w->errors().isEmpty(); }, 30000));
        QVERIFY(w->errors().last().contains("Landscape"));
        QVERIFY(QTest::qWaitFor([&] { return !c->job()->busy(); }, 30000));
        QCOMPARE(c->view()->map(), before);
        // Dropped: a landscape file opens as a landscape.
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(landscapeFile())});
        // Qt delivers a drop to the widget that accepted the drag's entry.
        QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton,
                              Qt::NoModifier);
        QApplication::sendEvent(w.get(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(w.get(), &drop);
        QVERIFY(
            QTest::qWaitFor([&] { return c->job()->busy() || c->view()->map() != before; }, 30000));
        QVERIFY(QTest::qWaitFor([&] { return !c->job()->busy(); }, 60000));
        QVERIFY(c->view()->map() != before);
        QCOMPARE(c->view()->map()->columns, fx::analysis().columns);
        // The window still fits a 1280 x 720 screen with the landscape docks.
        const QSize least = w->minimumSizeHint().expandedTo(w->minimumSize());
        QVERIFY2(least.width() <= 1280 && least.height() <= 720,
                 qPrintable(QString("%1x%2").arg(least.width()).arg(least.height())));
    }

    // `jamscope --landscape FILE --landscape-picture OUT`: the view's picture at --size; a bad
    // landscape file is bad input (exit 2) with the reason; --inspect opens a cell before the
    // screenshot.
    void commandLineWritesThePicture() {
        QTemporaryDir dir;
        const QString png = dir.filePath("l.png");
        const ProcessRun r =
            runProgram(JAMSCOPE_APP, {"--landscape", landscapeFile(), "--landscape-picture", png,
                                      "--size", "900x640", "--contours", "1e-4"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QImage(png).size(), QSize(900, 640));
        const QString bad = dir.filePath("bad.h5");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a landscape");
        f.close();
        const ProcessRun b = runProgram(
            JAMSCOPE_APP, {"--landscape", bad, "--landscape-picture", dir.filePath("b.png")});
        QCOMPARE(b.code, 2);
        QVERIFY2(b.err.contains("bad.h5"), qPrintable(b.err));
        QVERIFY(!QFile::exists(dir.filePath("b.png")));
        const ProcessRun u = runProgram(JAMSCOPE_APP, {"--landscape-picture", png});
        QCOMPARE(u.code, 2);
        // --inspect: the window with a cell inspected (as a click), or bad usage outside the grid.
        const LandscapeSpec& spec = fx::landscape().spec;
        const QString shot = dir.filePath("w.png");
        const QString cell = QString("%1,%2")
                                 .arg(spec.strainAxis.value(spec.strainAxis.count / 2), 0, 'g', 17)
                                 .arg(spec.phiAxis.value(spec.phiAxis.count - 2), 0, 'g', 17);
        const ProcessRun i =
            runProgram(JAMSCOPE_APP, {"--landscape", landscapeFile(), "--inspect", cell,
                                      "--screenshot", shot, "--size", "1400x900"});
        QVERIFY2(i.code == 0, qPrintable(i.err));
        QCOMPARE(QImage(shot).size(), QSize(1400, 900));
        const ProcessRun o = runProgram(JAMSCOPE_APP, {"--landscape", landscapeFile(), "--inspect",
                                                       "5,0.1", "--screenshot", shot});
        QCOMPARE(o.code, 2);
        QVERIFY2(o.err.contains("outside the landscape"), qPrintable(o.err));
    }
};

QTEST_MAIN(TestLandscapeApp)
#include "test_landscape_app.moc"
