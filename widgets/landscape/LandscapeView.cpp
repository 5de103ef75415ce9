#include "LandscapeView.hpp"
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

namespace jamscope {

namespace {

/// A click that moves less than this many pixels between press and release is not a drag.
constexpr double clickSlop = 4;

QString number(double v, int digits = 4) {
    return QString::number(v, 'g', digits);
}

} // namespace

LandscapeView::LandscapeView(QWidget* parent) : QWidget(parent) {
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setFocusPolicy(Qt::ClickFocus);
}

void LandscapeView::setMap(LandscapeMapPtr map) {
    setScene(map ? buildLandscapeScene(std::move(map), picture_.contourSpacingRequest()) : nullptr);
}

void LandscapeView::setScene(LandscapeScenePtr scene) {
    const bool fitted = fitted_;
    picture_.setScene(std::move(scene));
    if (fitted)
        picture_.setRange(picture_.extent());
    update();
}

void LandscapeView::setColoring(LandscapeColoring coloring) {
    picture_.setColoring(coloring);
    update();
}

void LandscapeView::setContourSpacing(double spacing) {
    picture_.setContourSpacing(spacing);
    update();
}

void LandscapeView::setShowContours(bool show) {
    picture_.setShowContours(show);
    update();
}

void LandscapeView::setShowLines(bool show) {
    picture_.setShowLines(show);
    update();
}

void LandscapeView::setShowLegend(bool show) {
    picture_.setShowLegend(show);
    update();
}

void LandscapeView::setHighlight(int family) {
    picture_.setHighlight(family);
    update();
}

void LandscapeView::setSecondary(int family) {
    picture_.setSecondary(family);
    update();
}

void LandscapeView::setState(std::optional<QPointF> strainPhi) {
    picture_.setState(strainPhi);
    update();
}

void LandscapeView::setPath(QPolygonF strainPhi) {
    picture_.setPath(std::move(strainPhi));
    update();
}

void LandscapeView::fitView() {
    fitted_ = true;
    picture_.setRange(picture_.extent());
    update();
    emit viewChanged();
}

bool LandscapeView::isFitted() const {
    return fitted_;
}

void LandscapeView::zoomBy(double factor, QPointF anchor) {
    if (!(factor > 0) || !std::isfinite(factor))
        return;
    const QRectF r = picture_.range();
    const QPointF d = mapToData(anchor);
    // The anchor keeps its place: its distances to the edges shrink by the factor.
    const QRectF next(d.x() - (d.x() - r.left()) / factor, d.y() - (d.y() - r.top()) / factor,
                      r.width() / factor, r.height() / factor);
    // No closer than a hundredth of a cell, no farther than a hundred grids.
    const QRectF e = picture_.extent();
    if (next.width() < e.width() / (100.0 * std::max(1, map() ? map()->columns : 1)) ||
        next.width() > 100 * e.width())
        return;
    fitted_ = false;
    picture_.setRange(next);
    update();
    emit viewChanged();
}

void LandscapeView::panBy(QPointF delta) {
    const LandscapePicture::Layout l = layout();
    const QRectF r = picture_.range();
    const double dx = -delta.x() * r.width() / l.plot.width();
    const double dy = delta.y() * r.height() / l.plot.height();
    fitted_ = false;
    picture_.setRange(r.translated(dx, dy));
    update();
    emit viewChanged();
}

QPointF LandscapeView::mapToData(QPointF widgetPos) const {
    return picture_.dataToTarget(layout()).inverted().map(widgetPos);
}

QPointF LandscapeView::mapFromData(QPointF strainPhi) const {
    return picture_.dataToTarget(layout()).map(strainPhi);
}

bool LandscapeView::cellAtPosition(QPointF widgetPos, int& column, int& row) const {
    if (!map() || !layout().plot.contains(widgetPos))
        return false;
    const QPointF d = mapToData(widgetPos);
    return map()->cellAt(d.x(), d.y(), column, row);
}

QPointF LandscapeView::cellPosition(int column, int row) const {
    const LandscapeMapPtr m = map();
    return m ? mapFromData({m->strainValue(column), m->phiValue(row)}) : QPointF();
}

QString LandscapeView::readoutAt(QPointF pos) const {
    const LandscapeMapPtr m = map();
    if (!m || !layout().plot.contains(pos))
        return {};
    const QString q =
        m->spec.strain == Protocol::Polydispersity ? QStringLiteral("η") : QStringLiteral("γ");
    int j = 0, k = 0;
    if (!m->cellAt(mapToData(pos).x(), mapToData(pos).y(), j, k)) {
        const QPointF d = mapToData(pos);
        return tr("%1 = %2, φ = %3: outside the grid").arg(q, number(d.x()), number(d.y(), 5));
    }
    QString text =
        tr("%1 = %2, φ = %3").arg(q, number(m->strainValue(j), 6), number(m->phiValue(k), 6));
    const int c = m->cellClass(j, k);
    if (c == kNotComputed)
        return text + tr(" · not computed yet");
    const Family* f = m->family(c);
    if (f)
        text += tr(" · family %1 (%2) · z = %3 · N_c − N_c^iso = %4")
                    .arg(c)
                    .arg(f->excess() == 0  ? tr("isostatic")
                         : f->excess() > 0 ? tr("hyperstatic")
                                           : tr("hypostatic"))
                    .arg(number(f->z))
                    .arg(f->excess());
    else
        text += tr(" · unjammed");
    text += tr(" · Σ_%1 = %2 · p = %3")
                .arg(q, number(m->stress[m->cell(j, k)]), number(m->pressure[m->cell(j, k)]));
    // A merge marker under the cursor says what it marks.
    for (const MergePoint& g : m->analysis.merges)
        if (QLineF(mapFromData({g.strain, g.phi}), pos).length() < 7)
            text += tr(" · tip of family %1 between families %2 and %3: narrowest width %4 at "
                       "p = %5, width at p → 0: %6")
                        .arg(g.family)
                        .arg(g.familyA)
                        .arg(g.familyB)
                        .arg(number(g.lowestWidth, 3), number(g.lowestPressure, 3),
                             number(g.widthAtZeroPressure, 3));
    return text;
}

void LandscapeView::setReadout(const QString& text) {
    if (text == readout_)
        return;
    readout_ = text;
    emit readoutChanged(text);
}

void LandscapeView::paintEvent(QPaintEvent*) {
    const qreal ratio = devicePixelRatioF();
    const QSize pixels = (QSizeF(size()) * ratio).toSize();
    if (base_.size() != pixels || baseVersion_ != picture_.version() || base_.isNull()) {
        base_ = QPixmap(pixels);
        base_.setDevicePixelRatio(ratio);
        base_.fill(Qt::white);
        QPainter b(&base_);
        b.setRenderHint(QPainter::TextAntialiasing);
        picture_.paintBase(b, rect());
        baseVersion_ = picture_.version();
    }
    QPainter p(this);
    p.drawPixmap(0, 0, base_);
    picture_.paintOverlays(p, rect());
}

void LandscapeView::mousePressEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton)
        return QWidget::mousePressEvent(e);
    dragging_ = true;
    pressAt_ = lastAt_ = e->position();
}

void LandscapeView::mouseMoveEvent(QMouseEvent* e) {
    if (dragging_ && (e->buttons() & Qt::LeftButton) &&
        QLineF(pressAt_, e->position()).length() >= clickSlop) {
        panBy(e->position() - lastAt_);
        lastAt_ = e->position();
    }
    setReadout(readoutAt(e->position()));
}

void LandscapeView::mouseReleaseEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton || !dragging_)
        return QWidget::mouseReleaseEvent(e);
    dragging_ = false;
    if (QLineF(pressAt_, e->position()).length() >= clickSlop)
        return;
    int j = 0, k = 0;
    if (cellAtPosition(e->position(), j, k) && map()->cellClass(j, k) != kNotComputed)
        emit cellClicked(j, k);
}

void LandscapeView::mouseDoubleClickEvent(QMouseEvent*) {
    fitView();
}

void LandscapeView::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    if (steps != 0)
        zoomBy(std::pow(1.25, steps), e->position());
    e->accept();
}

void LandscapeView::leaveEvent(QEvent*) {
    setReadout({});
}

} // namespace jamscope
