#pragma once
// The text over a movie's frames: the strain and the step, and the last contact change (its
// type and strain when the run stored its events, else the step it happened in), with the
// contacts it added and removed.
#include "protocols/ContactChange.hpp"
#include "session/Frame.hpp"
#include <QSizeF>
#include <QStringList>
#include <optional>

class QPainter;

namespace jamscope::render {

/// The last contact change up to a frame.
struct LastChange {
    long frame = 0; ///< the run's frame its step reached
    int added = 0, removed = 0;
    std::optional<ContactChange> event; ///< the stored event, when the run has it
};

/// "γ = 0.0123, step 37 of 120" and, if there was a change, "last change: ...".
QStringList overlayLines(const Frame& frame, long step, long steps,
                         const std::optional<LastChange>& last);

/// The lines in a box at the top left of a picture of this size.
void paintOverlay(QPainter& painter, const QStringList& lines, QSizeF size);

} // namespace jamscope::render
