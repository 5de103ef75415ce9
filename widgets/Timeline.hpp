#pragma once
// The session's timeline: a slider over the frames and a label, with a tick along the slider for
// every frame that reported a contact change (point: blue, jump: red, a jump drawn over a point).
// Moving the slider by hand (mouse, keyboard) emits scrubbed(); setting it from code does not.
#include "protocols/ContactChange.hpp"
#include <QSlider>
#include <QWidget>
#include <vector>

class QLabel;

namespace jamscope {

/// The slider of the timeline: a QSlider that paints the event ticks over its groove.
class TimelineSlider : public QSlider {
    Q_OBJECT
public:
    struct Mark {
        long frame = 0;
        ChangeType type = ChangeType::Point;
    };
    explicit TimelineSlider(QWidget* parent = nullptr);
    void addMark(long frame, ChangeType type);
    void clearMarks();
    /// Drops the marks of frames at or beyond frameCount.
    void truncateMarks(long frameCount);
    const std::vector<Mark>& marks() const { return marks_; }
    /// The x coordinate at which the tick of this frame is drawn.
    int tickPosition(long frame) const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<Mark> marks_;
};

class Timeline : public QWidget {
    Q_OBJECT
public:
    explicit Timeline(QWidget* parent = nullptr);

    /// The number of frames (the slider spans 0 .. count - 1). Does not emit scrubbed().
    void setFrameCount(long count);
    /// Moves the slider to this frame (clamped). Does not emit scrubbed().
    void setCurrent(long index);
    /// A tick for a change reported in this frame.
    void addEventMarks(long frameIndex, ChangeType type);
    void clearEventMarks();
    /// Drops the event marks of frames at or beyond frameCount (the history was cut there).
    void truncateEventMarks(long frameCount);

    long frameCount() const { return count_; }
    long current() const;
    int eventMarkCount() const { return static_cast<int>(slider_->marks().size()); }
    TimelineSlider* slider() const { return slider_; }
    QString labelText() const;

signals:
    /// The user moved the slider to this frame.
    void scrubbed(long index);

private:
    void updateLabel();

    TimelineSlider* slider_;
    QLabel* label_;
    long count_ = 0;
};

} // namespace jamscope
