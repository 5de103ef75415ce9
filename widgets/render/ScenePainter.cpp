#include "ScenePainter.hpp"
#include "ColorBarPainter.hpp"
#include "LegendPainter.hpp"
#include "SceneStyle.hpp"
#include <QPainter>
#include <QPainterPath>
#include <QPen>
#include <algorithm>
#include <cmath>

namespace jamscope::render {

using namespace scene;

QColor toQColor(Rgb c) {
    return QColor(c.r, c.g, c.b);
}

double textPixels(QSizeF size) {
    return std::max(9.0, std::min(size.width(), size.height()) / 40);
}

QFont textFont(double pixels) {
    QFont f;
    f.setPixelSize(std::max(1, static_cast<int>(std::lround(pixels))));
    return f;
}

void paintPanel(QPainter& p, const QRectF& box) {
    QColor back = toQColor(kBackground);
    back.setAlpha(225);
    p.setPen(QPen(toQColor(kOutline), 1));
    p.setBrush(back);
    p.drawRect(box);
}

namespace {

constexpr double pi = 3.14159265358979323846;

/// The visible world rectangle grown by `margin`, to cull what cannot show.
struct Bounds {
    double x0, y0, x1, y1;
    bool touches(double x, double y, double r) const {
        return x + r >= x0 && x - r <= x1 && y + r >= y0 && y - r <= y1;
    }
    bool touches(const Segment& s, double r) const {
        return std::max(s.ax, s.bx) + r >= x0 && std::min(s.ax, s.bx) - r <= x1 &&
               std::max(s.ay, s.by) + r >= y0 && std::min(s.ay, s.by) - r <= y1;
    }
};

class Drawer {
public:
    Drawer(QPainter& p, const PackingScene& s, const ViewTransform& t)
        : p_(p), s_(s), t_(t), wpp_(t.worldPerPixel()) {
        const auto b = t.worldBounds();
        bounds_ = {b[0], b[1], b[2], b[3]};
    }

    void all() {
        p_.save();
        p_.setRenderHint(QPainter::Antialiasing, true);
        if (s_.images)
            for (const Point& a : s_.imageOffsets()) {
                disks(a, kImageLightening);
                contacts(a, kImageLightening);
            }
        disks({0, 0}, 0);
        cell();
        contacts({0, 0}, 0);
        overlay();
        changes();
        arrows();
        highlights();
        p_.restore();
    }

private:
    QPointF px(double x, double y) const {
        const Point q = t_.toPixel(x, y);
        return {q.x, q.y};
    }
    QColor color(Rgb c, double lightening) const {
        return toQColor(lightening > 0 ? packing::lighter(c, lightening) : c);
    }

    void disks(Point shift, double lightening) {
        const double rim = kOutlinePixels;
        QPen pen(color(kOutline, lightening), rim);
        p_.setPen(pen);
        for (std::size_t i = 0; i < s_.disks.size(); ++i) {
            const Disk& d = s_.disks[i];
            const double x = d.x + shift.x, y = d.y + shift.y;
            if (!bounds_.touches(x, y, d.r))
                continue;
            p_.setBrush(color(s_.fills[i], lightening));
            // The rim lies inside the disk's radius, as on screen.
            const double r = d.r / wpp_;
            if (r > rim) {
                p_.setPen(pen);
                p_.drawEllipse(px(x, y), r - rim / 2, r - rim / 2);
            } else {
                p_.setPen(Qt::NoPen);
                p_.drawEllipse(px(x, y), r, r);
            }
        }
        p_.setBrush(Qt::NoBrush);
    }

    void cell() {
        QPolygonF poly;
        for (const Point& c : s_.cellCorners)
            poly << px(c.x, c.y);
        QPen pen(toQColor(kCell), kCellPixels);
        pen.setJoinStyle(Qt::MiterJoin);
        p_.setPen(pen);
        p_.drawPolygon(poly);
    }

    void contacts(Point shift, double lightening) {
        // Rattler contacts under the backbone, as on screen.
        for (const bool backbone : {false, true}) {
            const QColor c = color(backbone ? kContact : kRattlerContact, lightening);
            for (const ContactLine& l : s_.contacts) {
                if (l.backbone != backbone)
                    continue;
                const Segment g{l.s.ax + shift.x, l.s.ay + shift.y, l.s.bx + shift.x,
                                l.s.by + shift.y};
                if (!bounds_.touches(g, l.halfWidth))
                    continue;
                const double w = 2 * std::max(l.halfWidth / wpp_, kContactMinPixels / 2);
                p_.setPen(QPen(c, w, Qt::SolidLine, Qt::FlatCap));
                p_.drawLine(px(g.ax, g.ay), px(g.bx, g.by));
            }
        }
    }

    /// A dashed pen whose pattern puts `dashes` dashes of `duty` along `length` pixels.
    static QPen dashed(QColor c, double width, double length, int dashes, double duty) {
        QPen pen(c, width, Qt::CustomDashLine, Qt::FlatCap);
        const double period = length / std::max(1, dashes) / width; // in pen widths
        pen.setDashPattern({std::max(1e-3, duty * period), std::max(1e-3, (1 - duty) * period)});
        return pen;
    }

    void dashedSegment(const DashedSegment& d, QColor c, double width) {
        const QPointF a = px(d.s.ax, d.s.ay), b = px(d.s.bx, d.s.by);
        const double len = std::hypot(b.x() - a.x(), b.y() - a.y());
        p_.setPen(dashed(c, width, len, d.dashes, d.duty));
        p_.drawLine(a, b);
    }

    void overlay() {
        const QColor c = toQColor(kOverlay);
        for (const Circle& o : s_.overlayDisks) {
            if (!bounds_.touches(o.x, o.y, o.r))
                continue;
            const double r = o.r / wpp_;
            p_.setPen(dashed(c, kOverlayPixels, 2 * pi * r, kCircleDashes, 0.5));
            p_.drawEllipse(px(o.x, o.y), r, r);
        }
        for (const DashedSegment& d : s_.overlayContacts)
            if (bounds_.touches(d.s, 0))
                dashedSegment(d, c, kOverlayPixels);
    }

    void changes() {
        const double w = kChangeWidth * s_.meanDiameter / wpp_;
        p_.setPen(QPen(toQColor(kAdded), w, Qt::SolidLine, Qt::FlatCap));
        for (const Segment& g : s_.added)
            p_.drawLine(px(g.ax, g.ay), px(g.bx, g.by));
        for (const DashedSegment& d : s_.removed)
            dashedSegment(d, toQColor(kRemoved), w);
    }

    void arrows() {
        p_.setPen(Qt::NoPen);
        p_.setBrush(toQColor(kArrow));
        for (const Arrow& a : s_.arrows) {
            if (!bounds_.touches(Segment{a.x, a.y, a.tx, a.ty}, a.headHalf))
                continue;
            QPainterPath path;
            const auto outline = arrowOutline(a);
            path.moveTo(px(outline[0].x, outline[0].y));
            for (std::size_t k = 1; k < outline.size(); ++k)
                path.lineTo(px(outline[k].x, outline[k].y));
            path.closeSubpath();
            p_.drawPath(path);
        }
        p_.setBrush(Qt::NoBrush);
    }

    void highlights() {
        p_.setPen(QPen(toQColor(kHighlight), kHighlightPixels));
        for (const Circle& h : s_.highlights) {
            const double r = h.r / wpp_ + kHighlightGapPixels;
            p_.drawEllipse(px(h.x, h.y), r, r);
        }
    }

    QPainter& p_;
    const PackingScene& s_;
    const ViewTransform& t_;
    double wpp_;
    Bounds bounds_{};
};

} // namespace

void paintPrimitives(QPainter& painter, const PackingScene& scene, const ViewTransform& transform) {
    if (scene.empty)
        return;
    Drawer(painter, scene, transform).all();
}

void paintScene(QPainter& painter, const PackingScene& scene, const ViewState& view, QSizeF size) {
    painter.fillRect(QRectF(QPointF(0, 0), size), toQColor(kBackground));
    paintPrimitives(painter, scene, ViewTransform(view, size.width(), size.height()));
    paintDecorations(painter, scene, size);
}

void paintDecorations(QPainter& painter, const PackingScene& scene, QSizeF size) {
    if (scene.hasColorBar())
        paintColorBar(painter, scene.colorScale, size);
    paintLegend(painter, scene.legend(), size);
}

} // namespace jamscope::render
