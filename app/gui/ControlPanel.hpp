#pragma once
// The controls of a session: protocol, ensemble (with the target pressure), step size or adaptive
// stepping, precision, and the display choices of the packing view. Emits the settings as a whole;
// the window forwards them to the engine.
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

    SessionSettings settings() const;
    Precision precision() const;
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
