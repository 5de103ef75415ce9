#pragma once
// The controls of a session: protocol, ensemble (with the target pressure), step size or adaptive
// stepping, where a Run stops, precision, and the display choices of the packing view. The session
// settings live in the engine thread: the panel shows them (setSettings) and emits the user's
// choices, which the engine merges into them (ControlChoices), so that nothing the panel does not
// show (the direction of Reverse) is reset by a change of a control. A number typed out of range
// is refused with a message under the controls, and the field shows the setting in force again.
#include "EngineWorker.hpp"
#include "PackingView.hpp"
#include "session/Session.hpp"
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;

namespace jamscope {

class ControlPanel : public QWidget {
    Q_OBJECT
public:
    explicit ControlPanel(QWidget* parent = nullptr);

    ControlChoices choices() const;
    /// Shows the engine's settings (emits nothing).
    void setSettings(const SessionSettings& s);
    /// The settings last shown.
    const SessionSettings& shownSettings() const { return shown_; }
    DiskColoring coloring() const;
    bool showContacts() const;
    bool showMotion() const;
    bool showImages() const;
    /// Display choices persist across sessions (QSettings).
    void saveDisplay() const;
    /// Why the last number typed was refused ("" after a valid one).
    QString inputError() const;

signals:
    void settingsChanged();
    void displayChanged();

private:
    /// The number in the field, if it is one in [lo, hi] (or the field is empty and may be):
    /// true. Otherwise the message says why, the field shows `current` again, and false.
    bool accept(QLineEdit* field, const QString& what, double lo, double hi, bool mayBeEmpty,
                double current);
    void showStopAt(double stopAt);

    SessionSettings shown_;
    QComboBox* protocol_;
    QComboBox* ensemble_;
    QLineEdit* pressure_;
    QLineEdit* step_;
    QCheckBox* adaptive_;
    QLineEdit* stopAt_;
    QComboBox* precision_;
    QLabel* error_;
    QComboBox* coloring_;
    QCheckBox* contacts_;
    QCheckBox* motion_;
    QCheckBox* images_;
};

} // namespace jamscope
