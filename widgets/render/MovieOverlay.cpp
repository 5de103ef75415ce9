#include "MovieOverlay.hpp"
#include "PlotPanelStyle.hpp"
#include "ScenePainter.hpp"
#include "SceneStyle.hpp"
#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace jamscope::render {

QStringList overlayLines(const Frame& f, long step, long steps,
                         const std::optional<LastChange>& last) {
    const QString q = strainSymbol(f.strainName);
    QStringList lines{QStringLiteral("%1 = %2,  step %3 of %4")
                          .arg(q)
                          .arg(f.strain, 0, 'g', 8)
                          .arg(step)
                          .arg(steps)};
    if (!last)
        return lines;
    const QString contacts =
        QStringLiteral("+%1 \u2212%2 contacts").arg(last->added).arg(last->removed);
    if (last->event)
        lines << QStringLiteral("last change: %1 at %2 = %3 (step %4), %5")
                     .arg(eventTypeName(last->event->type), q)
                     .arg(last->event->strain, 0, 'g', 8)
                     .arg(last->frame)
                     .arg(contacts);
    else
        lines << QStringLiteral("last change: in step %1, %2").arg(last->frame).arg(contacts);
    return lines;
}

void paintOverlay(QPainter& p, const QStringList& lines, QSizeF size) {
    if (lines.isEmpty())
        return;
    const double text = textPixels(size);
    const QFont font = textFont(text);
    const QFontMetricsF metrics(font);
    double widest = 0;
    for (const QString& l : lines)
        widest = std::max(widest, metrics.horizontalAdvance(l));
    const double pad = 0.5 * text, row = 1.4 * text, margin = 0.6 * text;
    const QRectF box(margin, margin, widest + 2 * pad, lines.size() * row + 2 * pad);
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    paintPanel(p, box);
    p.setFont(font);
    p.setPen(toQColor(scene::kText));
    for (int k = 0; k < lines.size(); ++k)
        p.drawText(QRectF(box.left() + pad, box.top() + pad + k * row, widest + pad, row),
                   Qt::AlignLeft | Qt::AlignVCenter, lines[k]);
    p.restore();
}

} // namespace jamscope::render
