#include "PlotsPainter.hpp"
#include "AxisTicks.hpp"
#include "ModulusName.hpp"
#include "PlotPanelStyle.hpp"
#include "ScenePainter.hpp"
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace jamscope::render {

namespace {

struct Curve {
    double FrameObservables::*value;
    QColor color;
};

struct Panel {
    QString title;
    std::vector<Curve> curves;
};

std::array<Panel, 4> panelsOf(const PlotsInput& in) {
    const ModulusName m = modulusName(in.protocol, in.ensemble);
    const QString e = energySymbol(in.ensemble);
    const QString q = strainSymbol(in.strainName);
    const QString stress =
        in.protocol == Protocol::Compression ? QStringLiteral("p") : QStringLiteral("Σ_") + q;
    return {{{e + QStringLiteral(" \u2212 ") + e + QStringLiteral("₀"),
              {{&FrameObservables::energy, Qt::black}}},
             {stress, {{&FrameObservables::stress, Qt::black}}},
             {m.symbol + QStringLiteral(" (grey: affine)"),
              {{&FrameObservables::modulusAffine, QColor(150, 150, 150)},
               {&FrameObservables::modulus, Qt::black}}},
             {QStringLiteral("z \u2212 z_iso"), {{&FrameObservables::excessZ, Qt::black}}}}};
}

/// The value range of a panel's curves over the run (finite values only), widened to round ticks.
AxisTicks rangeOf(const Panel& panel, const std::vector<FrameObservables>& points, double origin,
                  double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const Curve& c : panel.curves)
        for (const FrameObservables& p : points) {
            const double v = p.*c.value - (c.value == &FrameObservables::energy ? origin : 0);
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
    if (!(hi > lo)) { // one value, or none: a range around it (unit around 0)
        const double mid = std::isfinite(lo) ? lo : 0;
        const double pad = mid != 0 ? std::abs(mid) * 0.1 : 1.0;
        lo = mid - pad;
        hi = mid + pad;
    }
    return roundRange(lo, hi, 4);
}

void drawPlotPanel(QPainter& p, const PlotsInput& in, const Panel& panel, long current,
                   const QRectF& box, double text, double x0, double x1) {
    const std::vector<FrameObservables>& pts = in.points;
    const double origin = pts.empty() ? 0 : pts.front().energy;
    double y0 = 0, y1 = 1;
    const AxisTicks ticks = rangeOf(panel, pts, origin, y0, y1);
    const QRectF plot(box.left() + 5.5 * text, box.top() + 1.5 * text, box.width() - 6 * text,
                      box.height() - 2.2 * text);
    auto X = [&](double x) { return plot.left() + (x - x0) / (x1 - x0) * plot.width(); };
    auto Y = [&](double y) { return plot.bottom() - (y - y0) / (y1 - y0) * plot.height(); };
    p.setFont(textFont(text));
    p.setPen(Qt::black);
    p.drawText(QRectF(plot.left(), box.top(), plot.width(), 1.4 * text),
               Qt::AlignLeft | Qt::AlignVCenter, panel.title);
    p.setPen(QPen(QColor(120, 120, 120), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
    for (std::size_t k = 0; k < ticks.values.size(); ++k) {
        const double y = Y(ticks.values[k]);
        p.drawLine(QPointF(plot.left() - 0.3 * text, y), QPointF(plot.left(), y));
        p.drawText(QRectF(box.left(), y - text, plot.left() - box.left() - 0.5 * text, 2 * text),
                   Qt::AlignRight | Qt::AlignVCenter, ticks.labels[static_cast<int>(k)]);
    }
    p.save();
    p.setClipRect(plot);
    // The contact changes so far, as ticks along the bottom.
    p.setPen(QPen(eventColor(ChangeType::Jump), 2));
    for (const long c : in.changes)
        if (c <= current && c < static_cast<long>(pts.size()))
            p.drawLine(QPointF(X(pts[c].strain), plot.bottom()),
                       QPointF(X(pts[c].strain), plot.bottom() - 0.6 * text));
    for (const Curve& c : panel.curves) {
        QPainterPath path;
        bool open = false;
        for (long k = 0; k <= current && k < static_cast<long>(pts.size()); ++k) {
            const double v = pts[k].*c.value - (c.value == &FrameObservables::energy ? origin : 0);
            if (!std::isfinite(v)) {
                open = false;
                continue;
            }
            const QPointF q(X(pts[k].strain), Y(v));
            open ? path.lineTo(q) : path.moveTo(q);
            open = true;
        }
        p.setPen(QPen(c.color, 1.5));
        p.drawPath(path);
    }
    if (current >= 0 && current < static_cast<long>(pts.size())) {
        p.setPen(QPen(QColor(31, 119, 180), 1, Qt::DashLine));
        const double x = X(pts[current].strain);
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    }
    p.restore();
}

} // namespace

void paintPlots(QPainter& p, const PlotsInput& in, long current, const QRectF& area, double text) {
    if (in.points.empty())
        return;
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
    for (const FrameObservables& q : in.points) {
        x0 = std::min(x0, q.strain);
        x1 = std::max(x1, q.strain);
    }
    if (!(x1 > x0)) {
        x0 -= 1e-6;
        x1 += 1e-6;
    }
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    const auto panels = panelsOf(in);
    const double h = area.height() / panels.size();
    for (std::size_t k = 0; k < panels.size(); ++k)
        drawPlotPanel(p, in, panels[k], current,
                      QRectF(area.left(), area.top() + k * h, area.width(), h), text, x0, x1);
    // The strain axis, once, under the last plot.
    p.setFont(textFont(text));
    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), area.bottom() - 1.2 * text, area.width(), 1.2 * text),
               Qt::AlignHCenter | Qt::AlignVCenter,
               QStringLiteral("%1 from %2 to %3")
                   .arg(strainSymbol(in.strainName))
                   .arg(x0, 0, 'g', 6)
                   .arg(x1, 0, 'g', 6));
    p.restore();
}

} // namespace jamscope::render
