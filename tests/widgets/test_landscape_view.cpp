// The landscape view and its picture: the map against the analysis, the paper's colours (red hues
// isostatic, green hyperstatic, white unjammed, blue to red by z), contours that are level lines
// of Sigma and stop at jumps, lines through the located crossings, the hover read-out, zoom and pan
// that keep the axes right, the family highlight, clicks, the exports (PNG size, SVG and PDF
// contents) and a reference image. Needs an X display: CI runs `xvfb-run -a ctest`.
//
// The landscape is the shear preset's packing (N = 8, eta = 0.2, seed 8) on a grid twenty times
// coarser than the preset's: gamma 0:0.06:2e-3, phi 0.80:0.83:1e-3, the chain at phi = 0.79
// (about a second), with isostatic and hyperstatic families, unjammed cells, point and jump
// boundaries and merges.
#include "../common/PixelColors.hpp"
#include "../core/LandscapeFixtures.hpp"
#include "ImageBaseline.hpp"
#include "LandscapeExport.hpp"
#include "LandscapeView.hpp"
#include "WidgetEvents.hpp"
#include <QFile>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QWheelEvent>
#include <QtTest>
#include <cmath>
#include <set>

using namespace jamscope;
using landscapeFixtures::Real;
using widgetEvents::sendMouse;
using widgetEvents::sendWheel;

namespace {

const Landscape<Real>& shearLandscape() {
    static const Landscape<Real> ls = [] {
        LandscapeSpec s;
        s.strain = Protocol::Shear;
        s.strainAxis = parseAxis("0:0.06:2e-3", "strain");
        s.phiAxis = parseAxis("0.80:0.83:1e-3", "phi");
        s.below = 0.79;
        return landscapeFixtures::compute(s, 2);
    }();
    return ls;
}

LandscapeMapPtr shearMap() {
    static const LandscapeMapPtr m = std::make_shared<const LandscapeMap>(
        makeLandscapeMap(shearLandscape(), analyzeLandscape(shearLandscape())));
    return m;
}

/// The same landscape with no seam computed: its strain boundaries are not typed.
LandscapeMapPtr seamlessMap() {
    static const LandscapeMapPtr m = [] {
        Landscape<Real> ls = shearLandscape();
        for (SeamResult& s : ls.seams)
            s.finished = false;
        return std::make_shared<const LandscapeMap>(makeLandscapeMap(ls, analyzeLandscape(ls)));
    }();
    return m;
}

/// A cell whose eight neighbours are in its class (its centre pixel shows the region's colour).
bool interior(const LandscapeMap& m, int j, int k) {
    if (j < 1 || k < 1 || j + 1 >= m.columns || k + 1 >= m.rows)
        return false;
    for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk)
            if (m.cellClass(j + dj, k + dk) != m.cellClass(j, k))
                return false;
    return true;
}

/// One interior cell of each class that has one: class -> (column, row).
std::map<int, std::pair<int, int>> interiorCells(const LandscapeMap& m) {
    std::map<int, std::pair<int, int>> out;
    for (int j = 0; j < m.columns; ++j)
        for (int k = 0; k < m.rows; ++k)
            if (interior(m, j, k) && !out.count(m.cellClass(j, k)))
                out[m.cellClass(j, k)] = {j, k};
    return out;
}

QRgb pixelAt(const QImage& img, const LandscapePicture& p, QPointF strainPhi) {
    const QTransform t = p.dataToTarget(p.layout(QRectF(QPointF(0, 0), QSizeF(img.size()))));
    const QPointF at = t.map(strainPhi);
    return img.pixel(static_cast<int>(std::floor(at.x())), static_cast<int>(std::floor(at.y())));
}

QPointF centre(const LandscapeMap& m, std::pair<int, int> cell) {
    return {m.strainValue(cell.first), m.phiValue(cell.second)};
}

/// The picture of the shear map without contours and lines: every cell centre shows its region.
LandscapePicture regionsOnly(LandscapeMapPtr map = shearMap()) {
    LandscapePicture p;
    p.setMap(std::move(map));
    p.setShowContours(false);
    p.setShowLines(false);
    return p;
}

bool continuous(EdgeKind e) {
    return e == EdgeKind::Same || e == EdgeKind::Point;
}

/// Sigma is continuous over the square between the cells (j, k) and (j + 1, k + 1).
bool continuousSquare(const LandscapeMap& m, int j, int k) {
    for (int dj = 0; dj <= 1; ++dj)
        for (int dk = 0; dk <= 1; ++dk)
            if (m.cellClass(j + dj, k + dk) < 0)
                return false;
    return continuous(m.strainEdge(j, k)) && continuous(m.strainEdge(j, k + 1)) &&
           continuous(m.phiEdge(j, k)) && continuous(m.phiEdge(j + 1, k));
}

/// Every contour vertex lies on a grid edge where the linear interpolation of Sigma between its
/// two cells is the contour's level, and every contour segment lies in a square over which Sigma
/// is continuous.
void checkContours(const LandscapeMap& m, const StressContours& c) {
    const Axis& q = m.spec.strainAxis;
    const Axis& phi = m.spec.phiAxis;
    QVERIFY(!c.lines.empty());
    QCOMPARE(c.lines.size(), c.lineLevels.size());
    for (std::size_t l = 0; l < c.lines.size(); ++l) {
        const double level = c.lineLevels[l];
        QVERIFY(std::abs(level / c.spacing - std::round(level / c.spacing)) < 1e-6);
        const QPolygonF& line = c.lines[l];
        for (int i = 0; i < line.size(); ++i) {
            const double u = (line[i].x() - q.start) / q.step,
                         v = (line[i].y() - phi.start) / phi.step;
            const bool onColumn = std::abs(u - std::round(u)) < 1e-7;
            const int j = onColumn ? int(std::round(u)) : int(std::floor(u));
            const int k = onColumn ? int(std::floor(v)) : int(std::round(v));
            const double t = onColumn ? v - k : u - j;
            const double a = m.stress[m.cell(j, k)];
            const double b = onColumn ? m.stress[m.cell(j, k + 1)] : m.stress[m.cell(j + 1, k)];
            QVERIFY2(std::abs(a + t * (b - a) - level) < 1e-9 * c.spacing,
                     qPrintable(QString("vertex %1 of line %2").arg(i).arg(l)));
            if (i == 0)
                continue;
            const QPointF mid = (line[i] + line[i - 1]) / 2;
            const int sj = int(std::floor((mid.x() - q.start) / q.step));
            const int sk = int(std::floor((mid.y() - phi.start) / phi.step));
            QVERIFY2(continuousSquare(m, sj, sk),
                     qPrintable(QString("segment %1 of line %2 in square (%3, %4)")
                                    .arg(i)
                                    .arg(l)
                                    .arg(sj)
                                    .arg(sk)));
        }
    }
}

} // namespace

class TestLandscapeView : public QObject {
    Q_OBJECT
private:
    std::unique_ptr<LandscapeView> view;

    void showView(int w = 640, int h = 440) {
        view = std::make_unique<LandscapeView>();
        view->resize(w, h);
        view->setMap(shearMap());
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
    }

private slots:
    void cleanup() { view.reset(); }

    // The fixture has what the tests below look at.
    void landscapeHasFamiliesLinesAndMerges() {
        const LandscapeMap& m = *shearMap();
        int iso = 0, hyper = 0;
        for (const Family& f : m.analysis.families)
            (f.excess() == 0 ? iso : hyper) += f.excess() >= 0 ? 1 : 0;
        QVERIFY(iso >= 2 && hyper >= 2);
        QVERIFY(!m.analysis.merges.empty());
        QVERIFY(m.complete());
    }

    // The map holds the analysis' classes, each cell's Sigma and p, and the type of every edge:
    // in a complete landscape every edge between two classes is typed, as its boundary says.
    void mapMatchesTheLandscape() {
        const Landscape<Real>& ls = shearLandscape();
        const LandscapeMap& m = *shearMap();
        QCOMPARE(m.columns, ls.spec.strainAxis.count);
        QCOMPARE(m.rows, ls.spec.phiAxis.count);
        QCOMPARE(m.precision, std::string("double"));
        int typed = 0;
        for (int j = 0; j < m.columns; ++j)
            for (int k = 0; k < m.rows; ++k) {
                QCOMPARE(m.stress[m.cell(j, k)], double(ls.cell(j, k).stress));
                QCOMPARE(m.pressure[m.cell(j, k)], double(ls.cell(j, k).pressure));
                if (j + 1 < m.columns) {
                    const bool differ = m.cellClass(j, k) != m.cellClass(j + 1, k);
                    QCOMPARE(m.strainEdge(j, k) != EdgeKind::Same, differ);
                    QVERIFY(m.strainEdge(j, k) != EdgeKind::Untyped);
                    typed += differ;
                }
                if (k + 1 < m.rows) {
                    const bool differ = m.cellClass(j, k) != m.cellClass(j, k + 1);
                    QCOMPARE(m.phiEdge(j, k) != EdgeKind::Same, differ);
                    QVERIFY(m.phiEdge(j, k) != EdgeKind::Untyped);
                    typed += differ;
                }
            }
        QCOMPARE(typed, int(m.analysis.boundaries.size()));
        for (const Boundary& b : m.analysis.boundaries) {
            const EdgeKind e = b.direction == EdgeDirection::Strain ? m.strainEdge(b.column, b.row)
                                                                    : m.phiEdge(b.column, b.row);
            QCOMPARE(e, b.type == ChangeType::Point ? EdgeKind::Point : EdgeKind::Jump);
        }
        // Without seams, the boundaries along the strain are not typed.
        const LandscapeMap& s = *seamlessMap();
        QVERIFY(!s.complete());
        int untyped = 0;
        for (int j = 0; j + 1 < s.columns; ++j)
            for (int k = 0; k < s.rows; ++k) {
                QVERIFY(s.strainEdge(j, k) == EdgeKind::Same ||
                        s.strainEdge(j, k) == EdgeKind::Untyped);
                untyped += s.strainEdge(j, k) == EdgeKind::Untyped;
            }
        QVERIFY(untyped > 10);
    }

    // As in the paper's figures GammaPhiLandscape and EtaPhiLandscape: red hues for isostatic
    // networks, green for hyperstatic, white unjammed, one colour per network.
    void regionsAreColouredByNetwork() {
        const LandscapePicture p = regionsOnly();
        const QImage img = renderLandscape(p, {800, 560});
        const LandscapeMap& m = *shearMap();
        const auto cells = interiorCells(m);
        QVERIFY(cells.count(kUnjammed));
        QVERIFY(isColor(pixelAt(img, p, centre(m, cells.at(kUnjammed))), Qt::white, 0));
        int checked = 0;
        for (const auto& [c, cell] : cells) {
            if (c < 0)
                continue;
            const QColor shown(pixelAt(img, p, centre(m, cell)));
            QVERIFY(isColor(shown.rgb(), p.familyColor(c), 0));
            const double hue = shown.hslHueF() * 360;
            if (m.analysis.families[c].excess() == 0)
                QVERIFY2(hue >= 330 || hue <= 35, qPrintable(QString::number(hue)));
            else
                QVERIFY2(hue >= 80 && hue <= 150, qPrintable(QString::number(hue)));
            ++checked;
        }
        QVERIFY(checked >= 4);
        // One colour per network: families differ in colour exactly when their networks do.
        const auto& f = m.analysis.families;
        for (std::size_t a = 0; a < f.size(); ++a)
            for (std::size_t b = a + 1; b < f.size(); ++b)
                QCOMPARE(p.familyColor(int(a)) == p.familyColor(int(b)),
                         f[a].network == f[b].network);
    }

    // As in CrystalToIsoLandscape: by z from blue (lowest) to red (highest), with a colour bar.
    void regionsAreColouredByCoordination() {
        LandscapePicture p = regionsOnly();
        p.setColoring(LandscapeColoring::Coordination);
        const LandscapeMap& m = *shearMap();
        double lo = 1e9, hi = -1e9;
        int low = 0, high = 0;
        for (int f = 0; f < int(m.analysis.families.size()); ++f) {
            const double z = m.analysis.families[f].z;
            if (z < lo)
                lo = z, low = f;
            if (z > hi)
                hi = z, high = f;
        }
        QVERIFY(hi > lo);
        for (int f = 0; f < int(m.analysis.families.size()); ++f)
            QCOMPARE(p.familyColor(f),
                     coordinationColor((m.analysis.families[f].z - lo) / (hi - lo)));
        QVERIFY(p.familyColor(low).blue() > 2 * p.familyColor(low).red());
        QVERIFY(p.familyColor(high).red() > 2 * p.familyColor(high).blue());
        QCOMPARE(p.legendEntries().first(), QString("z"));
        const QImage img = renderLandscape(p, {800, 560});
        for (const auto& [c, cell] : interiorCells(m))
            if (c >= 0)
                QVERIFY(isColor(pixelAt(img, p, centre(m, cell)), p.familyColor(c), 0));
    }

    // Contours are level lines of Sigma at multiples of the spacing, only where Sigma is
    // continuous: never across a jump, an untyped boundary or into the unjammed region. Halving
    // the spacing doubles the levels.
    void contoursAreLevelLinesThatStopAtJumps() {
        const LandscapeMap& m = *shearMap();
        const double spacing = defaultContourSpacing(m);
        QVERIFY(spacing > 0);
        const StressContours c = stressContours(m, spacing);
        double lo = 1e9, hi = -1e9;
        for (int j = 0; j < m.columns; ++j)
            for (int k = 0; k < m.rows; ++k)
                if (m.cellClass(j, k) >= 0) {
                    lo = std::min(lo, m.stress[m.cell(j, k)]);
                    hi = std::max(hi, m.stress[m.cell(j, k)]);
                }
        QCOMPARE(c.levels, int(std::floor(hi / spacing) - std::ceil(lo / spacing)) + 1);
        QVERIFY(c.levels >= 10 && c.levels <= 40);
        checkContours(m, c);
        const StressContours fine = stressContours(m, spacing / 2);
        QVERIFY(std::abs(fine.levels - 2 * c.levels) <= 1);
        checkContours(m, fine);
        checkContours(*seamlessMap(), stressContours(*seamlessMap(), spacing));
        // Some square between two jammed cells across a jump has no contour in it (its Sigma
        // values straddle a level): the jumps do cut the lines.
        int cut = 0;
        for (int j = 0; j + 1 < m.columns; ++j)
            for (int k = 0; k + 1 < m.rows; ++k)
                if (m.strainEdge(j, k) == EdgeKind::Jump && m.cellClass(j, k) >= 0 &&
                    m.cellClass(j + 1, k) >= 0) {
                    const double a = m.stress[m.cell(j, k)] / spacing,
                                 b = m.stress[m.cell(j + 1, k)] / spacing;
                    cut += std::floor(a) != std::floor(b);
                }
        QVERIFY(cut > 0);
        // Too fine a spacing draws nothing and says so.
        const StressContours tooFine = stressContours(m, spacing / 1000);
        QVERIFY(tooFine.tooMany && tooFine.lines.empty());
        LandscapePicture p;
        p.setMap(shearMap());
        p.setContourSpacing(spacing / 1000);
        QVERIFY(p.legendEntries().join('|').contains("spacing too fine"));
        p.setContourSpacing(spacing);
        QVERIFY(p.legendEntries().contains(QString("Σ_γ, Δ = %1").arg(scientificText(spacing))));
    }

    // The lines pass through the located crossing of every boundary edge, in its style: point
    // changes between families, jump changes, and the jamming onset (point changes to unjammed).
    void linesPassThroughTheLocatedCrossings() {
        const LandscapeMap& m = *shearMap();
        const std::vector<BoundaryPolyline> lines = boundaryPolylines(m);
        std::map<LineStyle, std::set<std::pair<double, double>>> vertices;
        for (const BoundaryPolyline& l : lines)
            for (const QPointF& p : l.points)
                vertices[l.style].insert({p.x(), p.y()});
        std::set<LineStyle> seen;
        for (const Boundary& b : m.analysis.boundaries) {
            const QPointF c = boundaryCrossing(m, b);
            QVERIFY(vertices[lineStyle(b)].count({c.x(), c.y()}));
            seen.insert(lineStyle(b));
            // The crossing lies between the two cells, at the located change.
            if (b.direction == EdgeDirection::Strain) {
                QVERIFY(c.x() >= m.strainValue(b.column) && c.x() <= m.strainValue(b.column + 1));
                QCOMPARE(c.y(), m.phiValue(b.row));
            } else {
                QVERIFY(c.y() >= m.phiValue(b.row) && c.y() <= m.phiValue(b.row + 1));
                QCOMPARE(c.x(), m.strainValue(b.column));
            }
        }
        QCOMPARE(int(seen.size()), 3);
    }

    // The read-out of the cell under the cursor: strain, phi, family, z, N_c - N_c^iso, Sigma,
    // p; and the same on a mouse move.
    void hoverReadsOutTheCell() {
        showView();
        const LandscapeMap& m = *shearMap();
        const auto cells = interiorCells(m);
        int family = -1;
        for (const auto& [c, cell] : cells)
            if (c >= 0 && m.analysis.families[c].excess() > 0)
                family = c;
        QVERIFY(family >= 0);
        const auto [j, k] = cells.at(family);
        const Family& f = m.analysis.families[family];
        const QString text = view->readoutAt(view->cellPosition(j, k));
        const QString expected =
            QString("γ = %1, φ = %2 · family %3 (hyperstatic) · z = %4 · N_c − N_c^iso = %5 · "
                    "Σ_γ = %6 · p = %7")
                .arg(QString::number(m.strainValue(j), 'g', 6))
                .arg(QString::number(m.phiValue(k), 'g', 6))
                .arg(family)
                .arg(QString::number(f.z, 'g', 4))
                .arg(f.excess())
                .arg(QString::number(m.stress[m.cell(j, k)], 'g', 4))
                .arg(QString::number(m.pressure[m.cell(j, k)], 'g', 4));
        QCOMPARE(text, expected);
        QVERIFY(f.excess() >= 1);
        const auto [uj, uk] = cells.at(kUnjammed);
        QVERIFY(view->readoutAt(view->cellPosition(uj, uk)).contains(" · unjammed · Σ_γ = "));
        QSignalSpy spy(view.get(), &LandscapeView::readoutChanged);
        sendMouse(view.get(), QEvent::MouseMove, view->cellPosition(j, k), Qt::NoButton,
                  Qt::NoButton);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.first().first().toString(), expected);
        QCOMPARE(view->readout(), expected);
        // Outside the plot: nothing.
        QVERIFY(view->readoutAt(QPointF(2, 2)).isEmpty());
    }

    // Zoom keeps the point under the cursor, pan moves by the drag, and the axes follow: their
    // ticks are round values inside the range shown, and the regions are drawn where the view
    // maps their cells.
    void zoomAndPanKeepTheAxesRight() {
        showView();
        QVERIFY(view->isFitted());
        const QRectF fitted = view->picture().range();
        QCOMPARE(fitted, view->picture().extent());
        const QRectF plot = view->layout().plot;
        const QPointF anchor = plot.center() + QPointF(37, -21);
        const QPointF before = view->mapToData(anchor);
        sendWheel(view.get(), anchor, 240); // two notches: 1.25^2
        QVERIFY(!view->isFitted());
        const QPointF after = view->mapToData(anchor);
        QVERIFY(std::abs(after.x() - before.x()) < 1e-12 * fitted.width());
        QVERIFY(std::abs(after.y() - before.y()) < 1e-12 * fitted.height());
        QVERIFY(std::abs(view->picture().range().width() - fitted.width() / 1.5625) <
                1e-12 * fitted.width());
        // A drag pans by its length, and is no click.
        QSignalSpy clicks(view.get(), &LandscapeView::cellClicked);
        const QPointF a = plot.center(), b = a + QPointF(60, -35);
        const QPointF underA = view->mapToData(a);
        sendMouse(view.get(), QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseMove, a + QPointF(30, -17), Qt::NoButton,
                  Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(clicks.count(), 0);
        const QPointF underB = view->mapToData(b);
        QVERIFY(std::abs(underB.x() - underA.x()) < 1e-9 * fitted.width());
        QVERIFY(std::abs(underB.y() - underA.y()) < 1e-9 * fitted.height());
        // Ticks: round multiples of their step, inside the range, at least two on each axis.
        const LandscapePicture::Layout l = view->layout();
        const QRectF r = view->picture().range();
        for (const AxisTicks& t : {view->picture().strainTicks(l), view->picture().phiTicks(l)}) {
            QVERIFY(t.values.size() >= 2);
            for (double v : t.values)
                QVERIFY(std::abs(v / t.step - std::round(v / t.step)) < 1e-9);
        }
        for (double v : view->picture().strainTicks(l).values)
            QVERIFY(v >= r.left() && v <= r.right());
        for (double v : view->picture().phiTicks(l).values)
            QVERIFY(v >= r.top() && v <= r.bottom());
        // What is drawn: every visible interior cell has its colour where the view maps it.
        view->setShowContours(false);
        view->setShowLines(false);
        const QImage img = view->grab().toImage();
        const LandscapeMap& m = *shearMap();
        int checked = 0;
        for (const auto& [c, cell] : interiorCells(m)) {
            const QPointF at = view->cellPosition(cell.first, cell.second);
            if (!plot.adjusted(2, 2, -2, -2).contains(at))
                continue;
            QVERIFY(isColor(img.pixel(at.toPoint()), view->picture().familyColor(c), 0));
            ++checked;
        }
        QVERIFY(checked >= 2);
        view->fitView();
        QCOMPARE(view->picture().range(), fitted);
    }

    // A click on a computed cell reports it.
    void clickReportsTheCell() {
        showView();
        QSignalSpy clicks(view.get(), &LandscapeView::cellClicked);
        const QPointF at = view->cellPosition(7, 11) + QPointF(1, -1);
        sendMouse(view.get(), QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(clicks.count(), 1);
        QCOMPARE(clicks.first().at(0).toInt(), 7);
        QCOMPARE(clicks.first().at(1).toInt(), 11);
        int j = 0, k = 0;
        QVERIFY(view->cellAtPosition(at, j, k));
        QCOMPARE(j, 7);
        QCOMPARE(k, 11);
        QVERIFY(!view->cellAtPosition(QPointF(1, 1), j, k));
    }

    // The highlighted family keeps its colour and gets an outline; the rest is dimmed; a
    // neighbour is outlined in its own colour; the state and the path are drawn.
    void familyHighlight() {
        LandscapePicture p = regionsOnly();
        const LandscapeMap& m = *shearMap();
        const auto cells = interiorCells(m);
        std::vector<int> families;
        for (const auto& [c, cell] : cells)
            if (c >= 0)
                families.push_back(c);
        QVERIFY(families.size() >= 2);
        const int f = families[0], g = families[1];
        const QImage plain = renderLandscape(p, {800, 560});
        QCOMPARE(countColor(plain, LandscapePicture::highlightColor()), 0);
        p.setHighlight(f);
        QCOMPARE(p.highlight(), f);
        const QImage lit = renderLandscape(p, {800, 560});
        QVERIFY(isColor(pixelAt(lit, p, centre(m, cells.at(f))), p.familyColor(f), 0));
        // Dimmed: 150/255 of white over the colour.
        const QColor c = p.familyColor(g);
        const double a = 150 / 255.0;
        const QColor dim(int(std::lround(c.red() * (1 - a) + 255 * a)),
                         int(std::lround(c.green() * (1 - a) + 255 * a)),
                         int(std::lround(c.blue() * (1 - a) + 255 * a)));
        QVERIFY(isColor(pixelAt(lit, p, centre(m, cells.at(g))), dim, 2));
        const int outline = countColor(lit, LandscapePicture::highlightColor(), 10);
        // The outline runs around the family: at least its extent's perimeter in pixels.
        const Family& fam = m.analysis.families[f];
        const double perimeter = 2 * (560 - 60) / double(m.rows) * (fam.rowMax - fam.rowMin + 1);
        QVERIFY2(outline > perimeter, qPrintable(QString("%1 %2").arg(outline).arg(perimeter)));
        QVERIFY(p.legendEntries().contains(QString("family %1").arg(f)));
        p.setSecondary(g);
        QVERIFY(countColor(renderLandscape(p, {800, 560}), LandscapePicture::secondaryColor(), 10) >
                20);
        // The state shown and the session's path.
        p.setState(centre(m, cells.at(f)));
        p.setPath(QPolygonF({centre(m, cells.at(f)), centre(m, cells.at(g))}));
        const QImage marked = renderLandscape(p, {800, 560});
        QVERIFY(countColor(marked, LandscapePicture::stateColor(), 10) > 30);
        QVERIFY(p.legendEntries().contains("state shown") &&
                p.legendEntries().contains("session path"));
        // A family index out of range highlights nothing.
        p.setHighlight(int(m.analysis.families.size()));
        QCOMPARE(p.highlight(), -1);
    }

    // PNG at the size asked for, SVG with the picture as vector paths and text, PDF with a page
    // of that size; a file that cannot be written is an error and leaves nothing.
    void exportsPngSvgAndPdf() {
        LandscapePicture p;
        p.setMap(shearMap());
        QTemporaryDir dir;
        const QString png = dir.filePath("l.png"), svg = dir.filePath("l.svg"),
                      pdf = dir.filePath("l.pdf");
        QCOMPARE(exportLandscape(p, png, {1234, 777}), QString());
        QCOMPARE(QImage(png).size(), QSize(1234, 777));
        QCOMPARE(exportLandscape(p, svg, {900, 620}), QString());
        QSvgRenderer renderer(svg);
        QVERIFY(renderer.isValid());
        QCOMPARE(renderer.viewBoxF(), QRectF(0, 0, 900, 620));
        QFile f(svg);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        // A path per region, a polyline per boundary line and contour, the labels as text.
        QVERIFY(text.count("<path") > int(shearMap()->analysis.families.size()));
        QVERIFY(text.count("<polyline") >= int(p.lines().size() + p.contours().lines.size()));
        QVERIFY(!text.contains("<image"));
        for (const QString label : {"point changes", "jump changes", "0.82", "γ", "φ"})
            QVERIFY2(text.contains(">" + label) || text.contains(label + "<"), qPrintable(label));
        QCOMPARE(exportLandscape(p, pdf, {900, 620}), QString());
        QFile g(pdf);
        QVERIFY(g.open(QIODevice::ReadOnly));
        const QByteArray bytes = g.readAll();
        QVERIFY(bytes.startsWith("%PDF-"));
        QVERIFY(bytes.contains("/MediaBox [0 0 900.000000 620.000000]"));
        // Bad paths and sizes.
        const QString missing = dir.filePath("no/such/folder/l.png");
        QVERIFY(!exportLandscape(p, missing, {800, 600}).isEmpty());
        QVERIFY(!QFile::exists(missing));
        QVERIFY(exportLandscape(p, dir.filePath("l.jpg"), {800, 600}).contains(".png"));
        QVERIFY(!exportLandscape(p, dir.filePath("big.png"), {50000, 600}).isEmpty());
        QVERIFY(!QFile::exists(dir.filePath("big.png")));
    }

    // The picture of the preset's landscape (default contours, lines, merges, legend) against
    // its reference image. Measured against this reference (mean difference / bad pixels): the
    // same picture 0 / 0; without contours 0.22 % / 0.66 %; contours at half the spacing 0.20 % /
    // 0.63 %; without the boundary lines 0.71 % / 1.4 %; a family highlighted 4.7 % / 19 %;
    // coloured by z 11 % / 29 %. QPainter's raster engine is the same on any machine but for
    // the text, so the tolerance is 0.1 % / 0.3 %: each of these fails.
    void matchesReferenceImage() {
        LandscapePicture p;
        p.setMap(shearMap());
        const QString why = imageBaseline::mismatch(renderLandscape(p, {760, 520}),
                                                    "landscape_gamma_phi", {0.001, 0.003});
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }
};

QTEST_MAIN(TestLandscapeView)
#include "test_landscape_view.moc"
