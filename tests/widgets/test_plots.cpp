// The live plots, the event table, the timeline and the status panel, fed with frames of a real
// run: the hexagonal crystal under polydispersity strain at fixed phi (48 contacts against 31
// isostatic, a few point changes up to eta = 0.05).
#include "AxisTicks.hpp"
#include "EventTable.hpp"
#include "PlotPanel.hpp"
#include "PlotPanelStyle.hpp"
#include "StatusPanel.hpp"
#include "Timeline.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "protocols/StrainRun.hpp"
#include "session/Frame.hpp"

#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QImage>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

using namespace jamscope;

namespace {

struct Session {
    std::vector<FramePtr> frames;
    std::vector<ContactChange> events;
};

Session crystalSession() {
    CrystalSpec c;
    auto p = hexagonalCrystal<long double>(c);
    ProtocolSpec s;
    s.protocol = Protocol::Polydispersity;
    QuasistaticProtocol<long double> proto(p, s);
    RunSettings rs;
    rs.target = 0.05;
    rs.step = 0.001;
    RunCallbacks<long double> cb;
    const RunResult<long double> r = runStrain(proto, rs, cb);
    Session out;
    out.events = r.events;
    for (std::size_t k = 0; k < r.records.size(); ++k) {
        Frame f = makeFrame(proto, r.states[k], r.records[k], static_cast<long>(k), false);
        // stepIndex is the index of the record that follows the change (StrainRun.cpp).
        for (const ContactChange& e : r.events)
            if (e.stepIndex == static_cast<int>(k))
                f.events.push_back(e);
        out.frames.push_back(std::make_shared<const Frame>(std::move(f)));
    }
    return out;
}

int countType(const std::vector<ContactChange>& events, ChangeType t) {
    int n = 0;
    for (const auto& e : events)
        n += e.type == t;
    return n;
}

QStringList readLines(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return {};
    QStringList lines = QString::fromUtf8(f.readAll()).split('\n');
    if (!lines.isEmpty() && lines.last().isEmpty())
        lines.removeLast();
    return lines;
}

bool sameColor(QRgb a, const QColor& b, int tolerance = 8) {
    return std::abs(qRed(a) - b.red()) <= tolerance &&
           std::abs(qGreen(a) - b.green()) <= tolerance &&
           std::abs(qBlue(a) - b.blue()) <= tolerance;
}

} // namespace

class TestPlots : public QObject {
    Q_OBJECT

    Session s_;
    int points_ = 0;

private slots:
    void initTestCase() {
        s_ = crystalSession();
        QCOMPARE(s_.frames.size(), std::size_t(51));
        QVERIFY(s_.events.size() >= 2);
        std::size_t attached = 0;
        for (const auto& f : s_.frames)
            attached += f->events.size();
        QCOMPARE(attached, s_.events.size());
        points_ = countType(s_.events, ChangeType::Point);
        QCOMPARE(points_, static_cast<int>(s_.events.size())); // the crystal: point changes only
        QCOMPARE(s_.frames[0]->contactCount, 48);
        QCOMPARE(s_.frames[0]->contactsIso, 31);
    }

    void appendedFramesAreDrawnWithEventMarkers() {
        PlotPanel panel;
        for (const auto& f : s_.frames)
            panel.appendFrame(f);
        const int n = static_cast<int>(s_.frames.size());
        QCOMPARE(panel.frameCount(), long(n));
        for (int c = 0; c < PlotPanel::curveCount; ++c)
            QCOMPARE(panel.series(PlotPanel::Curve(c))->count(), n);
        for (int k = 0; k < n; ++k) {
            const Frame& f = *s_.frames[k];
            // U or H is drawn relative to the first frame's value.
            QCOMPARE(panel.series(PlotPanel::EnergyCurve)->at(k),
                     QPointF(f.strain, f.energy - s_.frames[0]->energy));
            QCOMPARE(panel.series(PlotPanel::StressCurve)->at(k).y(), f.stress);
            QCOMPARE(panel.series(PlotPanel::ModulusCurve)->at(k).y(), f.modulus);
            QCOMPARE(panel.series(PlotPanel::ModulusAffineCurve)->at(k).y(), f.modulusAffine);
            QCOMPARE(panel.series(PlotPanel::ContactCurve)->at(k).y(), f.z - f.zIso);
        }
        QCOMPARE(panel.eventMarkerCount(), static_cast<int>(s_.events.size()));
        QCOMPARE(panel.eventMarkerCount(ChangeType::Point), points_);
        QCOMPARE(panel.eventMarkerCount(ChangeType::Jump), 0);
        for (int p = 0; p < PlotPanel::plotCount; ++p) {
            QScatterSeries* pts = panel.eventSeries(PlotPanel::Plot(p), ChangeType::Point);
            QScatterSeries* jumps = panel.eventSeries(PlotPanel::Plot(p), ChangeType::Jump);
            QCOMPARE(pts->count(), points_);
            QCOMPARE(jumps->count(), 0);
            QCOMPARE(pts->color(), QColor(31, 119, 180));
            QCOMPARE(jumps->color(), QColor(214, 39, 40));
            for (int k = 0; k < points_; ++k)
                QCOMPARE(pts->at(k).x(), s_.events[k].strain);
            // The legend names both kinds.
            QCOMPARE(panel.chart(PlotPanel::Plot(p))->legend()->markers(pts).size(), 1);
            QCOMPARE(pts->name(), QString("point change"));
            QCOMPARE(jumps->name(), QString("jump change"));
            // Axes: strain labelled eta, every value inside the ranges.
            QCOMPARE(panel.axisX(PlotPanel::Plot(p))->titleText(), QString("η"));
            QCOMPARE(panel.axisX(PlotPanel::Plot(p))->min(), s_.frames.front()->strain);
            QCOMPARE(panel.axisX(PlotPanel::Plot(p))->max(), s_.frames.back()->strain);
        }
        for (int c = 0; c < PlotPanel::curveCount; ++c) {
            QLineSeries* s = panel.series(PlotPanel::Curve(c));
            const QValueAxis* y = qobject_cast<QValueAxis*>(s->attachedAxes().at(1));
            QVERIFY(y);
            for (int k = 0; k < s->count(); ++k)
                QVERIFY(s->at(k).y() >= y->min() && s->at(k).y() <= y->max());
        }
        // Markers sit on the curves: between the values of the frames bracketing the event.
        for (int k = 0; k < points_; ++k) {
            const ContactChange& e = s_.events[k];
            const Frame& a = *s_.frames[e.stepIndex - 1];
            const Frame& b = *s_.frames[e.stepIndex];
            const double y =
                panel.eventSeries(PlotPanel::ModulusPlot, ChangeType::Point)->at(k).y();
            QVERIFY(y >= std::min(a.modulus, b.modulus) - 1e-15);
            QVERIFY(y <= std::max(a.modulus, b.modulus) + 1e-15);
        }
        QCOMPARE(panel.curveName(PlotPanel::EnergyCurve), QString("U"));
        QCOMPARE(panel.curveName(PlotPanel::StressCurve), QString("Σ_η"));
        QCOMPARE(panel.curveName(PlotPanel::ModulusCurve), QString("G_η"));
        QCOMPARE(panel.chart(PlotPanel::ModulusPlot)->title(), QString("G_η at fixed φ"));
        QCOMPARE(panel.axisY(PlotPanel::ContactPlot)->titleText(), QString("z − z_iso"));
    }

    // Round ticks (issue 11, item 11): 0 is exactly 0, labels have the digits that tell them
    // apart and no more, and the strain axis has at most three.
    void roundTicksAreExactAndShort() {
        double lo = -0.1 + 1e-17, hi = 0.3 - 2e-17;
        AxisTicks t = roundRange(lo, hi, 5);
        QCOMPARE(t.labels, QStringList({"-0.1", "0", "0.1", "0.2", "0.3"}));
        QVERIFY(t.values[1] == 0.0);
        QCOMPARE(lo, -0.1);
        lo = -4.1e-7;
        hi = 4.3e-7;
        t = roundRange(lo, hi, 5);
        QCOMPARE(t.labels, QStringList({"-5e-07", "0", "5e-07"}));
        QCOMPARE(roundTicks(0, 0.00388779, 3).labels, QStringList({"0", "0.002"}));
        QCOMPARE(roundTicks(0, 0.004, 3).labels, QStringList({"0", "0.002", "0.004"}));
        QCOMPARE(roundTicks(0.38, 0.383, 3).labels, QStringList({"0.38", "0.382"}));
        QCOMPARE(roundTicks(1000.001, 1000.003, 3).labels,
                 QStringList({"1000.001", "1000.002", "1000.003"}));
        QVERIFY(roundTicks(1, 1, 3).values.empty());
        QVERIFY(roundTicks(0, std::nan(""), 3).values.empty());
    }

    // On the plots: every y axis labelled at round multiples of its step, 0 shown as "0" when
    // the range holds it; the strain axis at most three labels. One legend line above the plots,
    // the charts' own hidden on screen.
    void axesAndLegendOnScreen() {
        PlotPanel panel;
        panel.setFrames(s_.frames);
        for (int p = 0; p < PlotPanel::plotCount; ++p) {
            for (QValueAxis* a :
                 {panel.axisY(PlotPanel::Plot(p)), panel.axisX(PlotPanel::Plot(p))}) {
                auto* axis = qobject_cast<QCategoryAxis*>(a);
                QVERIFY(axis);
                const QStringList labels = axis->categoriesLabels();
                QVERIFY(labels.size() >= 1 &&
                        labels.size() <= (a == panel.axisX(PlotPanel::Plot(p)) ? 3 : 4));
                for (const QString& l : labels) {
                    QVERIFY2(!l.contains("e-1") || std::abs(l.toDouble()) > 1e-12, qPrintable(l));
                    QVERIFY(l.size() <= 8);
                }
                if (axis->min() < 0 && axis->max() > 0 && axis == panel.axisY(PlotPanel::Plot(p)))
                    QVERIFY2(labels.contains("0"), qPrintable(labels.join(' ')));
            }
            QVERIFY(!panel.chart(PlotPanel::Plot(p))->legend()->isVisible());
        }
        QVERIFY(panel.legendText().contains("point change") &&
                panel.legendText().contains("jump change") &&
                panel.legendText().contains("G_η affine"));
    }

    void labelsFollowTheProtocol() {
        PlotPanel panel;
        Frame f = *s_.frames[0];
        f.protocol = Protocol::Compression;
        f.strainName = "phi";
        f.ensemble = Ensemble::FixedPhi;
        panel.appendFrame(std::make_shared<const Frame>(f));
        QCOMPARE(panel.axisX(PlotPanel::EnergyPlot)->titleText(), QString("φ"));
        QCOMPARE(panel.curveName(PlotPanel::StressCurve), QString("p"));
        QCOMPARE(panel.curveName(PlotPanel::ModulusCurve), QString("B"));
        f.protocol = Protocol::Shear;
        f.strainName = "gamma";
        f.ensemble = Ensemble::FixedPressure;
        panel.setFrames({std::make_shared<const Frame>(f)});
        QCOMPARE(panel.axisX(PlotPanel::EnergyPlot)->titleText(), QString("γ"));
        QCOMPARE(panel.curveName(PlotPanel::EnergyCurve), QString("H"));
        QCOMPARE(panel.curveName(PlotPanel::ModulusCurve), QString("G_γ"));
        // Named exactly: the second derivative of H along the fixed-pressure path.
        QCOMPARE(panel.chart(PlotPanel::ModulusPlot)->title(),
                 QString("G_γ along the fixed-p path"));
        QVERIFY(panel.chartView(PlotPanel::ModulusPlot)->toolTip().contains("(1/A) d²H/dγ²"));
    }

    void jumpMarkersAreRed() {
        // A jump change added by hand to a real frame.
        std::vector<FramePtr> frames = s_.frames;
        Frame f = *frames[20];
        ContactChange jump = s_.events.front();
        jump.type = ChangeType::Jump;
        jump.strain = (frames[19]->strain + frames[20]->strain) / 2;
        f.events.push_back(jump);
        frames[20] = std::make_shared<const Frame>(f);
        PlotPanel panel;
        for (const auto& fr : frames)
            panel.appendFrame(fr);
        QCOMPARE(panel.eventMarkerCount(ChangeType::Jump), 1);
        QCOMPARE(panel.eventMarkerCount(ChangeType::Point), points_);
        for (int p = 0; p < PlotPanel::plotCount; ++p) {
            QScatterSeries* jumps = panel.eventSeries(PlotPanel::Plot(p), ChangeType::Jump);
            QCOMPARE(jumps->count(), 1);
            QCOMPARE(jumps->at(0).x(), jump.strain);
            QCOMPARE(jumps->color(), eventColor(ChangeType::Jump));
        }
        // The marker lies halfway along the segment between frames 19 and 20.
        const double mid = (frames[19]->energy + frames[20]->energy) / 2 - frames[0]->energy;
        QVERIFY(std::abs(panel.eventSeries(PlotPanel::EnergyPlot, ChangeType::Jump)->at(0).y() -
                         mid) <= 1e-12 * std::abs(mid));
        // setFrames gives the same picture.
        PlotPanel reloaded;
        reloaded.setFrames(frames);
        QCOMPARE(reloaded.eventSeries(PlotPanel::EnergyPlot, ChangeType::Jump)->count(), 1);
        QCOMPARE(reloaded.eventSeries(PlotPanel::EnergyPlot, ChangeType::Point)->count(), points_);
        QCOMPARE(reloaded.eventSeries(PlotPanel::EnergyPlot, ChangeType::Jump)->at(0),
                 panel.eventSeries(PlotPanel::EnergyPlot, ChangeType::Jump)->at(0));
    }

    void setFramesAndClear() {
        PlotPanel panel;
        for (const auto& f : s_.frames)
            panel.appendFrame(f);
        const std::vector<FramePtr> part(s_.frames.begin(), s_.frames.begin() + 30);
        panel.setFrames(part);
        QCOMPARE(panel.frameCount(), 30L);
        int expected = 0;
        for (const auto& f : part)
            expected += static_cast<int>(f->events.size());
        QCOMPARE(panel.eventMarkerCount(), expected);
        for (int c = 0; c < PlotPanel::curveCount; ++c)
            QCOMPARE(panel.series(PlotPanel::Curve(c))->count(), 30);
        QCOMPARE(panel.eventSeries(PlotPanel::StressPlot, ChangeType::Point)->count(), expected);
        QCOMPARE(panel.axisX(PlotPanel::StressPlot)->max(), part.back()->strain);
        panel.clear();
        QCOMPARE(panel.frameCount(), 0L);
        QCOMPARE(panel.eventMarkerCount(), 0);
        for (int c = 0; c < PlotPanel::curveCount; ++c)
            QCOMPARE(panel.series(PlotPanel::Curve(c))->count(), 0);
        for (int p = 0; p < PlotPanel::plotCount; ++p)
            QCOMPARE(panel.eventSeries(PlotPanel::Plot(p), ChangeType::Point)->count(), 0);
    }

    // After a step back the panel is cut, not rebuilt: the same curves, markers and axes as
    // setFrames on the frames that remain, and appending goes on from there.
    void truncateMatchesSetFrames() {
        for (const int keep : {30, 3, 0}) {
            PlotPanel cut, rebuilt;
            for (const auto& f : s_.frames)
                cut.appendFrame(f);
            cut.truncate(keep);
            const std::vector<FramePtr> part(s_.frames.begin(), s_.frames.begin() + keep);
            rebuilt.setFrames(part);
            QCOMPARE(cut.frameCount(), long(keep));
            QCOMPARE(cut.eventMarkerCount(), rebuilt.eventMarkerCount());
            for (int c = 0; c < PlotPanel::curveCount; ++c)
                QCOMPARE(cut.series(PlotPanel::Curve(c))->points(),
                         rebuilt.series(PlotPanel::Curve(c))->points());
            for (int p = 0; p < PlotPanel::plotCount; ++p) {
                QCOMPARE(cut.eventSeries(PlotPanel::Plot(p), ChangeType::Point)->points(),
                         rebuilt.eventSeries(PlotPanel::Plot(p), ChangeType::Point)->points());
                if (keep > 1) {
                    QCOMPARE(cut.axisX(PlotPanel::Plot(p))->max(),
                             rebuilt.axisX(PlotPanel::Plot(p))->max());
                    QCOMPARE(cut.axisY(PlotPanel::Plot(p))->min(),
                             rebuilt.axisY(PlotPanel::Plot(p))->min());
                }
            }
            for (std::size_t k = keep; k < s_.frames.size(); ++k) {
                cut.appendFrame(s_.frames[k]);
                rebuilt.appendFrame(s_.frames[k]);
            }
            QCOMPARE(cut.series(PlotPanel::EnergyCurve)->points(),
                     rebuilt.series(PlotPanel::EnergyCurve)->points());
            QCOMPARE(cut.eventMarkerCount(), rebuilt.eventMarkerCount());
        }
    }

    void longRunsAreDecimated() {
        // 25 000 frames: all kept (CSV), at most maxDrawnPoints drawn, the latest always.
        Frame base = *s_.frames[0];
        base.events.clear();
        const int n = 25000;
        std::vector<FramePtr> frames;
        frames.reserve(n);
        for (int k = 0; k < n; ++k) {
            Frame f = base;
            f.index = k;
            f.strain = 1e-5 * k;
            f.energy = std::sin(1e-3 * k);
            frames.push_back(std::make_shared<const Frame>(std::move(f)));
        }
        PlotPanel panel;
        for (const auto& f : frames)
            panel.appendFrame(f);
        QCOMPARE(panel.frameCount(), long(n));
        QVERIFY(panel.decimationStride() > 1);
        for (int c = 0; c < PlotPanel::curveCount; ++c) {
            QLineSeries* s = panel.series(PlotPanel::Curve(c));
            QVERIFY2(s->count() <= PlotPanel::maxDrawnPoints,
                     qPrintable(QString::number(s->count())));
            QVERIFY(s->count() >= n / (2 * panel.decimationStride()));
            QCOMPARE(s->at(0).x(), frames.front()->strain);
            QCOMPARE(s->at(s->count() - 1).x(), frames.back()->strain);
        }
        QCOMPARE(panel.series(PlotPanel::EnergyCurve)
                     ->at(panel.series(PlotPanel::EnergyCurve)->count() - 1)
                     .y(),
                 frames.back()->energy);
        PlotPanel reloaded;
        reloaded.setFrames(frames);
        QCOMPARE(reloaded.series(PlotPanel::EnergyCurve)->points(),
                 panel.series(PlotPanel::EnergyCurve)->points());
        QTemporaryDir dir;
        QVERIFY(panel.exportCsv(dir.filePath("long.csv")));
        QCOMPARE(readLines(dir.filePath("long.csv")).size(), n + 1);
    }

    void cursorAndHover() {
        PlotPanel panel;
        for (const auto& f : s_.frames)
            panel.appendFrame(f);
        panel.setCurrentStrain(0.02);
        for (int p = 0; p < PlotPanel::plotCount; ++p) {
            QLineSeries* c = panel.cursorSeries(PlotPanel::Plot(p));
            QCOMPARE(c->count(), 2);
            QCOMPARE(c->at(0).x(), 0.02);
            QCOMPARE(c->at(1).x(), 0.02);
            QCOMPARE(c->at(0).y(), panel.axisY(PlotPanel::Plot(p))->min());
            QCOMPARE(c->at(1).y(), panel.axisY(PlotPanel::Plot(p))->max());
            // The cursor is not in the legend.
            QVERIFY(!panel.chart(PlotPanel::Plot(p))->legend()->markers(c)[0]->isVisible());
        }
        const QString text = panel.hoverText(PlotPanel::ModulusCurve, QPointF(0.0125, 0.0678));
        QVERIFY2(text.contains("η = 0.0125") && text.contains("G_η = 0.0678"), qPrintable(text));
        // U is drawn as U - U0; hovering shows both, and the title gives U0.
        const double u0 = s_.frames[0]->energy;
        const QString energy = panel.hoverText(PlotPanel::EnergyCurve, QPointF(0.01, 2e-9));
        QVERIFY2(energy.contains(QString("U = %1").arg(QString::number(u0 + 2e-9, 'g', 10))) &&
                     energy.contains("U − U₀ = 2e-09"),
                 qPrintable(energy));
        QCOMPARE(panel.axisY(PlotPanel::EnergyPlot)->titleText(), QString("U − U₀"));
        QVERIFY(panel.chart(PlotPanel::EnergyPlot)->title().contains(QString::number(u0, 'g', 7)));
        panel.clear();
        QCOMPARE(panel.cursorSeries(PlotPanel::EnergyPlot)->count(), 0);
    }

    void csvExportHasEveryFrameAtFullPrecision() {
        PlotPanel panel;
        for (const auto& f : s_.frames)
            panel.appendFrame(f);
        QTemporaryDir dir;
        const QString path = dir.filePath("plots.csv");
        QVERIFY2(panel.exportCsv(path), qPrintable(panel.errorString()));
        QVERIFY(panel.errorString().isEmpty());
        const QStringList lines = readLines(path);
        QCOMPARE(lines.size(), static_cast<int>(s_.frames.size()) + 1);
        QCOMPARE(lines[0], QString("strain,energy,stress,modulus,modulus_affine,z_minus_ziso"));
        for (std::size_t k = 0; k < s_.frames.size(); ++k) {
            const QStringList cells = lines[static_cast<int>(k) + 1].split(',');
            QCOMPARE(cells.size(), 6);
            double v[6];
            for (int c = 0; c < 6; ++c) {
                bool ok = false;
                v[c] = cells[c].toDouble(&ok);
                QVERIFY(ok);
            }
            const Frame& f = *s_.frames[k];
            QCOMPARE(v[0], f.strain);
            QCOMPARE(v[1], f.energy);
            QCOMPARE(v[2], f.stress);
            QCOMPARE(v[3], f.modulus);
            QCOMPARE(v[4], f.modulusAffine);
            QCOMPARE(v[5], f.z - f.zIso);
        }
    }

    void pngAndSvgExports() {
        PlotPanel panel;
        panel.resize(900, 700);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        for (const auto& f : s_.frames)
            panel.appendFrame(f);
        panel.setCurrentStrain(0.03);
        QTemporaryDir dir;
        const QString png = dir.filePath("plots.png");
        QVERIFY2(panel.exportPng(png, QSize(1280, 960)), qPrintable(panel.errorString()));
        QImage image;
        QVERIFY(image.load(png, "PNG"));
        QCOMPARE(image.size(), QSize(1280, 960));
        // Something is drawn: dark curve pixels and the blue event markers.
        int dark = 0, blue = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb c = image.pixel(x, y);
                dark += qGray(c) < 100;
                blue += sameColor(c, eventColor(ChangeType::Point), 12);
            }
        QVERIFY2(dark > 1000, qPrintable(QString::number(dark)));
        QVERIFY2(blue > 20, qPrintable(QString::number(blue)));
        // The charts' legends, drawn in exports (hidden on screen), show both kinds of change,
        // not the cursor.
        for (int p = 0; p < PlotPanel::plotCount; ++p) {
            QLegend* legend = panel.chart(PlotPanel::Plot(p))->legend();
            QVERIFY(!legend->isVisible());
            legend->show();
            for (ChangeType t : {ChangeType::Point, ChangeType::Jump})
                QVERIFY(legend->markers(panel.eventSeries(PlotPanel::Plot(p), t))[0]->isVisible());
            QVERIFY(!legend->markers(panel.cursorSeries(PlotPanel::Plot(p)))[0]->isVisible());
            legend->hide();
        }
        // The panel on screen is untouched by the export.
        QCOMPARE(panel.chartView(PlotPanel::EnergyPlot)->chart()->size().toSize(),
                 panel.chartView(PlotPanel::EnergyPlot)->viewport()->size());

        const QString svg = dir.filePath("plots.svg");
        QVERIFY2(panel.exportSvg(svg), qPrintable(panel.errorString()));
        QFile f(svg);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray head = f.read(64).trimmed();
        QVERIFY2(head.startsWith("<?xml") || head.startsWith("<svg"), head.constData());
        f.close();
        QVERIFY(QFileInfo(svg).size() > 1000);
        QSvgRenderer renderer(svg);
        QVERIFY(renderer.isValid());
    }

    void exportIntoAMissingDirectoryFails() {
        PlotPanel panel;
        for (const auto& f : s_.frames)
            panel.appendFrame(f);
        QTemporaryDir dir;
        const QString missing = dir.filePath("no/such/dir");
        for (const QString& name : {QString("a.png"), QString("a.svg"), QString("a.csv")}) {
            const QString path = missing + "/" + name;
            bool ok = true;
            if (name.endsWith("png"))
                ok = panel.exportPng(path, QSize(400, 300));
            else if (name.endsWith("svg"))
                ok = panel.exportSvg(path);
            else
                ok = panel.exportCsv(path);
            QVERIFY(!ok);
            QVERIFY(!panel.errorString().isEmpty());
            QVERIFY(!QFile::exists(path));
        }
        QVERIFY(!QDir(missing).exists());
        QVERIFY(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty());
        QVERIFY(!panel.exportPng(dir.filePath("bad.png"), QSize(0, 10)));
        QVERIFY(!QFile::exists(dir.filePath("bad.png")));
        // A later success clears the error.
        QVERIFY(panel.exportCsv(dir.filePath("ok.csv")));
        QVERIFY(panel.errorString().isEmpty());
    }

    // Every cell shows its whole text (issue 11, item 11: "ΔG cut in the events table"): the
    // columns widen as rows arrive one frame at a time, also after the table is on screen.
    void eventTableColumnsFitTheirText() {
        EventTable table;
        table.resize(900, 300);
        table.show();
        QVERIFY(QTest::qWaitForWindowExposed(&table));
        EventTableModel* m = table.eventModel();
        for (const auto& f : s_.frames) {
            table.addEvents(f->events, f->index);
            QCoreApplication::processEvents();
        }
        QVERIFY(m->rowCount() > 1);
        const QFontMetrics fm = table.fontMetrics();
        for (int c = 0; c + 1 < m->columnCount(); ++c)
            for (int r = 0; r < m->rowCount(); ++r) {
                const QString text = m->data(m->index(r, c)).toString();
                QVERIFY2(table.columnWidth(c) >= fm.horizontalAdvance(text),
                         qPrintable(QString("column %1 is %2 px for '%3'")
                                        .arg(c)
                                        .arg(table.columnWidth(c))
                                        .arg(text)));
            }
    }

    void eventTableRowsAndSelection() {
        EventTable table;
        for (const auto& f : s_.frames)
            table.addEvents(f->events, f->index);
        EventTableModel* m = table.eventModel();
        QCOMPARE(m->rowCount(), static_cast<int>(s_.events.size()));
        QCOMPARE(table.eventCount(), m->rowCount());
        QCOMPARE(m->columnCount(), 7);
        const QStringList headers = {"strain", "type", "added", "removed", "ΔU", "ΔG", "excess"};
        for (int c = 0; c < 7; ++c)
            QCOMPARE(m->headerData(c, Qt::Horizontal).toString(), headers[c]);
        for (int r = 0; r < m->rowCount(); ++r) {
            const ContactChange& e = s_.events[r];
            QCOMPARE(m->data(m->index(r, EventTableModel::TypeColumn)).toString(),
                     QString::fromStdString(toString(e.type)));
            QCOMPARE(m->data(m->index(r, EventTableModel::StrainColumn), Qt::UserRole).toDouble(),
                     e.strain);
            QCOMPARE(m->frameAfter(r), long(e.stepIndex));
            // The crystal's changes each remove one contact.
            QString removed;
            for (const PairImage& p : e.removed)
                removed += (removed.isEmpty() ? "" : ", ") + QString("%1–%2").arg(p.i).arg(p.j);
            QCOMPARE(m->data(m->index(r, EventTableModel::RemovedColumn)).toString(),
                     removed.isEmpty() ? QString("—") : removed);
            QVERIFY(QRegularExpression("^(\\d+–\\d+(, \\d+–\\d+)*|—)$")
                        .match(m->data(m->index(r, EventTableModel::AddedColumn)).toString())
                        .hasMatch());
            const QColor bg = m->data(m->index(r, 0), Qt::BackgroundRole).value<QColor>();
            QCOMPARE(bg.rgb(), eventColor(e.type).rgb());
            QVERIFY(bg.alpha() < 255);
        }
        QSignalSpy spy(&table, &EventTable::eventSelected);
        table.selectRow(1);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy[0][0].toInt(), 1);
        QCOMPARE(spy[0][1].value<long>(), long(s_.events[1].stepIndex - 1));
        QCOMPARE(spy[0][2].value<long>(), long(s_.events[1].stepIndex));

        // A click on a row, as a user does.
        table.resize(700, 300);
        table.show();
        QVERIFY(QTest::qWaitForWindowExposed(&table));
        const QRect rect = table.visualRect(m->index(0, 1));
        QTest::mouseClick(table.viewport(), Qt::LeftButton, {}, rect.center());
        QCOMPARE(spy.count(), 2);
        QCOMPARE(spy[1][0].toInt(), 0);
        QCOMPARE(spy[1][2].value<long>(), long(s_.events[0].stepIndex));
        QCOMPARE(spy[1][1].value<long>(), long(s_.events[0].stepIndex - 1));

        // A jump row reads "jump" and is red.
        ContactChange jump = s_.events[0];
        jump.type = ChangeType::Jump;
        table.addEvents({jump}, 77);
        const int last = m->rowCount() - 1;
        QCOMPARE(m->data(m->index(last, EventTableModel::TypeColumn)).toString(), QString("jump"));
        QCOMPARE(m->data(m->index(last, 3), Qt::BackgroundRole).value<QColor>().rgb(),
                 eventColor(ChangeType::Jump).rgb());
        table.selectRow(last);
        QCOMPARE(spy.count(), 3);
        QCOMPARE(spy[2][1].value<long>(), 76L);
        QCOMPARE(spy[2][2].value<long>(), 77L);
        table.clear();
        QCOMPARE(m->rowCount(), 0);
        QCOMPARE(spy.count(), 3);
    }

    void timelineScrubsOnlyByHand() {
        Timeline t;
        t.resize(600, 40);
        QSignalSpy spy(&t, &Timeline::scrubbed);
        t.setFrameCount(static_cast<long>(s_.frames.size()));
        t.setCurrent(10);
        QCOMPARE(spy.count(), 0);
        QCOMPARE(t.current(), 10L);
        QCOMPARE(t.labelText(), QString("frame 10 / 50"));
        QTest::keyClick(t.slider(), Qt::Key_Right);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy[0][0].value<long>(), 11L);
        t.slider()->triggerAction(QAbstractSlider::SliderPageStepAdd);
        QCOMPARE(spy.count(), 2);
        QCOMPARE(spy[1][0].value<long>(), 21L);
        QCOMPARE(t.labelText(), QString("frame 21 / 50"));
        t.setCurrent(5);
        t.setFrameCount(3); // clamps the position without emitting
        QCOMPARE(spy.count(), 2);
        QCOMPARE(t.current(), 2L);
        t.setFrameCount(static_cast<long>(s_.frames.size()));

        // Ticks: one per reported event, painted in the type's colour.
        for (const auto& f : s_.frames)
            for (const auto& e : f->events)
                t.addEventMarks(f->index, e.type);
        t.addEventMarks(40, ChangeType::Jump);
        QCOMPARE(t.eventMarkCount(), static_cast<int>(s_.events.size()) + 1);
        t.show();
        QVERIFY(QTest::qWaitForWindowExposed(&t));
        const QImage img = t.slider()->grab().toImage();
        auto tickDrawn = [&](long frame, ChangeType type) {
            const int x0 = t.slider()->tickPosition(frame);
            for (int x = x0 - 1; x <= x0 + 1; ++x)
                for (int y = 0; y < 3; ++y)
                    if (x >= 0 && x < img.width() && sameColor(img.pixel(x, y), eventColor(type)))
                        return true;
            return false;
        };
        QVERIFY(tickDrawn(40, ChangeType::Jump));
        QVERIFY(tickDrawn(s_.events[0].stepIndex, ChangeType::Point));
        QVERIFY(!tickDrawn(2, ChangeType::Point));
        t.clearEventMarks();
        QCOMPARE(t.eventMarkCount(), 0);
    }

    void statusPanelShowsTheState() {
        StatusPanel panel;
        panel.setFrame(s_.frames[0]);
        const QString text = panel.text();
        QVERIFY2(text.contains("hyperstatic"), qPrintable(text));
        QVERIFY2(text.contains("N_c = 48") && text.contains("31"), qPrintable(text));
        QVERIFY2(text.contains("φ = 0.92"), qPrintable(text));
        QVERIFY2(text.contains("long double"), qPrintable(text));
        QVERIFY2(text.contains("converged"), qPrintable(text));
        QVERIFY2(text.contains("force balance"), qPrintable(text));
        QVERIFY(!text.contains("p_t"));
        QVERIFY(!panel.warningVisible());
        // The modulus is named exactly: which derivative, along which path (issue 11, item 9).
        QVERIFY2(text.contains("G_η = ") && text.contains("at fixed φ: (1/A) d²U/dη²"),
                 qPrintable(text));

        // A negative modulus of a stable state is a plain note, not a warning.
        Frame negative = *s_.frames[0];
        negative.modulus = -0.1;
        negative.stable = true;
        panel.setFrame(std::make_shared<const Frame>(negative));
        QVERIFY(!panel.warningVisible());
        QVERIFY2(panel.text().contains("G_η < 0 at fixed φ") && panel.text().contains("stable"),
                 qPrintable(panel.text()));
        QVERIFY(!panel.text().contains("unstable"));
        // The warning is for a Hessian that is not positive definite, whatever the modulus.
        Frame unstable = *s_.frames[0];
        unstable.stable = false;
        panel.setFrame(std::make_shared<const Frame>(unstable));
        QVERIFY(panel.warningVisible());
        QCOMPARE(
            panel.warningText(),
            QString("Unstable: the Hessian is not positive definite (a saddle, not a minimum)"));
        unstable.jamming = Jamming::Unjammed;
        panel.setFrame(std::make_shared<const Frame>(unstable));
        QVERIFY(panel.warningText().startsWith("Unjammed"));
        // Shear along the fixed-pressure path, one rattler.
        Frame shear = *s_.frames[0];
        shear.protocol = Protocol::Shear;
        shear.ensemble = Ensemble::FixedPressure;
        shear.rattlers = 1;
        panel.setFrame(std::make_shared<const Frame>(shear));
        QVERIFY2(panel.text().contains("G_γ = ") &&
                     panel.text().contains("along the fixed-p path: (1/A) d²H/dγ²") &&
                     panel.text().contains("(1 rattler)"),
                 qPrintable(panel.text()));

        Frame pressure = *s_.frames[0];
        pressure.ensemble = Ensemble::FixedPressure;
        pressure.targetPressure = 0.01;
        pressure.jamming = Jamming::Isostatic;
        panel.setFrame(std::make_shared<const Frame>(pressure));
        QVERIFY(!panel.warningVisible());
        QVERIFY2(panel.text().contains("p_t = 0.01"), qPrintable(panel.text()));
        QVERIFY(panel.text().contains("isostatic"));

        panel.setFrame(nullptr);
        QVERIFY(!panel.warningVisible());
        QVERIFY(!panel.text().contains("hyperstatic"));
    }
};

QTEST_MAIN(TestPlots)
#include "test_plots.moc"
