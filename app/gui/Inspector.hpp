#pragma once
// What the user clicked in the packing view, described for the frame on display: a disk
// (diameter, position, contacts, forces, pressure) or a contact (force, overlap, distance). The
// pick is kept by identity, a disk by its index and a contact by its pair and image, so that the
// description follows the frame shown (a later step, an event selected, the timeline scrubbed);
// a contact that no longer exists says so. A new session clears the pick.
#include "session/Frame.hpp"
#include <QLabel>
#include <vector>

namespace jamscope {

class Inspector : public QLabel {
    Q_OBJECT
public:
    explicit Inspector(QWidget* parent = nullptr);

    void pickDisk(int index);
    void pickContact(const FrameContact& contact);
    /// Nothing picked: the prompt.
    void clearPick();
    /// Describes the pick in this frame.
    void setFrame(FramePtr frame);
    /// The disks to ring in the view: the one picked, or both of a contact.
    std::vector<int> pickedDisks() const;

signals:
    void pickChanged();

private:
    enum class Pick { None, Disk, Contact };
    void describe();
    QString diskText(int i) const;
    QString contactText(const FrameContact& c) const;

    FramePtr frame_;
    Pick pick_ = Pick::None;
    int disk_ = -1;
    FrameContact contact_;
};

} // namespace jamscope
