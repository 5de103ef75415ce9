#include "LandscapePicture.hpp"
#include <QFontMetricsF>
#include <QLinearGradient>
#include <QObject>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace jamscope {

namespace {

QFont pictureFont(double scale) {
    QFont f;
    // Pixel sizes, not points: the same picture on a screen, in a PNG, an SVG (90 dpi) or a PDF.
    f.setPixelSize(std::max(1, static_cast<int>(std::lround(12 * scale))));
    return f;
}

QPen pen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine) {
    QPen p(c, width, style, Qt::FlatCap, Qt::RoundJoin);
    return p;
}

QPen jumpPen(double scale) {
    QPen p = pen(jumpLineColor(), 1.8 * scale);
    p.setDashPattern({3.0, 2.0}); // in units of the pen width
    return p;
}

QPolygonF diamond(QPointF c, double r) {
    return QPolygonF({c + QPointF(0, -r), c + QPointF(r, 0), c + QPointF(0, r), c + QPointF(-r, 0),
                      c + QPointF(0, -r)});
}

/// What one legend line shows.
enum class Sample {
    Isostatic,
    Hyperstatic,
    Unjammed,
    NotComputed,
    PointLine,
    JumpLine,
    JammingLine,
    Contour,
    Merge,
    State,
    Path,
    Highlight,
    Secondary
};

struct Entry {
    Sample sample;
    QString text;
};

} // namespace

QString scientificText(double v) {
    if (v == 0 || !std::isfinite(v))
        return QString::number(v);
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(v))));
    if (exponent >= -2 && exponent <= 3)
        return QString::number(v, 'g', 3);
    const double mantissa = v / std::pow(10.0, exponent);
    static const QString digits = QStringLiteral("⁰¹²³⁴⁵⁶⁷⁸⁹");
    QString power;
    for (const QChar c : QString::number(exponent))
        power += c == '-' ? QStringLiteral("⁻") : QString(digits[c.digitValue()]);
    const QString m = QString::number(mantissa, 'g', 3);
    return (m == "1" ? QString() : m + QStringLiteral("·")) + QStringLiteral("10") + power;
}

QColor LandscapePicture::highlightColor() {
    return QColor(20, 60, 220);
}

QColor LandscapePicture::secondaryColor() {
    return QColor(255, 140, 0);
}

QColor LandscapePicture::stateColor() {
    return QColor(200, 0, 200);
}

QColor LandscapePicture::backgroundColor() {
    return QColor(242, 242, 242);
}

void LandscapePicture::setScene(LandscapeScenePtr scene) {
    const LandscapeMapPtr& map = scene ? scene->map : nullptr;
    const bool sameGrid =
        map && map_ && map->spec == map_->spec && map->sourceDelta == map_->sourceDelta;
    scene_ = map ? std::move(scene) : nullptr;
    map_ = map;
    if (!sameGrid) {
        range_ = extent();
        highlight_ = secondary_ = -1;
    }
    palette_ = map_ ? landscapePalette(*map_, coloring_) : LandscapePalette{};
    if (!map_)
        contours_ = {};
    else if (scene_->contours.spacing == resolvedSpacing(*map_, spacingRequest_))
        contours_ = scene_->contours;
    else
        contours_ = stressContours(*map_, resolvedSpacing(*map_, spacingRequest_));
    // A family index of the same grid may name another region once more columns are labelled.
    const int h = highlight_, s = secondary_;
    setHighlight(map_ && map_->family(h) ? h : -1);
    setSecondary(map_ && map_->family(s) ? s : -1);
    changed();
}

void LandscapePicture::setMap(LandscapeMapPtr map) {
    setScene(map ? buildLandscapeScene(std::move(map), spacingRequest_) : nullptr);
}

const std::vector<BoundaryPolyline>& LandscapePicture::lines() const {
    static const std::vector<BoundaryPolyline> none;
    return scene_ ? scene_->lines : none;
}

void LandscapePicture::setColoring(LandscapeColoring coloring) {
    coloring_ = coloring;
    palette_ = map_ ? landscapePalette(*map_, coloring_) : LandscapePalette{};
    changed();
}

void LandscapePicture::setContourSpacing(double spacing) {
    spacingRequest_ = spacing > 0 ? spacing : 0;
    contours_ =
        map_ ? stressContours(*map_, resolvedSpacing(*map_, spacingRequest_)) : StressContours{};
    changed();
}

void LandscapePicture::setShowContours(bool show) {
    showContours_ = show;
    changed();
}

void LandscapePicture::setShowLines(bool show) {
    showLines_ = show;
    changed();
}

void LandscapePicture::setShowLegend(bool show) {
    showLegend_ = show;
    changed();
}

void LandscapePicture::setHighlight(int family) {
    highlight_ = map_ && map_->family(family) ? family : -1;
    highlightOutline_ = map_ ? familyOutline(*map_, highlight_) : QPainterPath();
    changed(); // the legend names it
}

void LandscapePicture::setSecondary(int family) {
    secondary_ = map_ && map_->family(family) ? family : -1;
    secondaryOutline_ = map_ ? familyOutline(*map_, secondary_) : QPainterPath();
    changed();
}

void LandscapePicture::setState(std::optional<QPointF> state) {
    if (state.has_value() != state_.has_value())
        changed(); // the legend shows it
    state_ = state;
}

void LandscapePicture::setPath(QPolygonF path) {
    if ((path.size() > 1) != (path_.size() > 1))
        changed();
    path_ = std::move(path);
}

void LandscapePicture::setRange(const QRectF& range) {
    range_ = range;
    changed();
}

QRectF LandscapePicture::extent() const {
    if (!map_)
        return {0, 0, 1, 1};
    const Axis& q = map_->spec.strainAxis;
    const Axis& phi = map_->spec.phiAxis;
    return {q.start - q.step / 2, phi.start - phi.step / 2, q.count * q.step, phi.count * phi.step};
}

QColor LandscapePicture::familyColor(int family) const {
    if (family >= 0 && family < static_cast<int>(palette_.family.size()))
        return palette_.family[family];
    return family == kUnjammed ? unjammedColor() : notComputedColor();
}

QString LandscapePicture::strainSymbol() const {
    return map_ && map_->spec.strain == Protocol::Polydispersity ? QStringLiteral("η")
                                                                 : QStringLiteral("γ");
}

LandscapePicture::Layout LandscapePicture::layout(const QRectF& target) const {
    Layout l;
    l.scale = std::clamp(std::min(target.width() / 760, target.height() / 520), 1.0, 8.0);
    const double s = l.scale;
    const QFontMetricsF fm(pictureFont(s));
    const double left = fm.horizontalAdvance(QStringLiteral("0.0000")) + fm.height() + 18 * s;
    const double bottom = 2 * fm.height() + 14 * s;
    const double top = 10 * s;
    double right = 12 * s;
    const double legendWidth = 200 * s;
    const bool legend = showLegend_ && target.width() - left - right - legendWidth > 200 * s;
    if (legend)
        right += legendWidth;
    l.plot = QRectF(target.left() + left, target.top() + top,
                    std::max(1.0, target.width() - left - right),
                    std::max(1.0, target.height() - top - bottom));
    if (legend)
        l.legend =
            QRectF(l.plot.right() + 14 * s, l.plot.top(), legendWidth - 14 * s, l.plot.height());
    return l;
}

QTransform LandscapePicture::dataToTarget(const Layout& l) const {
    const double sx = l.plot.width() / range_.width();
    const double sy = l.plot.height() / range_.height();
    return QTransform(sx, 0, 0, -sy, l.plot.left() - range_.left() * sx,
                      l.plot.bottom() + range_.top() * sy);
}

AxisTicks LandscapePicture::strainTicks(const Layout& l) const {
    const int n = std::max(2, static_cast<int>(l.plot.width() / (90 * l.scale)));
    return roundTicks(range_.left(), range_.right(), n);
}

AxisTicks LandscapePicture::phiTicks(const Layout& l) const {
    const int n = std::max(2, static_cast<int>(l.plot.height() / (45 * l.scale)));
    return roundTicks(range_.top(), range_.bottom(), n);
}

void LandscapePicture::paint(QPainter& p, const QRectF& target) const {
    paintBase(p, target);
    paintOverlays(p, target);
}

void LandscapePicture::paintBase(QPainter& p, const QRectF& target) const {
    p.save();
    const Layout l = layout(target);
    p.fillRect(target, Qt::white);
    p.setFont(pictureFont(l.scale));
    if (map_) {
        const QTransform t = dataToTarget(l);
        p.save();
        p.setClipRect(l.plot);
        paintRegions(p, l, t);
        p.setRenderHint(QPainter::Antialiasing, true);
        if (showContours_)
            paintContours(p, l, t);
        if (showLines_)
            paintLines(p, l, t);
        p.restore();
    } else {
        p.fillRect(l.plot, backgroundColor());
        p.setPen(Qt::darkGray);
        p.drawText(l.plot, Qt::AlignCenter | Qt::TextWordWrap,
                   QObject::tr("No landscape: open one (File > Open landscape...) or compute one "
                               "(Landscape > Landscape around this packing...)"));
    }
    paintAxes(p, l);
    if (!l.legend.isEmpty())
        paintLegend(p, l);
    p.restore();
}

void LandscapePicture::paintOverlays(QPainter& p, const QRectF& target) const {
    if (!map_)
        return;
    p.save();
    const Layout l = layout(target);
    const QTransform t = dataToTarget(l);
    // Inside the plot's frame.
    p.setClipRect(l.plot.adjusted(l.scale, l.scale, -l.scale, -l.scale));
    p.setRenderHint(QPainter::Antialiasing, true);
    paintHighlights(p, l, t);
    paintSession(p, l, t);
    p.restore();
}

void LandscapePicture::paintRegions(QPainter& p, const Layout& l, const QTransform& t) const {
    // Without antialiasing: neighbouring regions meet without a seam.
    p.setRenderHint(QPainter::Antialiasing, false);
    p.fillRect(l.plot, backgroundColor());
    p.setPen(Qt::NoPen);
    const LandscapeRegions& regions = scene_->regions;
    if (!regions.notComputed.isEmpty()) {
        const QPainterPath path = t.map(regions.notComputed);
        p.fillPath(path, notComputedColor());
        p.fillPath(path, QBrush(QColor(160, 160, 160), Qt::BDiagPattern));
    }
    p.fillPath(t.map(regions.unjammed), unjammedColor());
    for (std::size_t f = 0; f < regions.families.size(); ++f)
        p.fillPath(t.map(regions.families[f]), familyColor(static_cast<int>(f)));
}

void LandscapePicture::paintContours(QPainter& p, const Layout& l, const QTransform& t) const {
    p.setPen(pen(contourColor(), 0.8 * l.scale));
    for (const QPolygonF& line : contours_.lines)
        p.drawPolyline(t.map(line));
}

void LandscapePicture::paintLines(QPainter& p, const Layout& l, const QTransform& t) const {
    const double s = l.scale;
    p.setPen(pen(jammingLineColor(), 1 * s));
    for (const BoundaryPolyline& line : scene_->lines)
        if (line.style == LineStyle::Jamming)
            p.drawPolyline(t.map(line.points));
    p.setPen(pen(pointLineColor(), 1.5 * s));
    for (const BoundaryPolyline& line : scene_->lines)
        if (line.style == LineStyle::Point)
            p.drawPolyline(t.map(line.points));
    // Jump lines on top, dashed red on a white casing that keeps them visible on red regions.
    for (const BoundaryPolyline& line : scene_->lines)
        if (line.style == LineStyle::Jump) {
            const QPolygonF points = t.map(line.points);
            p.setPen(pen(QColor(255, 255, 255, 220), 3.4 * s));
            p.drawPolyline(points);
            p.setPen(jumpPen(s));
            p.drawPolyline(points);
        }
    p.setPen(pen(Qt::black, 1.2 * s));
    p.setBrush(Qt::white);
    for (const MergePoint& m : map_->analysis.merges)
        p.drawPolygon(diamond(t.map(QPointF(m.strain, m.phi)), 5 * s));
    p.setBrush(Qt::NoBrush);
}

void LandscapePicture::paintHighlights(QPainter& p, const Layout& l, const QTransform& t) const {
    const double s = l.scale;
    if (highlight_ >= 0) {
        // Everything but the family dimmed: the plot with the family's cells cut out (its cells
        // do not overlap, so the odd-even rule leaves them unfilled).
        QPainterPath dim;
        dim.setFillRule(Qt::OddEvenFill);
        dim.addRect(l.plot);
        dim.addPath(t.map(scene_->regions.families[highlight_]));
        p.setRenderHint(QPainter::Antialiasing, false);
        p.fillPath(dim, QColor(255, 255, 255, 150));
        p.setRenderHint(QPainter::Antialiasing, true);
        p.strokePath(t.map(highlightOutline_), pen(highlightColor(), 2.4 * s));
    }
    if (secondary_ >= 0)
        p.strokePath(t.map(secondaryOutline_), pen(secondaryColor(), 2.2 * s));
}

void LandscapePicture::paintSession(QPainter& p, const Layout& l, const QTransform& t) const {
    const double s = l.scale;
    if (path_.size() > 1) {
        p.setPen(pen(stateColor(), 1.6 * s));
        p.drawPolyline(t.map(path_));
    }
    if (state_) {
        const QPointF c = t.map(*state_);
        p.setPen(pen(stateColor(), 2 * s));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(c, 5 * s, 5 * s);
        p.drawLine(c - QPointF(9 * s, 0), c - QPointF(5 * s, 0));
        p.drawLine(c + QPointF(5 * s, 0), c + QPointF(9 * s, 0));
        p.drawLine(c - QPointF(0, 9 * s), c - QPointF(0, 5 * s));
        p.drawLine(c + QPointF(0, 5 * s), c + QPointF(0, 9 * s));
    }
}

void LandscapePicture::paintAxes(QPainter& p, const Layout& l) const {
    const double s = l.scale;
    const QFontMetricsF fm(p.font());
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(pen(Qt::black, 1 * s));
    p.setBrush(Qt::NoBrush);
    p.drawRect(l.plot);
    if (!map_)
        return;
    p.setRenderHint(QPainter::Antialiasing, true);
    const QTransform t = dataToTarget(l);
    const AxisTicks x = strainTicks(l), y = phiTicks(l);
    const double tick = 5 * s;
    double labelsLeft = l.plot.left();
    for (std::size_t i = 0; i < x.values.size(); ++i) {
        const double px = t.map(QPointF(x.values[i], range_.top())).x();
        p.drawLine(QPointF(px, l.plot.bottom()), QPointF(px, l.plot.bottom() + tick));
        const QString text = x.labels[static_cast<int>(i)];
        const double w = fm.horizontalAdvance(text);
        p.drawText(QPointF(px - w / 2, l.plot.bottom() + tick + 2 * s + fm.ascent()), text);
    }
    for (std::size_t i = 0; i < y.values.size(); ++i) {
        const double py = t.map(QPointF(range_.left(), y.values[i])).y();
        p.drawLine(QPointF(l.plot.left() - tick, py), QPointF(l.plot.left(), py));
        const QString text = y.labels[static_cast<int>(i)];
        const double w = fm.horizontalAdvance(text);
        const double x0 = l.plot.left() - tick - 3 * s - w;
        labelsLeft = std::min(labelsLeft, x0);
        p.drawText(QPointF(x0, py + fm.ascent() / 2 - fm.descent() / 2), text);
    }
    QFont big = p.font();
    big.setPixelSize(std::max(1, static_cast<int>(std::lround(14 * s))));
    p.setFont(big);
    const QFontMetricsF bm(big);
    const QString q = strainSymbol();
    p.drawText(QPointF(l.plot.center().x() - bm.horizontalAdvance(q) / 2,
                       l.plot.bottom() + tick + 4 * s + fm.height() + bm.ascent()),
               q);
    const QString phi = QStringLiteral("φ");
    p.drawText(QPointF(labelsLeft - 6 * s - bm.horizontalAdvance(phi),
                       l.plot.center().y() + bm.ascent() / 2),
               phi);
    p.setFont(pictureFont(s));
}

namespace {

std::vector<Entry> legendOf(const LandscapeMap* map, LandscapeColoring coloring,
                            const StressContours& contours, bool showContours, bool showLines,
                            int highlight, int secondary, bool state, bool path, const QString& q) {
    std::vector<Entry> e;
    if (coloring == LandscapeColoring::Network) {
        e.push_back({Sample::Isostatic, QObject::tr("isostatic")});
        e.push_back({Sample::Hyperstatic, QObject::tr("hyperstatic")});
    }
    e.push_back({Sample::Unjammed, QObject::tr("unjammed")});
    if (map && map->finishedColumns < map->columns)
        e.push_back({Sample::NotComputed, QObject::tr("not computed yet")});
    if (showLines) {
        e.push_back({Sample::PointLine, QObject::tr("point changes")});
        e.push_back({Sample::JumpLine, QObject::tr("jump changes")});
        e.push_back({Sample::JammingLine, QObject::tr("jamming onset")});
        if (map && !map->analysis.merges.empty())
            e.push_back({Sample::Merge, QObject::tr("merge of point lines")});
    }
    if (showContours && contours.tooMany)
        e.push_back(
            {Sample::Contour,
             QObject::tr("Σ_%1: spacing too fine (%2 levels)").arg(q).arg(contours.levels)});
    else if (showContours && contours.spacing > 0)
        e.push_back({Sample::Contour,
                     QObject::tr("Σ_%1, Δ = %2").arg(q, scientificText(contours.spacing))});
    if (highlight >= 0)
        e.push_back({Sample::Highlight, QObject::tr("family %1").arg(highlight)});
    if (secondary >= 0)
        e.push_back({Sample::Secondary, QObject::tr("family %1").arg(secondary)});
    if (state)
        e.push_back({Sample::State, QObject::tr("state shown")});
    if (path)
        e.push_back({Sample::Path, QObject::tr("session path")});
    return e;
}

} // namespace

QStringList LandscapePicture::legendEntries() const {
    QStringList out;
    if (coloring_ == LandscapeColoring::Coordination)
        out << QStringLiteral("z");
    for (const Entry& e :
         legendOf(map_.get(), coloring_, contours_, showContours_, showLines_, highlight_,
                  secondary_, state_.has_value(), path_.size() > 1, strainSymbol()))
        out << e.text;
    return out;
}

void LandscapePicture::paintColorBar(QPainter& p, const Layout& l, double top) const {
    const double s = l.scale;
    const QFontMetricsF fm(p.font());
    const QRectF bar(l.legend.left() + 6 * s, top + fm.height() + 4 * s, 14 * s, 110 * s);
    p.setPen(Qt::black);
    p.drawText(QPointF(bar.left(), top + fm.ascent()), QStringLiteral("z"));
    QLinearGradient g(bar.bottomLeft(), bar.topLeft());
    for (int i = 0; i <= 10; ++i)
        g.setColorAt(i / 10.0, coordinationColor(i / 10.0));
    p.fillRect(bar, g);
    p.setPen(pen(Qt::black, 1 * s));
    p.drawRect(bar);
    const double lo = palette_.zMin, hi = palette_.zMax > lo ? palette_.zMax : lo + 1;
    const AxisTicks ticks = roundTicks(lo, hi, 6);
    for (std::size_t i = 0; i < ticks.values.size(); ++i) {
        const double y = bar.bottom() - (ticks.values[i] - lo) / (hi - lo) * bar.height();
        p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 4 * s, y));
        p.drawText(QPointF(bar.right() + 7 * s, y + fm.ascent() / 2 - fm.descent() / 2),
                   ticks.labels[static_cast<int>(i)]);
    }
}

void LandscapePicture::paintLegend(QPainter& p, const Layout& l) const {
    const double s = l.scale;
    const QFontMetricsF fm(p.font());
    const double rowHeight = 1.45 * fm.height();
    const double sample = 26 * s;
    double y = l.legend.top();
    p.setRenderHint(QPainter::Antialiasing, true);
    if (coloring_ == LandscapeColoring::Coordination) {
        paintColorBar(p, l, y);
        y += fm.height() + 124 * s;
    }
    // The first network colours of each kind, as the regions show them.
    std::vector<QColor> iso, hyper;
    if (map_)
        for (std::size_t f = 0; f < palette_.family.size(); ++f) {
            auto& list = map_->analysis.families[f].excess() > 0 ? hyper : iso;
            if (list.size() < 3 &&
                std::find(list.begin(), list.end(), palette_.family[f]) == list.end())
                list.push_back(palette_.family[f]);
        }
    for (int k = 0; iso.size() < 3; ++k)
        iso.push_back(isostaticColor(k));
    for (int k = 0; hyper.size() < 3; ++k)
        hyper.push_back(hyperstaticColor(k));
    for (const Entry& e :
         legendOf(map_.get(), coloring_, contours_, showContours_, showLines_, highlight_,
                  secondary_, state_.has_value(), path_.size() > 1, strainSymbol())) {
        if (y + rowHeight > l.legend.bottom())
            break;
        const QRectF box(l.legend.left(), y + (rowHeight - 12 * s) / 2, sample, 12 * s);
        const double mid = box.center().y();
        const QLineF line(box.left(), mid, box.right(), mid);
        p.setBrush(Qt::NoBrush);
        switch (e.sample) {
        case Sample::Isostatic:
        case Sample::Hyperstatic: {
            const auto& colors = e.sample == Sample::Isostatic ? iso : hyper;
            for (int i = 0; i < 3; ++i)
                p.fillRect(QRectF(box.left() + i * box.width() / 3, box.top(), box.width() / 3,
                                  box.height()),
                           colors[i]);
            break;
        }
        case Sample::Unjammed:
            p.fillRect(box, unjammedColor());
            p.setPen(pen(Qt::gray, 1 * s));
            p.drawRect(box);
            break;
        case Sample::NotComputed:
            p.fillRect(box, notComputedColor());
            p.fillRect(box, QBrush(QColor(160, 160, 160), Qt::BDiagPattern));
            break;
        case Sample::PointLine:
            p.setPen(pen(pointLineColor(), 1.5 * s));
            p.drawLine(line);
            break;
        case Sample::JumpLine:
            p.setPen(jumpPen(s));
            p.drawLine(line);
            break;
        case Sample::JammingLine:
            p.setPen(pen(jammingLineColor(), 1 * s));
            p.drawLine(line);
            break;
        case Sample::Contour:
            p.setPen(pen(contourColor(), 0.8 * s));
            p.drawLine(line);
            break;
        case Sample::Merge:
            p.setPen(pen(Qt::black, 1.2 * s));
            p.setBrush(Qt::white);
            p.drawPolygon(diamond(box.center(), 5 * s));
            break;
        case Sample::State:
            p.setPen(pen(stateColor(), 2 * s));
            p.drawEllipse(box.center(), 5 * s, 5 * s);
            break;
        case Sample::Path:
            p.setPen(pen(stateColor(), 1.6 * s));
            p.drawLine(line);
            break;
        case Sample::Highlight:
            p.setPen(pen(highlightColor(), 2.4 * s));
            p.drawRect(box.adjusted(2 * s, 1 * s, -2 * s, -1 * s));
            break;
        case Sample::Secondary:
            p.setPen(pen(secondaryColor(), 2.2 * s));
            p.drawRect(box.adjusted(2 * s, 1 * s, -2 * s, -1 * s));
            break;
        }
        p.setPen(Qt::black);
        const double textLeft = box.right() + 7 * s;
        const QString text = fm.elidedText(e.text, Qt::ElideRight, l.legend.right() - textLeft);
        p.drawText(QPointF(textLeft, mid + fm.ascent() / 2 - fm.descent() / 2), text);
        y += rowHeight;
    }
}

} // namespace jamscope
