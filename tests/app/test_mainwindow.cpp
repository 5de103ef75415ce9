// The window: choosing a protocol and pressing Step changes the strain shown; selecting an event
// moves the timeline to it and overlays the states on either side; opening a corrupt file shows
// an error and keeps the previous state; the demos stop at their change.
#include "ControlPanel.hpp"
#include "EventTable.hpp"
#include "HelpMenu.hpp"
#include "MainWindow.hpp"
#include "PackingView.hpp"
#include "StatusPanel.hpp"
#include "Timeline.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "io/PackingFile.hpp"
#include "packing/Interaction.hpp"
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>

using namespace jamscope;

namespace {

bool waitForFrame(MainWindow& w, long index, int ms = 60000) {
    return QTest::qWaitFor([&] { return w.shownFrame() && w.shownFrame()->index >= index; }, ms);
}

QAction* action(MainWindow& w, const QString& text) {
    for (QAction* a : w.findChildren<QAction*>())
        if (a->text() == text)
            return a;
    return nullptr;
}

// The non-modal help dialog of this name once it is shown, else null.
QMessageBox* helpDialog(MainWindow& w, const QString& name) {
    QMessageBox* box = nullptr;
    const bool shown = QTest::qWaitFor(
        [&] {
            box = w.findChild<QMessageBox*>(name);
            return box && box->isVisible();
        },
        5000);
    return shown ? box : nullptr;
}

// Types text into a line edit of the controls and leaves it (Return).
void typeInto(MainWindow& w, const QString& field, const QString& text) {
    auto* edit = w.controls()->findChild<QLineEdit*>(field);
    QVERIFY(edit);
    edit->setFocus();
    edit->selectAll();
    QTest::keyClicks(edit, text);
    QTest::keyClick(edit, Qt::Key_Return);
}

// The 4 x 4 crystal at phi = 0.92 (p = 0.0125, far from the presets' 1e-4), written to path;
// returns its pressure. With a kick, disk 0 is moved off its place first.
double writeCrystal(const QString& path, double kick = 0) {
    CrystalSpec c;
    c.phi = 0.92;
    Packing<long double> p = hexagonalCrystal<long double>(c);
    p.positions[0] += kick;
    writePacking(path.toStdString(), p);
    Interaction<long double> interaction;
    return double(virialPressure(interaction.contacts(p), p.alpha, p.box.area()));
}

// A headless window showing the first frame of this preset (null if it does not come).
std::unique_ptr<MainWindow> windowOn(const QString& preset) {
    auto w = std::make_unique<MainWindow>();
    w->setHeadless(true);
    w->show();
    w->openPreset(preset);
    return waitForFrame(*w, 0) ? std::move(w) : nullptr;
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void stepChangesTheStrainShown() {
        const auto w = windowOn("crystal");
        QVERIFY(w);
        QVERIFY(w->shownFrame()->protocol == Protocol::Polydispersity);
        // Choose simple shear in the controls, then Step.
        auto* protocol = w->controls()->findChildren<QComboBox*>().first();
        protocol->setCurrentIndex(protocol->findData(int(Protocol::Shear)));
        QVERIFY(
            QTest::qWaitFor([&] { return w->shownFrame()->protocol == Protocol::Shear; }, 30000));
        const double before = w->shownFrame()->strain;
        const long index = w->shownFrame()->index;
        action(*w, "Step")->trigger();
        QVERIFY(waitForFrame(*w, index + 1));
        QVERIFY(w->shownFrame()->strain > before);
        QCOMPARE(w->shownFrame()->strainName, std::string("gamma"));
        QVERIFY(w->errors().isEmpty());
    }

    void selectingAnEventMovesTheTimeline() {
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        w->engine().run(0.006); // through the jump near 0.0039
        QVERIFY(QTest::qWaitFor([&] { return w->events()->model()->rowCount() >= 1; }, 60000));
        QVERIFY(QTest::qWaitFor([&] { return !w->engine().worker()->running(); }, 60000));
        QVERIFY(waitForFrame(*w, 60));
        w->events()->selectRow(0);
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->index < 60; }, 5000));
        const long after = w->shownFrame()->index;
        QVERIFY(!w->shownFrame()->events.empty());
        QCOMPARE(w->timeline()->current(), after);
        QVERIFY(std::abs(w->shownFrame()->events[0].strain - 0.0038878) < 1e-6);
    }

    // Stepping back over a change cuts it from the table and the timeline; stepping forward
    // again finds it once.
    void steppingBackOverAnEventRemovesIt() {
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        w->engine().run(0.0042); // through the jump near 0.0039, in steps of 1e-4
        QVERIFY(QTest::qWaitFor([&] { return !w->engine().worker()->running(); }, 60000));
        QVERIFY(waitForFrame(*w, 42));
        QCOMPARE(w->events()->eventCount(), 1);
        QCOMPARE(w->timeline()->eventMarkCount(), 1);
        for (int k = 0; k < 5; ++k)
            action(*w, "Step back")->trigger();
        QVERIFY(QTest::qWaitFor(
            [&] { return w->shownFrame()->index == 37 && w->events()->eventCount() == 0; }, 10000));
        QCOMPARE(w->timeline()->eventMarkCount(), 0);
        w->engine().run(0.0042);
        QVERIFY(QTest::qWaitFor([&] { return !w->engine().worker()->running(); }, 60000));
        QVERIFY(waitForFrame(*w, 42));
        QCOMPARE(w->events()->eventCount(), 1);
        QCOMPARE(w->timeline()->eventMarkCount(), 1);
        QVERIFY(std::abs(w->events()->eventModel()->event(0).strain - 0.0038878) < 1e-6);
    }

    // Reverse is kept when a control changes, the precision included (issue 11, item 5): the
    // session settings have one owner, the engine thread, and the controls only send their own
    // choices.
    void reverseSurvivesAChangeOfTheControls() {
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        const double start = w->shownFrame()->strain;
        action(*w, "Reverse")->trigger();
        auto* step = w->controls()->findChild<QLineEdit*>("step");
        QVERIFY(step);
        step->setText("2e-4");
        QVERIFY(QMetaObject::invokeMethod(step, "editingFinished"));
        auto* precision = w->controls()->findChild<QComboBox*>("precision");
        precision->setCurrentIndex(precision->findData(int(Precision::Double)));
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->precision == "double"; }, 30000));
        const long index = w->shownFrame()->index;
        action(*w, "Step")->trigger();
        QVERIFY(waitForFrame(*w, index + 1));
        QVERIFY2(std::abs(w->shownFrame()->strain - (start - 2e-4)) < 1e-12,
                 qPrintable(QString::number(w->shownFrame()->strain, 'g', 17)));
        QCOMPARE(precision->currentData().toInt(), int(Precision::Double));
        QVERIFY(w->errors().isEmpty());
    }

    // Opening a file while a preset runs at fixed pressure shows the file as it is, at fixed
    // phi; the controls, the guide and the inspector follow (issue 11, item 8).
    void openShowsTheFileAsItIs() {
        QTemporaryDir dir;
        const QString path = dir.filePath("crystal-0.92.h5");
        const double pressure = writeCrystal(path);
        QVERIFY(pressure > 0.01);
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        QVERIFY(w->shownFrame()->ensemble == Ensemble::FixedPressure);
        w->packingView()->diskPicked(3);
        QVERIFY(w->inspectorText().contains("Disk 3"));
        w->openFile(path);
        QVERIFY(QTest::qWaitFor([&] { return w->guideText().contains("crystal-0.92.h5"); }, 30000));
        const FramePtr f = w->shownFrame();
        QCOMPARE(f->size(), 16);
        QVERIFY2(std::abs(f->phi - 0.92) < 1e-12, qPrintable(QString::number(f->phi, 'g', 17)));
        QVERIFY(f->ensemble == Ensemble::FixedPhi);
        QVERIFY2(std::abs(f->pressure - pressure) < 1e-12 * pressure,
                 qPrintable(QString::number(f->pressure, 'g', 17)));
        auto* ensemble = w->controls()->findChild<QComboBox*>("ensemble");
        QVERIFY(QTest::qWaitFor(
            [&] { return ensemble->currentData().toInt() == int(Ensemble::FixedPhi); }, 5000));
        QVERIFY(!w->guideText().contains("Shear at fixed pressure"));
        QVERIFY(!w->guideText().contains("force balance"));
        QVERIFY2(!w->inspectorText().contains("Disk 3"), qPrintable(w->inspectorText()));
        QVERIFY(w->errors().isEmpty());
    }

    // A file out of force balance is minimized (at fixed phi), and the guide says so.
    void openSaysWhenTheFileIsMinimized() {
        QTemporaryDir dir;
        const QString path = dir.filePath("kicked.h5");
        writeCrystal(path, 0.01);
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.openFile(path);
        QVERIFY(QTest::qWaitFor([&] { return w.guideText().contains("kicked.h5"); }, 30000));
        QVERIFY2(w.guideText().contains("not in force balance"), qPrintable(w.guideText()));
        QVERIFY(std::abs(w.shownFrame()->phi - 0.92) < 1e-12);
    }

    // The default preset's first state has a negative modulus along the fixed-pressure path
    // (-0.000905) and is stable: no warning, and the status names the modulus it shows
    // (issue 11, item 9).
    void aNegativeModulusAlongThePathIsNoWarning() {
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        QVERIFY(w->shownFrame()->modulus < 0 && w->shownFrame()->stable);
        QVERIFY2(!w->status()->warningVisible(), qPrintable(w->status()->warningText()));
        const QString text = w->status()->text();
        QVERIFY2(text.contains("G_γ = -0.000904957") && text.contains("along the fixed-p path"),
                 qPrintable(text));
        QCOMPARE(
            w->events()->eventModel()->headerData(EventTableModel::ModulusColumn, Qt::Horizontal),
            QVariant(QString("ΔG_γ")));
        QCOMPARE(
            w->events()->eventModel()->headerData(EventTableModel::EnergyColumn, Qt::Horizontal),
            QVariant(QString("ΔH")));
    }

    // Issue 11, item 10: the read-out of the strain and the direction.
    void theReadoutShowsStrainAndDirection() {
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        QVERIFY(QTest::qWaitFor([&] { return w->readoutText().contains("Run stops at γ = 0.015"); },
                                5000));
        QVERIFY2(w->readoutText().contains("γ = 0") && w->readoutText().contains("forward"),
                 qPrintable(w->readoutText()));
        action(*w, "Reverse")->trigger();
        QVERIFY(QTest::qWaitFor([&] { return w->readoutText().contains("backward"); }, 5000));
        QVERIFY2(w->readoutText().contains("until paused"), qPrintable(w->readoutText()));
        action(*w, "Step")->trigger();
        QVERIFY(waitForFrame(*w, 1));
        QVERIFY2(w->readoutText().contains("γ = -0.0001"), qPrintable(w->readoutText()));
        // Shown whole: the toolbar gives the label the width of its text.
        const auto* label = w->findChild<QLabel*>("readout");
        QVERIFY(label->width() >= label->fontMetrics().horizontalAdvance(label->text()));
    }

    // The inspector follows the frame shown, and the picked disk is ringed in the view.
    void theInspectorFollowsTheFrameShown() {
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        w->engine().run(0.006); // through the jump near 0.0039
        QVERIFY(QTest::qWaitFor([&] { return !w->engine().worker()->running(); }, 60000));
        QVERIFY(waitForFrame(*w, 60));
        QCOMPARE(w->packingView()->drawnHighlights(), 0);
        w->packingView()->diskPicked(2);
        QCOMPARE(w->packingView()->drawnHighlights(), 1);
        QVERIFY(w->inspectorText().contains(QString::number(w->shownFrame()->x[2], 'g', 8)));
        w->events()->selectRow(0);
        QVERIFY(QTest::qWaitFor([&] { return w->shownFrame()->index < 60; }, 5000));
        const FramePtr f = w->shownFrame();
        QVERIFY2(w->inspectorText().contains(QString::number(f->x[2], 'g', 8)) &&
                     w->inspectorText().contains(QString("in frame %1").arg(f->index)),
                 qPrintable(w->inspectorText()));
        QCOMPARE(w->packingView()->drawnHighlights(), 1);
        // The ring is drawn: its colour is in the rendered view.
        const QImage image = w->packingView()->renderImage({400, 400});
        int ring = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                ring += image.pixelColor(x, y) == PackingView::highlightColor();
        QVERIFY2(ring > 50, qPrintable(QString::number(ring)));
    }

    // New packing: a progress dialog fed by the generator; Cancel stops it and the previous
    // session stays, usable.
    void newPackingShowsProgressAndCancels() {
        const auto w = windowOn("point");
        QVERIFY(w);
        const FramePtr before = w->shownFrame();
        GenerateRequest big;
        big.jamming.n = 4096; // a minute or more to generate
        big.jamming.pressure = 1e-4;
        w->startGeneration(big);
        QVERIFY(w->generationProgress() && w->generationProgress()->isVisible());
        QVERIFY(QTest::qWaitFor(
            [&] { return w->generationProgress()->labelText().contains("φ = "); }, 30000));
        QVERIFY(w->engine().worker()->running());
        auto* cancel = w->generationProgress()->findChild<QPushButton*>();
        QVERIFY(cancel && cancel->text().contains("Cancel"));
        cancel->click();
        QVERIFY(QTest::qWaitFor([&] { return !w->engine().worker()->running(); }, 30000));
        QVERIFY(QTest::qWaitFor([&] { return !w->generationProgress(); }, 5000));
        QCOMPARE(w->shownFrame(), before);
        QVERIFY(w->errors().isEmpty());
        action(*w, "Step")->trigger();
        QVERIFY(waitForFrame(*w, 1));
        QCOMPARE(w->shownFrame()->size(), 8);
    }

    // A step of 0 is refused with a message; the step in force stays.
    void aZeroStepIsRefused() {
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        QVERIFY(QTest::qWaitFor([&] { return w->controls()->shownSettings().step == 1e-4; }, 5000));
        typeInto(*w, "step", "0");
        const QString why = w->controls()->inputError();
        QVERIFY2(why.contains("step") && why.contains("'0'") && why.contains("0.0001"),
                 qPrintable(why));
        QCOMPARE(w->controls()->findChild<QLineEdit*>("step")->text(), QString("0.0001"));
        typeInto(*w, "step", "2e-4");
        QVERIFY(w->controls()->inputError().isEmpty());
        action(*w, "Step")->trigger();
        QVERIFY(waitForFrame(*w, 1));
        QVERIFY(std::abs(w->shownFrame()->strain - 2e-4) < 1e-12);
        typeInto(*w, "stopAt", "abc");
        QVERIFY(w->controls()->inputError().contains("'abc'"));
        QCOMPARE(w->controls()->findChild<QLineEdit*>("stopAt")->text(), QString("0.015"));
    }

    // Every dock and the toolbar come back from the View menu; Help has the shortcuts, the
    // paper and About.
    void viewAndHelpMenus() {
        MainWindow w;
        w.setHeadless(true);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QStringList docks{"Controls", "Plots", "Guide", "Events and timeline"};
        for (const QString& name : docks) {
            QDockWidget* d = nullptr;
            for (QDockWidget* c : w.findChildren<QDockWidget*>())
                if (c->windowTitle() == name)
                    d = c;
            QVERIFY2(d, qPrintable(name));
            d->close();
            QVERIFY(!d->isVisible());
            QAction* a = d->toggleViewAction();
            QVERIFY(w.menuBar()->actions().size() > 0);
            bool listed = false;
            for (QAction* m : w.menuBar()->actions())
                if (m->text() == "&View")
                    listed = m->menu()->actions().contains(a);
            QVERIFY2(listed, qPrintable(name));
            a->trigger();
            QVERIFY(d->isVisible());
        }
        QToolBar* bar = w.findChild<QToolBar*>("runbar");
        bar->close();
        bar->toggleViewAction()->trigger();
        QVERIFY(bar->isVisible());

        action(w, "&Keyboard shortcuts")->trigger();
        QMessageBox* keys = helpDialog(w, "shortcuts");
        QVERIFY(keys);
        QVERIFY2(keys->text().contains("Step back") && keys->text().contains("Ctrl+R") &&
                     keys->text().contains("wheel"),
                 qPrintable(keys->text()));
        action(w, "The &paper")->trigger();
        QMessageBox* paper = helpDialog(w, "paper");
        QVERIFY(paper);
        QVERIFY(paper->text().contains("Tuckman") && paper->text().contains("GammaPressure"));
        action(w, "&About Jamscope")->trigger();
        QMessageBox* about = helpDialog(w, "about");
        QVERIFY(about);
        QVERIFY(about->text().contains(jamscopeVersion()));
        QVERIFY(!jamscopeVersion().isEmpty());
    }

    // The window fits a 1280 x 720 projector (issue 11, item 11): its minimum size, menus,
    // toolbar, docks and status bar included, and what it shows when resized to it.
    void theWindowFitsA1280x720Projector() {
        const auto w = windowOn("gamma-pressure");
        QVERIFY(w);
        QStringList sizes;
        for (QDockWidget* d : w->findChildren<QDockWidget*>())
            sizes << QString("%1 %2x%3")
                         .arg(d->objectName())
                         .arg(d->minimumSizeHint().width())
                         .arg(d->minimumSizeHint().height());
        const QSize least = w->minimumSizeHint().expandedTo(w->minimumSize());
        QVERIFY2(least.width() <= 1280 && least.height() <= 720,
                 qPrintable(QString("needs %1x%2; docks: %3")
                                .arg(least.width())
                                .arg(least.height())
                                .arg(sizes.join(", "))));
        w->resize(1280, 720);
        QVERIFY(QTest::qWaitFor([&] { return w->size() == QSize(1280, 720); }, 5000));
        QCOMPARE(w->grab().size(), QSize(1280, 720));
    }

    void corruptFileKeepsThePreviousState() {
        const auto w = windowOn("point");
        QVERIFY(w);
        const FramePtr before = w->shownFrame();
        QTemporaryDir dir;
        const QString bad = dir.filePath("corrupt.h5");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not an HDF5 file");
        f.close();
        w->openFile(bad);
        QVERIFY(QTest::qWaitFor([&] { return !w->errors().isEmpty(); }, 10000));
        QVERIFY(w->errors().last().contains("corrupt.h5"));
        QTest::qWait(200);
        QCOMPARE(w->shownFrame(), before);
        QCOMPARE(w->shownFrame()->size(), 8);
    }

    void pointDemoStopsAtItsChange() {
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.startDemo(pointChangeDemo());
        QVERIFY(QTest::qWaitFor([&] { return w.shownFrame() && !w.shownFrame()->events.empty(); },
                                120000));
        const ContactChange& e = w.shownFrame()->events.front();
        QVERIFY(e.type == ChangeType::Point);
        QCOMPARE(int(e.added.size()), 1);
        QVERIFY(std::abs(e.strain - 0.7267049) < 1e-6);
        QTest::qWait(300); // the demo stays paused
        QVERIFY(!w.engine().worker()->running());
        QCOMPARE(w.shownFrame()->index, w.engine().worker()->frameCount() - 1);
    }
};

int main(int argc, char** argv) {
    PackingView::setDefaultSurfaceFormat(); // as the app
    QApplication app(argc, argv);
    TestMainWindow t;
    return QTest::qExec(&t, argc, argv);
}
#include "test_mainwindow.moc"
