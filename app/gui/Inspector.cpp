#include "Inspector.hpp"
#include <QStringList>
#include <cmath>

namespace jamscope {

namespace {

bool samePair(const FrameContact& a, const FrameContact& b) {
    return a.i == b.i && a.j == b.j && a.n1 == b.n1 && a.n2 == b.n2;
}

} // namespace

Inspector::Inspector(QWidget* parent) : QLabel(parent) {
    setObjectName("inspector");
    setWordWrap(true);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    describe();
}

void Inspector::pickDisk(int index) {
    pick_ = Pick::Disk;
    disk_ = index;
    describe();
    emit pickChanged();
}

void Inspector::pickContact(const FrameContact& contact) {
    pick_ = Pick::Contact;
    contact_ = contact;
    describe();
    emit pickChanged();
}

void Inspector::clearPick() {
    pick_ = Pick::None;
    describe();
    emit pickChanged();
}

void Inspector::setFrame(FramePtr frame) {
    frame_ = std::move(frame);
    describe();
}

std::vector<int> Inspector::pickedDisks() const {
    switch (pick_) {
    case Pick::Disk:
        return {disk_};
    case Pick::Contact:
        return {contact_.i, contact_.j};
    case Pick::None:
        break;
    }
    return {};
}

void Inspector::describe() {
    if (pick_ == Pick::None || !frame_) {
        setText(tr("Click a disk or a contact to inspect it."));
        return;
    }
    if (pick_ == Pick::Disk) {
        setText(disk_ >= 0 && disk_ < frame_->size()
                    ? diskText(disk_)
                    : tr("Disk %1 is not in this packing.").arg(disk_));
        return;
    }
    for (const FrameContact& c : frame_->contacts)
        if (samePair(c, contact_)) {
            setText(contactText(c));
            return;
        }
    setText(tr("<b>Contact %1-%2</b> (image %3, %4)<br>not in contact in frame %5")
                .arg(contact_.i)
                .arg(contact_.j)
                .arg(contact_.n1)
                .arg(contact_.n2)
                .arg(frame_->index));
}

QString Inspector::diskText(int i) const {
    const Frame& f = *frame_;
    QStringList touching;
    double forces = 0;
    for (const auto& c : f.contacts)
        if (c.i == i || c.j == i) {
            touching << QString::number(c.i == i ? c.j : c.i);
            forces += c.force;
        }
    return tr("<b>Disk %1</b>%2 in frame %3<br>diameter %4 (delta %5)<br>position (%6, %7)<br>"
              "%8 contacts: %9<br>sum of contact forces %10<br>pressure %11")
        .arg(i)
        .arg(f.rattler[i] ? tr(" (rattler)") : QString())
        .arg(f.index)
        .arg(f.diameter[i], 0, 'g', 8)
        .arg(f.delta[i], 0, 'g', 6)
        .arg(f.x[i], 0, 'g', 8)
        .arg(f.y[i], 0, 'g', 8)
        .arg(f.contactNumber[i])
        .arg(touching.join(", "))
        .arg(forces, 0, 'g', 6)
        .arg(diskPressureOf(f, i), 0, 'g', 6);
}

QString Inspector::contactText(const FrameContact& c) const {
    return tr("<b>Contact %1-%2</b> (image %3, %4)%5 in frame %6<br>force %7<br>overlap "
              "1 - r/sigma = %8<br>distance %9")
        .arg(c.i)
        .arg(c.j)
        .arg(c.n1)
        .arg(c.n2)
        .arg(c.backbone ? QString() : tr(" (rattler)"))
        .arg(frame_->index)
        .arg(c.force, 0, 'g', 8)
        .arg(c.overlap, 0, 'g', 8)
        .arg(std::hypot(c.dx, c.dy), 0, 'g', 10);
}

} // namespace jamscope
