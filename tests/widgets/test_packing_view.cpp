// The packing view: geometry counts against the frame, what is hidden is not built, coverage of the
// rendered disks against the packing fraction, a reference image, event highlights, the overlay,
// picking, zoom/pan/fit and disks cut by the edge of a zoomed view. Needs an X display: CI runs
// `xvfb-run -a ctest`. The frame rate is measured by jamscope-bench-view (docs/benchmarks.md).
//
// Reference images: tests/baselines/*.png. A missing reference fails the test. The rendered image
// is always written next to the test binary (<name>.actual.png) for inspection; with
// JAMSCOPE_UPDATE_BASELINES=1 it is also copied over the reference (the test still fails on that
// run if the reference was missing or differed).
#include "../common/ImageDifference.hpp"
#include "PackingGeometry.hpp"
#include "PackingView.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "generation/JammingGenerator.hpp"
#include "protocols/QuasistaticProtocol.hpp"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>
#include <random>
#include <sys/resource.h>

using namespace jamscope;

namespace {

using Real = long double;

FramePtr crystalFrame() {
    static FramePtr f = [] {
        CrystalSpec c;
        QuasistaticProtocol<Real> proto(hexagonalCrystal<Real>(c), ProtocolSpec{});
        return std::make_shared<const Frame>(
            makeFrame(proto, proto.state(), proto.record(), 0, true));
    }();
    return f;
}

FramePtr disorderedFrame() {
    static FramePtr f = [] {
        JammingSpec s;
        s.n = 16;
        s.pressure = 1e-4;
        s.seed = 5;
        QuasistaticProtocol<Real> proto(generateJammed<Real>(s).packing, ProtocolSpec{});
        return std::make_shared<const Frame>(
            makeFrame(proto, proto.state(), proto.record(), 0, true));
    }();
    return f;
}

bool isColor(QRgb p, QColor c, int tolerance = 2) {
    return std::abs(qRed(p) - c.red()) <= tolerance &&
           std::abs(qGreen(p) - c.green()) <= tolerance &&
           std::abs(qBlue(p) - c.blue()) <= tolerance;
}

int countColor(const QImage& img, QColor c, int tolerance = 2) {
    int n = 0;
    for (int y = 0; y < img.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x)
            n += isColor(line[x], c, tolerance);
    }
    return n;
}

/// Area in pixels of the cell parallelogram, from the view's own world -> pixel map.
double cellPixelArea(const PackingView& v, const Frame& f) {
    const QPointF o = v.mapFromWorld({0, 0});
    const QPointF a = v.mapFromWorld({f.Lx, 0});
    const QPointF b = v.mapFromWorld({f.gamma * f.Lx, f.Ly});
    const QPointF e1 = a - o, e2 = b - o;
    return std::abs(e1.x() * e2.y() - e1.y() * e2.x());
}

void sendWheel(QWidget* w, QPointF pos, int delta) {
    QWheelEvent e(pos, w->mapToGlobal(pos), QPoint(), QPoint(0, delta), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
    QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

} // namespace

class TestPackingView : public QObject {
    Q_OBJECT
public:
    /// Runs before QApplication exists (QTEST_MAIN): VTK needs a 3.2 core context.
    static void initMain() { PackingView::setDefaultSurfaceFormat(); }

private:
    std::unique_ptr<PackingView> view;

    void showView(int w = 400, int h = 400) {
        view = std::make_unique<PackingView>();
        view->resize(w, h);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
    }

private slots:
    void cleanup() { view.reset(); }

    void geometryFollowsTheFrame_data() {
        QTest::addColumn<int>("which");
        QTest::newRow("crystal") << 0;
        QTest::newRow("disordered N=16") << 1;
    }
    void geometryFollowsTheFrame() {
        QFETCH(int, which);
        const FramePtr f = which == 0 ? crystalFrame() : disorderedFrame();
        QVERIFY(!f->contacts.empty());
        showView();
        view->setFrame(f);
        QCOMPARE(view->drawnDisks(), f->size());
        QCOMPARE(view->drawnContacts(), int(f->contacts.size()));
        QCOMPARE(view->drawnArrows(), 0); // motion hidden by default: no arrows built
        QCOMPARE(view->drawnImageCopies(), 0);

        // Arrows only while the motion is shown, one per disk that moves (not the rattlers).
        view->setShowMotion(true);
        int moving = 0;
        double longest = 0;
        for (int i = 0; i < f->size(); ++i)
            longest = std::max(longest, std::hypot(f->motionX[i], f->motionY[i]));
        for (int i = 0; i < f->size(); ++i)
            if (longest > 1e-9 && std::hypot(f->motionX[i], f->motionY[i]) > 1e-12 * longest)
                ++moving;
        QCOMPARE(view->drawnArrows(), moving);
        if (which == 1) {
            QCOMPARE(moving, f->size() - f->rattlers); // every non-rattler moves under shear
            QVERIFY(moving > 0);
        }
        view->setShowMotion(false);
        QCOMPARE(view->drawnArrows(), 0);

        // Hidden contacts are not built, and come back when shown.
        view->setShowContacts(false);
        QCOMPARE(view->drawnContacts(), 0);
        view->setFrame(f);
        QCOMPARE(view->drawnContacts(), 0);
        view->setShowContacts(true);
        QCOMPARE(view->drawnContacts(), int(f->contacts.size()));

        view->setShowImages(true);
        QCOMPARE(view->drawnImageCopies(), 8);
        QCOMPARE(view->drawnDisks(), f->size()); // images are not counted

        // A colour bar for every colouring but Uniform.
        QVERIFY(!view->colorBarVisible());
        for (DiskColoring c :
             {DiskColoring::Size, DiskColoring::Pressure, DiskColoring::ContactNumber}) {
            view->setColoring(c);
            QVERIFY2(view->colorBarVisible(), qPrintable(toString(c)));
            const QImage img = view->renderImage(QSize(300, 300));
            QCOMPARE(img.size(), QSize(300, 300));
            QVERIFY(countColor(img, PackingView::backgroundColor(), 0) < 300 * 300);
        }
        view->setColoring(DiskColoring::Uniform);
        QVERIFY(!view->colorBarVisible());

        view->setFrame(nullptr);
        QCOMPARE(view->drawnDisks(), 0);
        QCOMPARE(view->drawnContacts(), 0);
    }

    // Under Uniform colouring with contacts hidden and the view fitted, the disks (each drawn once,
    // wrapped into the cell, images hidden) cover the packing fraction of the cell. The fill
    // colour loses the one-pixel outline drawn inside each rim (about 2/R of a disk of R pixels:
    // 4-6 % here), the two-pixel cell outline drawn over the disks it crosses (about 1 %) and
    // the lens overlaps of soft contacts (< 0.5 %): the fill must be within 10 % of phi, and fill
    // plus outline within 3 % (measured: 1.2-1.5 % below phi).
    void coverageMatchesPackingFraction_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QSize>("size");
        QTest::newRow("crystal 400x400") << 0 << QSize(400, 400);
        QTest::newRow("disordered N=16 400x400") << 1 << QSize(400, 400);
        QTest::newRow("disordered N=16 640x360") << 1 << QSize(640, 360);
        // Disks wider than the largest point sprite (255 pixels under llvmpipe): drawn as splats.
        QTest::newRow("disordered N=16 1600x1600") << 1 << QSize(1600, 1600);
    }
    void coverageMatchesPackingFraction() {
        QFETCH(int, which);
        QFETCH(QSize, size);
        const FramePtr f = which == 0 ? crystalFrame() : disorderedFrame();
        showView(size.width(), size.height());
        view->setShowContacts(false);
        view->setShowChanges(false);
        view->setFrame(f);
        view->fitView();
        const QImage img = view->renderImage(size);
        QCOMPARE(img.size(), size);
        const int background = countColor(img, PackingView::backgroundColor(), 0);
        const int fill = countColor(img, PackingView::uniformDiskColor()) +
                         countColor(img, PackingView::rattlerColor());
        const int outline = countColor(img, PackingView::outlineColor());
        QVERIFY2(background > 0 && fill > 0, "blank image");
        const double cell = cellPixelArea(*view, *f);
        const double covered = fill / cell, withOutline = (fill + outline) / cell;
        qInfo("phi = %.4f, fill %.4f, fill + outline %.4f", f->phi, covered, withOutline);
        QVERIFY2(std::abs(covered - f->phi) < 0.10 * f->phi,
                 qPrintable(QString("covered %1 vs phi %2").arg(covered).arg(f->phi)));
        QVERIFY2(std::abs(withOutline - f->phi) < 0.03 * f->phi,
                 qPrintable(QString("with outline %1 vs phi %2").arg(withOutline).arg(f->phi)));
    }

    // The crystal with its contact network and periodic images against the stored reference.
    // Metrics: the mean absolute per-channel difference (fraction of 255) and the fraction of
    // "bad" pixels, some channel off by more than 64 (25 %). Measured against this reference:
    //   identical render 0 / 0; whole image shifted by one pixel 3.8 % / 7.5 %; disks moved by
    //   0.02 sigma 4.5 % / 9.5 %; zoom by 1 % 5.6 % / 11 %; outlines missing 0.7 % / 1.8 %;
    //   periodic images missing 9 % / 20 %; contacts missing 19 % / 40 %; recoloured 29 % / 71 %.
    // Thresholds: mean < 1 % and bad pixels < 1.5 %. Every missing or changed layer fails, while
    // another rasterizer may still move a minority of edge pixels (the reference was made with
    // Mesa llvmpipe under Xvfb, as CI runs it).
    void matchesReferenceImage() {
        showView(400, 400);
        view->setShowImages(true);
        view->setFrame(crystalFrame());
        view->fitView();
        const QImage img = view->renderImage(QSize(400, 400));
        const QString name = "packing_crystal";
        const QString actual = QDir::current().absoluteFilePath(name + ".actual.png");
        QVERIFY(img.save(actual));
        const QString ref = QString(JAMSCOPE_BASELINES) + "/" + name + ".png";
        const bool update = qEnvironmentVariableIntValue("JAMSCOPE_UPDATE_BASELINES") == 1;
        const bool exists = QFile::exists(ref);
        if (update) {
            QFile::remove(ref);
            QVERIFY(img.save(ref));
        }
        QVERIFY2(exists, qPrintable("missing reference image " + ref + " (rendered: " + actual +
                                    "; set JAMSCOPE_UPDATE_BASELINES=1 to store it)"));
        const QImage expected = QImage(ref).convertToFormat(QImage::Format_RGB32);
        QCOMPARE(expected.size(), img.size());
        const ImageDifference d = compareImages(img, expected);
        qInfo("mean abs difference %.4f, bad pixels %.4f", d.meanAbs, d.badPixels);
        QVERIFY2(d.meanAbs < 0.01 && d.badPixels < 0.015,
                 qPrintable(QString("differs from %1: mean %2, bad pixels %3 (rendered: %4)")
                                .arg(ref)
                                .arg(d.meanAbs)
                                .arg(d.badPixels)
                                .arg(actual)));
    }

    // The contacts added and removed at the frame's last event are highlighted: a removed one is
    // drawn from the previous frame, an added one from the frame's own contact.
    void highlightsContactChanges() {
        const FramePtr before = disorderedFrame();
        int removedIndex = -1, addedIndex = -1;
        for (int k = 0; k < int(before->contacts.size()); ++k)
            if (before->contacts[k].backbone) {
                if (removedIndex < 0)
                    removedIndex = k;
                else {
                    addedIndex = k;
                    break;
                }
            }
        QVERIFY(removedIndex >= 0 && addedIndex >= 0);
        auto after = std::make_shared<Frame>(*before);
        after->index = before->index + 1;
        const FrameContact gone = after->contacts[removedIndex];
        after->contacts.erase(after->contacts.begin() + removedIndex);
        const FrameContact& kept = before->contacts[addedIndex];
        ContactChange e;
        e.removed.push_back(PairImage{gone.i, gone.j, gone.n1, gone.n2});
        e.added.push_back(PairImage{kept.i, kept.j, kept.n1, kept.n2});
        after->events.push_back(e);

        showView(400, 400);
        view->setFrame(before);
        QCOMPARE(view->drawnAddedContacts(), 0);
        view->setFrame(after);
        QCOMPARE(view->drawnContacts(), int(after->contacts.size()));
        QCOMPARE(view->drawnAddedContacts(), 1);
        QCOMPARE(view->drawnRemovedContacts(), 1);
        const QImage img = view->renderImage(QSize(400, 400));
        QVERIFY(countColor(img, QColor(0, 170, 60)) > 20);  // added: green
        QVERIFY(countColor(img, QColor(230, 20, 20)) > 20); // removed: red, dashed
        view->setShowChanges(false);
        QCOMPARE(view->drawnAddedContacts(), 0);
        QCOMPARE(view->drawnRemovedContacts(), 0);
        view->setShowChanges(true);
        QCOMPARE(view->drawnRemovedContacts(), 1);
        // Without a previous frame the removed contact is drawn from the disk centres.
        view->setFrame(nullptr);
        view->setFrame(after);
        QCOMPARE(view->drawnRemovedContacts(), 1);
    }

    void overlaysASecondState() {
        const FramePtr f = disorderedFrame();
        auto other = std::make_shared<Frame>(*f);
        for (double& x : other->x)
            x += 0.05;
        showView(400, 400);
        view->setFrame(f);
        QCOMPARE(view->drawnOverlayDisks(), 0);
        view->setOverlay(other);
        QCOMPARE(view->drawnOverlayDisks(), other->size());
        QCOMPARE(view->drawnOverlayContacts(), int(other->contacts.size()));
        const QImage img = view->renderImage(QSize(400, 400));
        QVERIFY(countColor(img, QColor(110, 40, 170)) > 100); // dashed purple outlines
        view->setShowContacts(false);
        QCOMPARE(view->drawnOverlayContacts(), 0);
        QCOMPARE(view->drawnOverlayDisks(), other->size());
        view->setOverlay(nullptr);
        QCOMPARE(view->drawnOverlayDisks(), 0);
    }

    // A uniform field has one colour and one value: said in the colour bar's title, not as
    // five equal ticks (issue 11, item 11).
    void aUniformFieldHasOneValueOnTheColourBar() {
        showView();
        view->setFrame(crystalFrame()); // monodisperse: every diameter is 1
        view->setColoring(DiskColoring::Size);
        QVERIFY(view->colorBarVisible());
        QCOMPARE(view->colorBarTickLabels(), 0);
        QVERIFY2(view->colorBarTitle().contains("uniform") && view->colorBarTitle().contains("1"),
                 qPrintable(view->colorBarTitle()));
        view->setFrame(disorderedFrame());
        // Round ticks (AxisTicks.hpp), as many as the bar's height takes, at most 5.
        QVERIFY(view->colorBarTickLabels() >= 2 && view->colorBarTickLabels() <= 5);
        QCOMPARE(view->colorBarTitle(), QString("diameter"));
    }

    // The colour bar's strip is opaque: the periodic images drawn around the cell stop at it
    // (before, they ran under the bar and its labels).
    void theColourBarStripCoversTheScene() {
        showView(800, 400);
        view->setFrame(disorderedFrame());
        view->setShowImages(true);
        view->setColoring(DiskColoring::Pressure);
        const QImage img = view->renderImage(QSize(800, 400));
        // Left of the bar, inside the strip (the right 17 % of the view; the bar starts 8 % of
        // the strip into it): the background only.
        const int from = int(std::ceil(0.83 * 800)) + 1, to = int(0.83 * 800 + 0.07 * 0.17 * 800);
        QVERIFY(to > from);
        const QImage band = img.copy(from, 0, to - from, img.height());
        QCOMPARE(countColor(band, PackingView::backgroundColor(), 0), band.width() * band.height());
        // Left of the strip the images are drawn.
        const QImage scene = img.copy(from - 40, 0, 30, img.height());
        QVERIFY(countColor(scene, PackingView::backgroundColor(), 0) <
                scene.width() * scene.height());
    }

    void picksDisksAndContacts() {
        const FramePtr f = disorderedFrame();
        showView(400, 400);
        view->setFrame(f);
        view->fitView();
        QSignalSpy disks(view.get(), &PackingView::diskPicked);
        QSignalSpy contacts(view.get(), &PackingView::contactPicked);
        const packing::Cell cell{f->Lx, f->Ly, f->gamma};
        // A click on a disk centre picks the disk.
        for (int i : {0, 7, f->size() - 1}) {
            const packing::Wrapped w = packing::wrapIntoCell(cell, f->x[i], f->y[i]);
            const QPoint p = view->mapFromWorld({w.x, w.y}).toPoint();
            QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, p);
            QCOMPARE(disks.count(), 1);
            QCOMPARE(disks.takeFirst().at(0).toInt(), i);
            QVERIFY(view->describeDisk(i).startsWith(QString("disk %1").arg(i)));
        }
        // A click on the middle of a contact segment picks the contact.
        int tried = 0;
        for (int k = 0; k < int(f->contacts.size()) && tried < 3; ++k) {
            const FrameContact& c = f->contacts[k];
            if (!c.backbone)
                continue;
            const packing::Wrapped w = packing::wrapIntoCell(cell, f->x[c.i], f->y[c.i]);
            const QPointF mid = view->mapFromWorld({w.x + c.dx / 2, w.y + c.dy / 2});
            if (!view->rect().contains(mid.toPoint()))
                continue;
            ++tried;
            QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, mid.toPoint());
            QCOMPARE(contacts.count(), 1);
            QCOMPARE(contacts.takeFirst().at(0).toInt(), k);
            QVERIFY(!view->describeContact(k).isEmpty());
        }
        QVERIFY(tried > 0);
        QCOMPARE(disks.count(), 0);
        // Far outside the cell nothing is picked.
        QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(1, 1));
        QCOMPARE(disks.count() + contacts.count(), 0);
    }

    void zoomsPansAndFits() {
        showView(400, 400);
        view->setFrame(disorderedFrame());
        view->fitView();
        QVERIFY(view->isFitted());
        const QPointF anchor(120, 150);
        const QPointF before = view->mapToWorld(anchor);
        const double span = view->mapToWorld({400, 0}).x() - view->mapToWorld({0, 0}).x();
        sendWheel(view.get(), anchor, 240); // zoom in about the cursor
        QVERIFY(!view->isFitted());
        const QPointF after = view->mapToWorld(anchor);
        QVERIFY(std::abs(after.x() - before.x()) < 1e-9 && std::abs(after.y() - before.y()) < 1e-9);
        const double zoomed = view->mapToWorld({400, 0}).x() - view->mapToWorld({0, 0}).x();
        QVERIFY(zoomed < span / 1.3);

        // Dragging moves the world with the mouse.
        const QPointF grabbed = view->mapToWorld({200, 200});
        sendMouse(view.get(), QEvent::MouseButtonPress, {200, 200}, Qt::LeftButton, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseMove, {230, 210}, Qt::NoButton, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseMove, {250, 220}, Qt::NoButton, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseButtonRelease, {250, 220}, Qt::LeftButton, Qt::NoButton);
        const QPointF dropped = view->mapToWorld({250, 220});
        QVERIFY(std::abs(dropped.x() - grabbed.x()) < 1e-9);
        QVERIFY(std::abs(dropped.y() - grabbed.y()) < 1e-9);

        QTest::mouseDClick(view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(200, 200));
        QVERIFY(view->isFitted());
        const double fitted = view->mapToWorld({400, 0}).x() - view->mapToWorld({0, 0}).x();
        QVERIFY(std::abs(fitted - span) < 1e-9);
    }

    // renderImage at a size other than the widget's draws what a widget of that size draws.
    void rendersAtAnySize() {
        const FramePtr f = disorderedFrame();
        for (QSize s : {QSize(640, 360), QSize(200, 500), QSize(900, 900)}) {
            showView(s.width(), s.height());
            view->setFrame(f);
            const QImage expected = view->renderImage(s);
            view->resize(300, 200);
            QCoreApplication::processEvents();
            const QImage img = view->renderImage(s);
            QCOMPARE(img.size(), s);
            QVERIFY(countColor(img, PackingView::uniformDiskColor()) >
                    0.1 * s.width() * s.height());
            const ImageDifference d = compareImages(img, expected);
            QVERIFY2(d.meanAbs < 0.002, qPrintable(QString("mean difference %1").arg(d.meanAbs)));
            // The widget still paints afterwards.
            const long painted = view->paintCount();
            QSignalSpy swapped(view.get(), &QOpenGLWidget::frameSwapped);
            view->update();
            QVERIFY(swapped.wait(5000));
            QVERIFY(view->paintCount() > painted);
        }
        // A widget that was never shown renders too (headless export).
        PackingView hidden;
        hidden.setFrame(f);
        const QImage img = hidden.renderImage(QSize(320, 240));
        QCOMPARE(img.size(), QSize(320, 240));
        QVERIFY(countColor(img, PackingView::uniformDiskColor()) > 0.1 * 320 * 240);
    }

    // A disk whose centre lies just outside a zoomed view still shows the part inside it (GL
    // drops a point sprite whose centre is out of view; the view then draws splats), in the
    // widget and in an exported image of the same view.
    void drawsDisksCutByTheViewEdge() {
        const FramePtr f = disorderedFrame();
        showView(400, 400);
        view->setShowContacts(false); // the disk's inside is then all disk colour
        view->setFrame(f);
        view->zoomBy(3, QPointF(200, 200));
        // The disk nearest the middle of the cell: the cell's outline does not cross it.
        const packing::Cell cell{f->Lx, f->Ly, f->gamma};
        const double mx = (f->Lx + f->gamma * f->Lx) / 2, my = f->Ly / 2;
        int i = -1;
        packing::Wrapped w;
        for (int k = 0; k < f->size(); ++k) {
            const packing::Wrapped wk = packing::wrapIntoCell(cell, f->x[k], f->y[k]);
            if (f->rattler[k] ||
                (i >= 0 && std::hypot(wk.x - mx, wk.y - my) >= std::hypot(w.x - mx, w.y - my)))
                continue;
            i = k;
            w = wk;
        }
        QVERIFY(i >= 0);
        const double r = f->diameter[i] / 2;
        const QPointF c0 = view->mapFromWorld({w.x, w.y});
        const double rPx = view->mapFromWorld({w.x + r, w.y}).x() - c0.x();
        QVERIFY(rPx > 20);
        view->panBy(QPointF(-0.3 * rPx - c0.x(), 200 - c0.y())); // the centre 0.3 r left of view
        const QPointF c = view->mapFromWorld({w.x, w.y});
        QVERIFY(c.x() < 0);
        for (const QImage& img : {view->grabFramebuffer().convertToFormat(QImage::Format_RGB32),
                                  view->renderImage(QSize(400, 400))}) {
            int inside = 0, disk = 0; // pixels within 0.8 r of the centre (clear of the outline)
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x)
                    if (std::hypot(x + 0.5 - c.x(), y + 0.5 - c.y()) < 0.8 * rPx) {
                        ++inside;
                        disk += isColor(img.pixel(x, y), PackingView::uniformDiskColor());
                    }
            QVERIFY(inside > 0.2 * rPx * rPx);
            QVERIFY2(disk > 0.95 * inside, qPrintable(QString("%1 of %2").arg(disk).arg(inside)));
        }
    }
};

QTEST_MAIN(TestPackingView)
#include "test_packing_view.moc"
