#include "LegendPainter.hpp"
#include "ScenePainter.hpp"
#include "SceneStyle.hpp"
#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace jamscope::render {

using scene::LegendEntry;

namespace {

double rowHeight(double text) {
    return 1.6 * text;
}
double symbolWidth(double text) {
    return 2.4 * text;
}

void symbol(QPainter& p, const LegendEntry& e, const QRectF& r, double text) {
    const QColor c = toQColor(e.color);
    const double y = r.center().y();
    switch (e.symbol) {
    case LegendEntry::Symbol::Line:
        p.setPen(QPen(c, 0.35 * text, Qt::SolidLine, Qt::FlatCap));
        p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        break;
    case LegendEntry::Symbol::DashedLine: {
        QPen pen(c, 0.35 * text, Qt::CustomDashLine, Qt::FlatCap);
        // Three dashes of 60 % (as a removed contact's).
        const double period = r.width() / 3 / pen.widthF();
        pen.setDashPattern(
            {scene::kRemovedDashDuty * period, (1 - scene::kRemovedDashDuty) * period});
        p.setPen(pen);
        p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        break;
    }
    case LegendEntry::Symbol::DashedCircle: {
        const double radius = 0.45 * text;
        QPen pen(c, scene::kOverlayPixels, Qt::CustomDashLine, Qt::FlatCap);
        const double period =
            2 * 3.14159265358979323846 * radius / scene::kCircleDashes / scene::kOverlayPixels;
        pen.setDashPattern({0.5 * period, 0.5 * period});
        p.setPen(pen);
        p.drawEllipse(QPointF(r.center().x(), y), radius, radius);
        break;
    }
    }
}

} // namespace

QRectF legendBox(const std::vector<LegendEntry>& entries, QSizeF size) {
    const double text = textPixels(size);
    if (entries.empty())
        return {};
    const QFontMetricsF metrics(textFont(text));
    double widest = 0;
    for (const LegendEntry& e : entries)
        widest = std::max(widest, metrics.horizontalAdvance(QString::fromStdString(e.label)));
    const double pad = 0.5 * text;
    const double w = pad + symbolWidth(text) + pad + widest + pad;
    const double h = 2 * pad + rowHeight(text) * entries.size();
    const double margin = 0.6 * text;
    return QRectF(margin, size.height() - margin - h, w, h);
}

void paintLegend(QPainter& p, const std::vector<LegendEntry>& entries, QSizeF size) {
    const double text = textPixels(size);
    const QRectF box = legendBox(entries, size);
    if (box.isEmpty())
        return;
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    paintPanel(p, box);
    p.setFont(textFont(text));
    const double pad = 0.5 * text;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const double top = box.top() + pad + k * rowHeight(text);
        const QRectF sym(box.left() + pad, top, symbolWidth(text), rowHeight(text));
        symbol(p, entries[k], sym, text);
        p.setPen(toQColor(scene::kText));
        p.drawText(QRectF(sym.right() + pad, top, box.right() - sym.right() - pad, rowHeight(text)),
                   Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(entries[k].label));
    }
    p.restore();
}

} // namespace jamscope::render
