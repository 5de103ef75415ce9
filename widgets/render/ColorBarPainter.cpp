#include "ColorBarPainter.hpp"
#include "ScenePainter.hpp"
#include "SceneStyle.hpp"
#include <QFont>
#include <QLinearGradient>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace jamscope::render {

using scene::ColorScale;

QRectF colorBarStrip(QSizeF size) {
    const double w = scene::kLegendFraction * size.width();
    return QRectF(size.width() - w, 0, w, size.height());
}

namespace {

struct Layout {
    QRectF heading, bar;
    double text = 10;
};

Layout layoutOf(const ColorScale& s, const QRectF& strip, double text) {
    Layout l;
    l.text = text;
    const double margin = 0.08 * strip.width();
    const std::string heading = s.heading();
    const int lines = 1 + static_cast<int>(std::count(heading.begin(), heading.end(), '\n'));
    const double top = strip.top() + std::max(0.04 * strip.height(), 0.6 * text);
    l.heading = QRectF(strip.left() + margin, top, strip.width() - 2 * margin, 1.3 * text * lines);
    const double barTop = l.heading.bottom() + 0.8 * text;
    const double barBottom = strip.bottom() - std::max(0.06 * strip.height(), 0.8 * text);
    const double width = std::min(0.3 * (strip.width() - 2 * margin), 2.0 * text);
    l.bar = QRectF(strip.left() + margin, barTop, width, std::max(1.0, barBottom - barTop));
    return l;
}

void label(QPainter& p, const Layout& l, double y, const QString& text) {
    const QRectF r(l.bar.right() + 0.5 * l.text, y - l.text, 1e4, 2 * l.text);
    p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter, text);
}

AxisTicks ticksOn(const ColorScale& s, double barPixels, double text) {
    if (s.kind != ColorScale::Kind::Continuous || s.uniform)
        return {};
    const int most = std::clamp(static_cast<int>(barPixels / (2.5 * text)), 2, 5);
    return roundTicks(s.lo, s.hi, most);
}

} // namespace

AxisTicks colorBarTicks(const ColorScale& s, QSizeF size) {
    const double text = textPixels(size);
    return ticksOn(s, layoutOf(s, colorBarStrip(size), text).bar.height(), text);
}

void paintColorBar(QPainter& p, const ColorScale& s, QSizeF size) {
    const QRectF strip = colorBarStrip(size);
    const double text = textPixels(size);
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    p.fillRect(strip, toQColor(scene::kBackground));
    const Layout l = layoutOf(s, strip, text);
    p.setFont(textFont(text));
    p.setPen(toQColor(scene::kText));
    p.drawText(l.heading, Qt::AlignLeft | Qt::AlignTop, QString::fromStdString(s.heading()));
    const QRectF& bar = l.bar;
    if (s.kind == ColorScale::Kind::Categories) {
        const int m = std::max<int>(1, static_cast<int>(s.categories.size()));
        const double h = bar.height() / m;
        for (int k = 0; k < m && k < static_cast<int>(s.categories.size()); ++k) {
            const QRectF box(bar.left(), bar.bottom() - (k + 1) * h, bar.width(), h);
            p.fillRect(box, toQColor(s.category(static_cast<std::size_t>(k))));
            label(p, l, box.center().y(), QString::number(s.categories[k]));
        }
    } else if (s.uniform) {
        p.fillRect(bar, toQColor(s.at(0.5)));
    } else {
        QLinearGradient g(bar.bottomLeft(), bar.topLeft());
        constexpr int stops = 32;
        for (int k = 0; k <= stops; ++k)
            g.setColorAt(double(k) / stops, toQColor(s.at(double(k) / stops)));
        p.fillRect(bar, g);
        const AxisTicks ticks = ticksOn(s, bar.height(), text);
        p.setPen(QPen(toQColor(scene::kText), 1));
        for (std::size_t k = 0; k < ticks.values.size(); ++k) {
            const double y = bar.bottom() - (ticks.values[k] - s.lo) / (s.hi - s.lo) * bar.height();
            p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 0.3 * text, y));
            label(p, l, y, ticks.labels[static_cast<int>(k)]);
        }
    }
    p.setPen(QPen(toQColor(scene::kOutline), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(bar);
    p.restore();
}

} // namespace jamscope::render
