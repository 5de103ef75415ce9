#include "PlotPanel.hpp"
#include "AxisTicks.hpp"
#include "ModulusName.hpp"
#include "PlotPanelStyle.hpp"
#include "io/AtomicFile.hpp"

#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QCursor>
#include <QGraphicsLayout>
#include <QGridLayout>
#include <QImage>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QTextStream>
#include <QTimer>
#include <QToolTip>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace jamscope {

namespace {

constexpr int curvePlot[PlotPanel::curveCount] = {0, 1, 2, 2, 3};
constexpr int mainCurve[PlotPanel::plotCount] = {0, 1, 2, 4};

int typeIndex(ChangeType t) {
    return t == ChangeType::Point ? 0 : 1;
}

QString number(double v) {
    return QString::number(v, 'g', 10);
}

// The axis range shown for the values in r: a 5% margin, and a finite width for a single value.
void paddedRange(double lo, double hi, bool margin, double& a, double& b) {
    double span = hi - lo;
    if (!(span > 1e-12 * std::max(std::abs(lo), std::abs(hi))) || span <= 0) {
        const double m = std::max(std::abs(lo), std::abs(hi));
        span = m > 0 ? 0.1 * m : 1.0;
        lo -= span / 2;
        hi += span / 2;
    }
    const double pad = margin ? 0.05 * span : 0.0;
    a = lo - pad;
    b = hi + pad;
}

} // namespace

void PlotPanel::Range::add(double v) {
    if (!std::isfinite(v))
        return;
    if (empty) {
        lo = hi = v;
        empty = false;
    } else {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
}

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(2);
    // One legend for the four plots, in one line: each chart's own would take a third of a
    // small chart's height and be cut short (exports, which have room, draw them).
    legend_ = new QLabel(this);
    legend_->setObjectName("plotLegend");
    legend_->setTextFormat(Qt::RichText);
    legend_->setWordWrap(true);
    legend_->setAlignment(Qt::AlignCenter);
    grid->addWidget(legend_, 0, 0, 1, 2);
    const QColor curveColors[curveCount] = {QColor(40, 40, 40), QColor(40, 40, 40),
                                            QColor(40, 40, 40), QColor(150, 150, 150),
                                            QColor(40, 40, 40)};
    for (int p = 0; p < plotCount; ++p) {
        PlotItems& it = plots_[p];
        it.chart = new QChart;
        // Room on the right for the label of a tick at the end of the strain axis.
        it.chart->setMargins(QMargins(2, 2, 16, 2));
        it.chart->legend()->setAlignment(Qt::AlignBottom);
        it.chart->legend()->hide();
        it.chart->setAnimationOptions(QChart::NoAnimation);
        QFont titleFont = it.chart->titleFont();
        titleFont.setPointSizeF(std::max(7.0, font().pointSizeF() - 0.5));
        it.chart->setTitleFont(titleFont);
        it.x = new QCategoryAxis;
        it.y = new QCategoryAxis;
        it.chart->addAxis(it.x, Qt::AlignBottom);
        it.chart->addAxis(it.y, Qt::AlignLeft);
        it.view = new QChartView(it.chart, this);
        it.view->setRenderHint(QPainter::Antialiasing);
        it.view->setMinimumSize(170, 130);
        grid->addWidget(it.view, 1 + p / 2, p % 2);
    }
    for (int c = 0; c < curveCount; ++c) {
        auto* s = new QLineSeries;
        QPen pen(curveColors[c]);
        pen.setWidthF(1.5);
        s->setPen(pen);
        PlotItems& it = plots_[curvePlot[c]];
        it.chart->addSeries(s);
        s->attachAxis(it.x);
        s->attachAxis(it.y);
        connect(s, &QXYSeries::hovered, this,
                [this, c](const QPointF& pt, bool state) { showHover(c, pt, state); });
        curves_[c] = s;
    }
    for (int p = 0; p < plotCount; ++p) {
        PlotItems& it = plots_[p];
        for (ChangeType t : {ChangeType::Point, ChangeType::Jump}) {
            auto* s = new QScatterSeries;
            s->setName(eventTypeName(t));
            s->setColor(eventColor(t));
            s->setBorderColor(eventColor(t));
            s->setMarkerSize(7);
            s->setMarkerShape(t == ChangeType::Point ? QScatterSeries::MarkerShapeCircle
                                                     : QScatterSeries::MarkerShapeRectangle);
            it.chart->addSeries(s);
            s->attachAxis(it.x);
            s->attachAxis(it.y);
            connect(s, &QXYSeries::hovered, this, [this, p, t](const QPointF& pt, bool state) {
                if (!state) {
                    QToolTip::hideText();
                    return;
                }
                QToolTip::showText(QCursor::pos(),
                                   QStringLiteral("%1\n%2 = %3")
                                       .arg(eventTypeName(t), strainLabel_, number(pt.x())),
                                   plots_[p].view);
            });
            it.events[typeIndex(t)] = s;
        }
        it.cursor = new QLineSeries;
        QPen pen(QColor(120, 120, 120));
        pen.setStyle(Qt::DashLine);
        pen.setWidthF(1.0);
        it.cursor->setPen(pen);
        it.chart->addSeries(it.cursor);
        it.cursor->attachAxis(it.x);
        it.cursor->attachAxis(it.y);
        for (QLegendMarker* m : it.chart->legend()->markers(it.cursor))
            m->setVisible(false);
        connect(it.y, &QValueAxis::rangeChanged, this, [this, p] { updateCursor(p); });
    }
    flushTimer_ = new QTimer(this);
    flushTimer_->setSingleShot(true);
    flushTimer_->setInterval(flushInterval);
    connect(flushTimer_, &QTimer::timeout, this, &PlotPanel::flush);
    Frame defaults;
    applyLabels(defaults);
    updateRanges();
}

PlotPanel::~PlotPanel() = default;

QChart* PlotPanel::chart(Plot plot) {
    flush();
    return plots_[plot].chart;
}
QChartView* PlotPanel::chartView(Plot plot) {
    flush();
    return plots_[plot].view;
}
QLineSeries* PlotPanel::series(Curve curve) {
    flush();
    return curves_[curve];
}
QScatterSeries* PlotPanel::eventSeries(Plot plot, ChangeType type) {
    flush();
    return plots_[plot].events[typeIndex(type)];
}
QLineSeries* PlotPanel::cursorSeries(Plot plot) {
    flush();
    return plots_[plot].cursor;
}
QValueAxis* PlotPanel::axisX(Plot plot) {
    flush();
    return plots_[plot].x;
}
QValueAxis* PlotPanel::axisY(Plot plot) {
    flush();
    return plots_[plot].y;
}

QString PlotPanel::legendText() const {
    return legend_->text();
}

int PlotPanel::eventMarkerCount(ChangeType type) const {
    int n = 0;
    for (const Marker& m : markers_)
        n += m.type == type;
    return n;
}

void PlotPanel::applyLabels(const Frame& f) {
    strainLabel_ = strainSymbol(f.strainName);
    const bool compression = f.protocol == Protocol::Compression;
    const bool fixedPressure = f.ensemble == Ensemble::FixedPressure;
    const ModulusName modulus = modulusName(f.protocol, f.ensemble);
    curveNames_[EnergyCurve] = energySymbol(f.ensemble);
    curveNames_[StressCurve] =
        compression ? QStringLiteral("p") : QStringLiteral("Σ_") + strainLabel_;
    curveNames_[ModulusCurve] = modulus.symbol;
    curveNames_[ModulusAffineCurve] = curveNames_[ModulusCurve] + QStringLiteral(" affine");
    curveNames_[ContactCurve] = QStringLiteral("z − z_iso");
    for (int c = 0; c < curveCount; ++c)
        curves_[c]->setName(curveNames_[c]);
    const QString titles[plotCount] = {
        fixedPressure ? QStringLiteral("Enthalpy H") : QStringLiteral("Energy U"),
        compression ? QStringLiteral("Pressure p")
                    : QStringLiteral("Stress ") + curveNames_[StressCurve],
        modulus.symbol + QStringLiteral(" ") + modulus.path,
        QStringLiteral("Coordination z − z_iso")};
    plots_[EnergyPlot].view->setToolTip(fixedPressure
                                            ? tr("The enthalpy H = U + p_t A, drawn from its "
                                                 "value in the first frame, H₀")
                                            : tr("The energy U, drawn from its value in the "
                                                 "first frame, U₀"));
    plots_[ModulusPlot].view->setToolTip(modulus.details);
    legend_->setText(
        tr("<span style='color:#282828'>━</span> %1 &nbsp; <span style='color:#969696'>━</span> "
           "%1 affine &nbsp; <span style='color:%2'>●</span> point change &nbsp; "
           "<span style='color:%3'>■</span> jump change")
            .arg(curveNames_[ModulusCurve], eventColor(ChangeType::Point).name(),
                 eventColor(ChangeType::Jump).name()));
    for (int p = 0; p < plotCount; ++p) {
        plots_[p].chart->setTitle(titles[p]);
        plots_[p].x->setTitleText(strainLabel_);
        plots_[p].y->setTitleText(p == ModulusPlot ? curveNames_[ModulusCurve]
                                                   : curveNames_[mainCurve[p]]);
    }
}

double PlotPanel::plotted(const Row& row, int curve) const {
    return row[1 + curve] - (curve == EnergyCurve ? energyOrigin_ : 0.0);
}

void PlotPanel::addRow(const Frame& f) {
    if (rows_.empty()) {
        // U or H is drawn from the first frame's value: its changes (what a point or jump change
        // does to it) are many digits below the value itself, and would not fit the axis labels.
        energyOrigin_ = f.energy;
        // Built by concatenation: QString::arg would read "%1₀" as "%10" (₀ has a digit value).
        const QString& e = curveNames_[EnergyCurve];
        const QString origin = e + QStringLiteral("₀");
        plots_[EnergyPlot].y->setTitleText(e + QStringLiteral(" − ") + origin);
        plots_[EnergyPlot].chart->setTitle(plots_[EnergyPlot].chart->title() +
                                           QStringLiteral(", ") + origin + QStringLiteral(" = ") +
                                           QString::number(f.energy, 'g', 7));
    }
    Row row;
    row[0] = f.strain;
    row[1 + EnergyCurve] = f.energy;
    row[1 + StressCurve] = f.stress;
    row[1 + ModulusCurve] = f.modulus;
    row[1 + ModulusAffineCurve] = f.modulusAffine;
    row[1 + ContactCurve] = f.z - f.zIso;
    // The events happened in the step from the previous frame to this one: mark them on the
    // segment between the two.
    const Row* prev = rows_.empty() ? nullptr : &rows_.back();
    for (const ContactChange& e : f.events) {
        Marker m;
        m.frame = static_cast<long>(rows_.size());
        m.strain = e.strain;
        m.type = e.type;
        double t = 1;
        if (prev && (*prev)[0] != row[0])
            t = std::clamp((e.strain - (*prev)[0]) / (row[0] - (*prev)[0]), 0.0, 1.0);
        for (int p = 0; p < plotCount; ++p) {
            const int c = mainCurve[p];
            const double y = plotted(row, c);
            m.y[p] = prev ? plotted(*prev, c) + t * (y - plotted(*prev, c)) : y;
        }
        markers_.push_back(m);
        for (int p = 0; p < plotCount; ++p)
            marks_[p][typeIndex(m.type)].append(QPointF(m.strain, m.y[p]));
    }
    rows_.push_back(row);
    xRange_.add(row[0]);
    for (int c = 0; c < curveCount; ++c)
        yRange_[curvePlot[c]].add(plotted(row, c));
    drawLastRow();
    dirty_ = true;
}

void PlotPanel::drawLastRow() {
    const long n = static_cast<long>(rows_.size()) - 1;
    const Row& row = rows_.back();
    const bool onGrid = n % stride_ == 0;
    for (int c = 0; c < curveCount; ++c) {
        const QPointF pt(row[0], plotted(row, c));
        if (tail_)
            drawn_[c].last() = pt;
        else
            drawn_[c].append(pt);
    }
    tail_ = !onGrid;
    if (drawn_[0].size() > maxDrawnPoints)
        redrawAll();
}

void PlotPanel::redrawAll() {
    const long n = static_cast<long>(rows_.size());
    while (n > 0 && (n - 1) / stride_ + 2 > maxDrawnPoints)
        stride_ *= 2;
    for (int c = 0; c < curveCount; ++c) {
        QList<QPointF>& pts = drawn_[c];
        pts.clear();
        pts.reserve(static_cast<int>(n / stride_ + 2));
        for (long i = 0; i < n; i += stride_)
            pts.append(QPointF(rows_[i][0], plotted(rows_[i], c)));
        if (n > 0 && (n - 1) % stride_ != 0)
            pts.append(QPointF(rows_[n - 1][0], plotted(rows_[n - 1], c)));
    }
    tail_ = n > 0 && (n - 1) % stride_ != 0;
}

void PlotPanel::updateRanges() {
    double x0 = 0, x1 = 1;
    if (!xRange_.empty)
        paddedRange(xRange_.lo, xRange_.hi, false, x0, x1);
    for (int p = 0; p < plotCount; ++p) {
        double y0 = 0, y1 = 1;
        if (!yRange_[p].empty)
            paddedRange(yRange_[p].lo, yRange_[p].hi, true, y0, y1);
        // The strain axis spans the data exactly, with at most three round ticks (a narrow plot
        // has room for three strain labels); the value axes widen to round ticks, at most four
        // (more do not fit the height of a small plot: Qt elides them to "...").
        if (plots_[p].x->min() != x0 || plots_[p].x->max() != x1)
            applyTicks(plots_[p].x, x0, x1, roundTicks(x0, x1, 3));
        if (yShown_[p][0] != y0 || yShown_[p][1] != y1) {
            yShown_[p] = {y0, y1};
            double lo = y0, hi = y1;
            const AxisTicks ticks = roundRange(lo, hi, 4);
            applyTicks(plots_[p].y, lo, hi, ticks);
        }
    }
}

void PlotPanel::updateCursor(int p) {
    QLineSeries* s = plots_[p].cursor;
    if (!hasCursor_) {
        if (s->count() > 0)
            s->clear();
        return;
    }
    s->replace(
        QList<QPointF>{QPointF(cursor_, plots_[p].y->min()), QPointF(cursor_, plots_[p].y->max())});
}

void PlotPanel::appendFrame(FramePtr frame) {
    if (!frame)
        return;
    if (rows_.empty())
        applyLabels(*frame);
    addRow(*frame);
    scheduleFlush();
}

void PlotPanel::scheduleFlush() {
    if (!flushTimer_->isActive())
        flushTimer_->start();
}

void PlotPanel::flush() {
    flushTimer_->stop();
    if (!dirty_)
        return;
    dirty_ = false;
    for (int c = 0; c < curveCount; ++c)
        curves_[c]->replace(drawn_[c]);
    for (int p = 0; p < plotCount; ++p)
        for (int t = 0; t < 2; ++t)
            if (plots_[p].events[t]->count() != marks_[p][t].size())
                plots_[p].events[t]->replace(marks_[p][t]);
    updateRanges();
    for (int p = 0; p < plotCount; ++p)
        updateCursor(p);
}

void PlotPanel::clear() {
    rows_.clear();
    markers_.clear();
    stride_ = 1;
    tail_ = false;
    xRange_ = Range();
    yRange_.fill(Range());
    yShown_.fill({0.0, 0.0});
    hasCursor_ = false;
    dirty_ = false;
    flushTimer_->stop();
    for (auto& d : drawn_)
        d.clear();
    for (auto& pm : marks_)
        for (auto& m : pm)
            m.clear();
    for (QLineSeries* s : curves_)
        s->clear();
    for (PlotItems& it : plots_) {
        it.events[0]->clear();
        it.events[1]->clear();
        it.cursor->clear();
    }
    updateRanges();
}

void PlotPanel::setFrames(const std::vector<FramePtr>& frames) {
    const bool cursor = hasCursor_;
    clear();
    hasCursor_ = cursor;
    bool first = true;
    for (const FramePtr& f : frames) {
        if (!f)
            continue;
        if (first)
            applyLabels(*f);
        first = false;
        addRow(*f);
    }
    dirty_ = true;
    flush();
}

void PlotPanel::truncate(long count) {
    count = std::max(0L, count);
    if (count >= frameCount())
        return;
    rows_.resize(static_cast<std::size_t>(count));
    markers_.erase(std::remove_if(markers_.begin(), markers_.end(),
                                  [&](const Marker& m) { return m.frame >= count; }),
                   markers_.end());
    xRange_ = Range();
    yRange_.fill(Range());
    for (const Row& row : rows_) {
        xRange_.add(row[0]);
        for (int c = 0; c < curveCount; ++c)
            yRange_[curvePlot[c]].add(plotted(row, c));
    }
    for (auto& pm : marks_)
        for (auto& m : pm)
            m.clear();
    for (const Marker& m : markers_)
        for (int p = 0; p < plotCount; ++p)
            marks_[p][typeIndex(m.type)].append(QPointF(m.strain, m.y[p]));
    // Fewer rows may need a finer stride: the finest that keeps maxDrawnPoints.
    stride_ = 1;
    redrawAll();
    dirty_ = true;
    flush();
}

void PlotPanel::setCurrentStrain(double strain) {
    hasCursor_ = std::isfinite(strain);
    cursor_ = strain;
    if (dirty_)
        return; // the flush draws it
    for (int p = 0; p < plotCount; ++p)
        updateCursor(p);
}

QString PlotPanel::hoverText(Curve curve, const QPointF& point) const {
    const QString& name = curveNames_[curve];
    QString y = name + QStringLiteral(" = ");
    if (curve == EnergyCurve)
        y += number(point.y() + energyOrigin_) + QStringLiteral(" (") + name +
             QStringLiteral(" − ") + name + QStringLiteral("₀ = ") + number(point.y()) +
             QStringLiteral(")");
    else
        y += number(point.y());
    return QStringLiteral("%1 = %2\n").arg(strainLabel_, number(point.x())) + y;
}

void PlotPanel::showHover(int curve, const QPointF& point, bool state) {
    if (!state) {
        QToolTip::hideText();
        return;
    }
    QToolTip::showText(QCursor::pos(), hoverText(static_cast<Curve>(curve), point),
                       plots_[curvePlot[curve]].view);
}

bool PlotPanel::fail(const QString& message) {
    error_ = message;
    return false;
}

void PlotPanel::renderPlots(QPainter& painter, const QRectF& target) {
    flush();
    // An export has room for each chart's legend, which the screen leaves out.
    struct Legends {
        std::array<PlotItems, plotCount>& plots;
        explicit Legends(std::array<PlotItems, plotCount>& p) : plots(p) {
            for (PlotItems& it : plots)
                it.chart->legend()->show();
        }
        ~Legends() {
            for (PlotItems& it : plots)
                it.chart->legend()->hide();
        }
    } shown(plots_);
    const double w = target.width() / 2, h = target.height() / 2;
    for (int p = 0; p < plotCount; ++p) {
        const QRectF cell(target.x() + (p % 2) * w, target.y() + (p / 2) * h, w, h);
        QChart* c = plots_[p].chart;
        // Lay the chart out at the cell's size (fonts keep their size), draw it, put it back.
        const QRectF old = c->geometry();
        c->setGeometry(QRectF(old.topLeft(), cell.size()));
        if (c->layout())
            c->layout()->activate();
        c->scene()->render(&painter, cell, QRectF(old.topLeft(), cell.size()),
                           Qt::IgnoreAspectRatio);
        c->setGeometry(old);
        if (c->layout())
            c->layout()->activate();
    }
}

bool PlotPanel::exportImage(const QString& path, render::ImageFormat format, QSize size,
                            double scale) {
    error_.clear();
    flush();
    if (path.isEmpty())
        return fail(tr("no file name given"));
    render::ImageRequest request;
    request.size = size;
    request.scale = scale;
    request.title = tr("Jamscope plots");
    request.description = tr("Energy, stress, modulus and z - z_iso against %1").arg(strainLabel_);
    try {
        render::writeImage(path.toStdString(), format, request,
                           [this](QPainter& painter, QSizeF area) {
                               painter.fillRect(QRectF(QPointF(0, 0), area), Qt::white);
                               painter.setRenderHint(QPainter::Antialiasing);
                               painter.setRenderHint(QPainter::TextAntialiasing);
                               renderPlots(painter, QRectF(QPointF(0, 0), area));
                           });
    } catch (const std::exception& e) {
        return fail(QString::fromStdString(e.what()));
    }
    return true;
}

bool PlotPanel::exportPng(const QString& path, QSize size, double scale) {
    return exportImage(path, render::ImageFormat::Png, size, scale);
}

QSize PlotPanel::vectorSize() const {
    return isVisible() && width() >= 200 && height() >= 150 ? size() : QSize(1200, 900);
}

bool PlotPanel::exportSvg(const QString& path, QSize size) {
    return exportImage(path, render::ImageFormat::Svg, size.isEmpty() ? vectorSize() : size, 1);
}

bool PlotPanel::exportPdf(const QString& path, QSize size) {
    return exportImage(path, render::ImageFormat::Pdf, size.isEmpty() ? vectorSize() : size, 1);
}

bool PlotPanel::exportCsv(const QString& path) {
    error_.clear();
    flush();
    if (path.isEmpty())
        return fail(tr("no file name given"));
    QString text = QStringLiteral("strain,energy,stress,modulus,modulus_affine,z_minus_ziso\n");
    for (const Row& r : rows_) {
        for (std::size_t k = 0; k < r.size(); ++k) {
            if (k)
                text += ',';
            text += QString::number(r[k], 'g', 17);
        }
        text += '\n';
    }
    try {
        writeFileAtomically(path.toStdString(), text.toStdString());
    } catch (const std::exception& e) {
        return fail(QString::fromStdString(e.what()));
    }
    return true;
}

} // namespace jamscope
