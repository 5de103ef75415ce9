// The window: choosing a protocol and pressing Step changes the strain shown; selecting an event
// moves the timeline to it and overlays the states on either side; opening a corrupt file shows
// an error and keeps the previous state; the demos stop at their change.
#include "ControlPanel.hpp"
#include "EventTable.hpp"
#include "MainWindow.hpp"
#include "PackingView.hpp"
#include "StatusPanel.hpp"
#include "Timeline.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "io/PackingFile.hpp"
#include "packing/Interaction.hpp"
#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QMenuBar>
#include <QTemporaryDir>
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

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void stepChangesTheStrainShown() {
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.openPreset("crystal");
        QVERIFY(waitForFrame(w, 0));
        QVERIFY(w.shownFrame()->protocol == Protocol::Polydispersity);
        // Choose simple shear in the controls, then Step.
        auto* protocol = w.controls()->findChildren<QComboBox*>().first();
        protocol->setCurrentIndex(protocol->findData(int(Protocol::Shear)));
        QVERIFY(
            QTest::qWaitFor([&] { return w.shownFrame()->protocol == Protocol::Shear; }, 30000));
        const double before = w.shownFrame()->strain;
        const long index = w.shownFrame()->index;
        action(w, "Step")->trigger();
        QVERIFY(waitForFrame(w, index + 1));
        QVERIFY(w.shownFrame()->strain > before);
        QCOMPARE(w.shownFrame()->strainName, std::string("gamma"));
        QVERIFY(w.errors().isEmpty());
    }

    void selectingAnEventMovesTheTimeline() {
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.openPreset("gamma-pressure");
        QVERIFY(waitForFrame(w, 0));
        w.engine().run(0.006); // through the jump near 0.0039
        QVERIFY(QTest::qWaitFor([&] { return w.events()->model()->rowCount() >= 1; }, 60000));
        QVERIFY(QTest::qWaitFor([&] { return !w.engine().worker()->running(); }, 60000));
        QVERIFY(waitForFrame(w, 60));
        w.events()->selectRow(0);
        QVERIFY(QTest::qWaitFor([&] { return w.shownFrame()->index < 60; }, 5000));
        const long after = w.shownFrame()->index;
        QVERIFY(!w.shownFrame()->events.empty());
        QCOMPARE(w.timeline()->current(), after);
        QVERIFY(std::abs(w.shownFrame()->events[0].strain - 0.0038878) < 1e-6);
    }

    // Stepping back over a change cuts it from the table and the timeline; stepping forward
    // again finds it once.
    void steppingBackOverAnEventRemovesIt() {
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.openPreset("gamma-pressure");
        QVERIFY(waitForFrame(w, 0));
        w.engine().run(0.0042); // through the jump near 0.0039, in steps of 1e-4
        QVERIFY(QTest::qWaitFor([&] { return !w.engine().worker()->running(); }, 60000));
        QVERIFY(waitForFrame(w, 42));
        QCOMPARE(w.events()->eventCount(), 1);
        QCOMPARE(w.timeline()->eventMarkCount(), 1);
        for (int k = 0; k < 5; ++k)
            action(w, "Step back")->trigger();
        QVERIFY(QTest::qWaitFor(
            [&] { return w.shownFrame()->index == 37 && w.events()->eventCount() == 0; }, 10000));
        QCOMPARE(w.timeline()->eventMarkCount(), 0);
        w.engine().run(0.0042);
        QVERIFY(QTest::qWaitFor([&] { return !w.engine().worker()->running(); }, 60000));
        QVERIFY(waitForFrame(w, 42));
        QCOMPARE(w.events()->eventCount(), 1);
        QCOMPARE(w.timeline()->eventMarkCount(), 1);
        QVERIFY(std::abs(w.events()->eventModel()->event(0).strain - 0.0038878) < 1e-6);
    }

    // Reverse is kept when a control changes, the precision included (issue 11, item 5): the
    // session settings have one owner, the engine thread, and the controls only send their own
    // choices.
    void reverseSurvivesAChangeOfTheControls() {
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.openPreset("gamma-pressure");
        QVERIFY(waitForFrame(w, 0));
        const double start = w.shownFrame()->strain;
        action(w, "Reverse")->trigger();
        auto* step = w.controls()->findChild<QLineEdit*>("step");
        QVERIFY(step);
        step->setText("2e-4");
        QVERIFY(QMetaObject::invokeMethod(step, "editingFinished"));
        auto* precision = w.controls()->findChild<QComboBox*>("precision");
        precision->setCurrentIndex(precision->findData(int(Precision::Double)));
        QVERIFY(QTest::qWaitFor([&] { return w.shownFrame()->precision == "double"; }, 30000));
        const long index = w.shownFrame()->index;
        action(w, "Step")->trigger();
        QVERIFY(waitForFrame(w, index + 1));
        QVERIFY2(std::abs(w.shownFrame()->strain - (start - 2e-4)) < 1e-12,
                 qPrintable(QString::number(w.shownFrame()->strain, 'g', 17)));
        QCOMPARE(precision->currentData().toInt(), int(Precision::Double));
        QVERIFY(w.errors().isEmpty());
    }

    // Opening a file while a preset runs at fixed pressure shows the file as it is, at fixed
    // phi; the controls, the guide and the inspector follow (issue 11, item 8).
    void openShowsTheFileAsItIs() {
        QTemporaryDir dir;
        const QString path = dir.filePath("crystal-0.92.h5");
        const double pressure = writeCrystal(path);
        QVERIFY(pressure > 0.01);
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.openPreset("gamma-pressure");
        QVERIFY(waitForFrame(w, 0));
        QVERIFY(w.shownFrame()->ensemble == Ensemble::FixedPressure);
        w.packingView()->diskPicked(3);
        QVERIFY(w.inspectorText().contains("Disk 3"));
        w.openFile(path);
        QVERIFY(QTest::qWaitFor([&] { return w.guideText().contains("crystal-0.92.h5"); }, 30000));
        const FramePtr f = w.shownFrame();
        QCOMPARE(f->size(), 16);
        QVERIFY2(std::abs(f->phi - 0.92) < 1e-12, qPrintable(QString::number(f->phi, 'g', 17)));
        QVERIFY(f->ensemble == Ensemble::FixedPhi);
        QVERIFY2(std::abs(f->pressure - pressure) < 1e-12 * pressure,
                 qPrintable(QString::number(f->pressure, 'g', 17)));
        auto* ensemble = w.controls()->findChild<QComboBox*>("ensemble");
        QVERIFY(QTest::qWaitFor(
            [&] { return ensemble->currentData().toInt() == int(Ensemble::FixedPhi); }, 5000));
        QVERIFY(!w.guideText().contains("Shear at fixed pressure"));
        QVERIFY(!w.guideText().contains("force balance"));
        QVERIFY2(!w.inspectorText().contains("Disk 3"), qPrintable(w.inspectorText()));
        QVERIFY(w.errors().isEmpty());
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
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.openPreset("gamma-pressure");
        QVERIFY(waitForFrame(w, 0));
        QVERIFY(w.shownFrame()->modulus < 0 && w.shownFrame()->stable);
        QVERIFY2(!w.status()->warningVisible(), qPrintable(w.status()->warningText()));
        const QString text = w.status()->text();
        QVERIFY2(text.contains("G_γ = -0.000904957") && text.contains("along the fixed-p path"),
                 qPrintable(text));
        QCOMPARE(
            w.events()->eventModel()->headerData(EventTableModel::ModulusColumn, Qt::Horizontal),
            QVariant(QString("ΔG_γ")));
        QCOMPARE(
            w.events()->eventModel()->headerData(EventTableModel::EnergyColumn, Qt::Horizontal),
            QVariant(QString("ΔH")));
    }

    void corruptFileKeepsThePreviousState() {
        MainWindow w;
        w.setHeadless(true);
        w.show();
        w.openPreset("point");
        QVERIFY(waitForFrame(w, 0));
        const FramePtr before = w.shownFrame();
        QTemporaryDir dir;
        const QString bad = dir.filePath("corrupt.h5");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not an HDF5 file");
        f.close();
        w.openFile(bad);
        QVERIFY(QTest::qWaitFor([&] { return !w.errors().isEmpty(); }, 10000));
        QVERIFY(w.errors().last().contains("corrupt.h5"));
        QTest::qWait(200);
        QCOMPARE(w.shownFrame(), before);
        QCOMPARE(w.shownFrame()->size(), 8);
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
