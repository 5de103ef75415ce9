#pragma once
// The state of the current frame in a few lines: phi, the pressure (and the target pressure at
// fixed pressure), the contact count against the isostatic count with the jamming state, the
// protocol's modulus named exactly (which derivative along which path, ModulusName.hpp), the force
// balance reached, the arithmetic precision and the minimization status. A warning when the state
// is unstable (its Hessian is not positive definite) or unjammed; a plain note when the modulus of
// a stable state is negative.
#include "session/Frame.hpp"
#include <QString>
#include <QWidget>

class QLabel;

namespace jamscope {

class StatusPanel : public QWidget {
    Q_OBJECT
public:
    explicit StatusPanel(QWidget* parent = nullptr);

    /// Shows this frame (a null frame clears the panel).
    void setFrame(FramePtr frame);
    FramePtr frame() const { return frame_; }

    /// Every line shown, joined by newlines (the warning included when visible).
    QString text() const;
    bool warningVisible() const;
    QString warningText() const;

private:
    FramePtr frame_;
    QLabel* phi_;
    QLabel* pressure_;
    QLabel* contacts_;
    QLabel* modulus_;
    QLabel* modulusPath_;
    QLabel* force_;
    QLabel* precision_;
    QLabel* status_;
    QLabel* warning_;
    QLabel* note_;
};

} // namespace jamscope
