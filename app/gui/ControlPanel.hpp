#pragma once
// The controls of a session: protocol, ensemble (with the target pressure), step size or adaptive
// stepping, precision, and the display choices of the packing view. The session settings live in
// the engine thread: the panel shows them (setSettings) and emits the user's choices, which the
// engine merges into them (ControlChoices), so that nothing the panel does not show (the
// direction of Reverse) is reset by a change of a control.
#include "EngineWorker.hpp"
#include "PackingView.hpp"
#include "session/Session.hpp"
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace jamscope {

class ControlPanel : public QWidget {
    Q_OBJECT
public:
    explicit ControlPanel(QWidget* parent = nullptr);

    ControlChoices choices() const;
    /// Shows the engine's settings (emits nothing).
    void setSettings(const SessionSettings& s);
    DiskColoring coloring() const;
    bool showContacts() const;
    bool showMotion() const;
    bool showImages() const;
    /// Display choices persist across sessions (QSettings).
    void saveDisplay() const;

signals:
    void settingsChanged();
    void displayChanged();

private:
    QComboBox* protocol_;
    QComboBox* ensemble_;
    QLineEdit* pressure_;
    QLineEdit* step_;
    QCheckBox* adaptive_;
    QComboBox* precision_;
    QComboBox* coloring_;
    QCheckBox* contacts_;
    QCheckBox* motion_;
    QCheckBox* images_;
};

} // namespace jamscope
