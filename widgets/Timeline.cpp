#include "Timeline.hpp"
#include "PlotPanelStyle.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSignalBlocker>
#include <QStyle>
#include <QStyleOptionSlider>
#include <algorithm>
#include <climits>

namespace jamscope {

namespace {

int toInt(long v) {
    return static_cast<int>(std::clamp<long>(v, 0, INT_MAX));
}

} // namespace

TimelineSlider::TimelineSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {
    setTickPosition(QSlider::NoTicks);
    setMinimumHeight(std::max(minimumSizeHint().height(), 24));
}

void TimelineSlider::addMark(long frame, ChangeType type) {
    marks_.push_back(Mark{frame, type});
    update();
}

void TimelineSlider::truncateMarks(long frameCount) {
    const auto kept = std::remove_if(marks_.begin(), marks_.end(),
                                     [&](const Mark& m) { return m.frame >= frameCount; });
    if (kept == marks_.end())
        return;
    marks_.erase(kept, marks_.end());
    update();
}

void TimelineSlider::clearMarks() {
    marks_.clear();
    update();
}

int TimelineSlider::tickPosition(long frame) const {
    QStyleOptionSlider opt;
    initStyleOption(&opt);
    const QRect groove =
        style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
    const QRect handle =
        style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
    const int span = std::max(1, groove.width() - handle.width());
    const int value = std::clamp(toInt(frame), minimum(), maximum());
    return groove.x() + handle.width() / 2 +
           QStyle::sliderPositionFromValue(minimum(), maximum(), value, span, opt.upsideDown);
}

void TimelineSlider::paintEvent(QPaintEvent* event) {
    QSlider::paintEvent(event);
    if (marks_.empty() || maximum() <= minimum())
        return;
    QPainter painter(this);
    const int h = height();
    // Points first, so that a jump in the same pixel column stays visible.
    for (ChangeType type : {ChangeType::Point, ChangeType::Jump}) {
        QPen pen(eventColor(type));
        pen.setWidth(2);
        painter.setPen(pen);
        int last = INT_MIN;
        for (const Mark& m : marks_) {
            if (m.type != type)
                continue;
            const int x = tickPosition(m.frame);
            if (x == last)
                continue;
            last = x;
            painter.drawLine(x, 0, x, h / 4);
            painter.drawLine(x, h - h / 4, x, h);
        }
    }
}

Timeline::Timeline(QWidget* parent)
    : QWidget(parent), slider_(new TimelineSlider(this)), label_(new QLabel(this)) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->addWidget(slider_, 1);
    layout->addWidget(label_);
    slider_->setRange(0, 0);
    slider_->setSingleStep(1);
    slider_->setPageStep(10);
    slider_->setEnabled(false);
    label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance("frame 0000000 / 0000000"));
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        updateLabel();
        emit scrubbed(v);
    });
    updateLabel();
}

void Timeline::setFrameCount(long count) {
    count_ = std::max(0L, count);
    {
        const QSignalBlocker block(slider_);
        slider_->setRange(0, toInt(count_ - 1));
    }
    slider_->setEnabled(count_ > 1);
    slider_->update();
    updateLabel();
}

void Timeline::setCurrent(long index) {
    {
        const QSignalBlocker block(slider_);
        slider_->setValue(toInt(index));
    }
    updateLabel();
}

long Timeline::current() const {
    return slider_->value();
}

void Timeline::addEventMarks(long frameIndex, ChangeType type) {
    slider_->addMark(frameIndex, type);
}

void Timeline::truncateEventMarks(long frameCount) {
    slider_->truncateMarks(frameCount);
}

void Timeline::clearEventMarks() {
    slider_->clearMarks();
}

QString Timeline::labelText() const {
    return label_->text();
}

void Timeline::updateLabel() {
    if (count_ <= 0)
        label_->setText(tr("no frames"));
    else
        label_->setText(tr("frame %1 / %2").arg(current()).arg(count_ - 1));
}

} // namespace jamscope
