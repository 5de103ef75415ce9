#include "StatusPanel.hpp"
#include "ModulusName.hpp"

#include <QLabel>
#include <QStringList>
#include <QVBoxLayout>

namespace jamscope {

namespace {

QString num(double v, int digits = 8) {
    return QString::number(v, 'g', digits);
}

QString precisionName(const std::string& p) {
    if (p == "long")
        return QStringLiteral("long double");
    return QString::fromStdString(p);
}

} // namespace

StatusPanel::StatusPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 4, 6, 4);
    layout->setSpacing(2);
    for (QLabel** l : {&phi_, &pressure_, &contacts_, &modulus_, &modulusPath_, &force_,
                       &precision_, &status_, &warning_, &note_}) {
        *l = new QLabel(this);
        (*l)->setTextFormat(Qt::PlainText);
        (*l)->setTextInteractionFlags(Qt::TextSelectableByMouse);
        (*l)->setWordWrap(true); // a narrow panel wraps, never cuts
        layout->addWidget(*l);
    }
    modulusPath_->setStyleSheet(QStringLiteral("color: #505050;"));
    warning_->setStyleSheet(QStringLiteral("color: #b00000; font-weight: bold;"));
    note_->setStyleSheet(QStringLiteral("color: #505050;"));
    layout->addStretch(1);
    setFrame(nullptr);
}

void StatusPanel::setFrame(FramePtr frame) {
    frame_ = std::move(frame);
    if (!frame_) {
        phi_->setText(tr("φ = —"));
        pressure_->setText(tr("p = —"));
        contacts_->setText(tr("N_c = —"));
        modulus_->setText(QString());
        modulusPath_->setText(QString());
        force_->setText(tr("force balance = —"));
        precision_->setText(tr("precision: —"));
        status_->setText(tr("minimization: —"));
        for (QLabel* l : {modulus_, modulusPath_, warning_, note_})
            l->hide();
        return;
    }
    const Frame& f = *frame_;
    phi_->setText(QStringLiteral("φ = %1").arg(num(f.phi, 10)));
    QString p = QStringLiteral("p = %1").arg(num(f.pressure));
    if (f.ensemble == Ensemble::FixedPressure)
        p += QStringLiteral("  (p_t = %1)").arg(num(f.targetPressure));
    pressure_->setText(p);
    contacts_->setText(tr("N_c = %1 vs N_c^iso = %2: %3")
                           .arg(f.contactCount)
                           .arg(f.contactsIso)
                           .arg(QString::fromStdString(toString(f.jamming))) +
                       (f.rattlers == 1  ? tr(" (1 rattler)")
                        : f.rattlers > 1 ? tr(" (%1 rattlers)").arg(f.rattlers)
                                         : QString()));
    const ModulusName m = modulusName(f.protocol, f.ensemble);
    modulus_->setText(QStringLiteral("%1 = %2  (affine %3)")
                          .arg(m.symbol, num(f.modulus, 6), num(f.modulusAffine, 6)));
    modulusPath_->setText(m.path + QStringLiteral(": ") + m.definition);
    for (QLabel* l : {modulus_, modulusPath_}) {
        l->setToolTip(m.details);
        l->show();
    }
    force_->setText(tr("force balance Σ|f| = %1").arg(num(f.gradient, 3)));
    precision_->setText(tr("precision: %1").arg(precisionName(f.precision)));
    status_->setText(tr("minimization: %1").arg(QString::fromStdString(toString(f.status))));
    // A warning only for a real instability: the Hessian of the state (in the disk positions,
    // and the box at fixed pressure) is not positive definite. A negative modulus of a stable
    // state is a property of the path, said plainly but not as a warning.
    const bool unjammed = f.jamming == Jamming::Unjammed;
    warning_->setText(unjammed ? tr("Unjammed: no rigid backbone, the moduli are not defined")
                               : tr("Unstable: the Hessian is not positive definite (a saddle, "
                                    "not a minimum)"));
    warning_->setVisible(!f.stable);
    note_->setText(tr("%1 < 0 %2, and the state is stable (its Hessian is positive definite)")
                       .arg(m.symbol, m.path));
    note_->setToolTip(tr("%1 is concave in the strain here: a property of the path, not an "
                         "instability.")
                          .arg(energySymbol(f.ensemble)));
    note_->setVisible(f.stable && f.modulus < 0);
}

QString StatusPanel::text() const {
    QStringList lines;
    for (const QLabel* l : {phi_, pressure_, contacts_, modulus_, modulusPath_, force_, precision_,
                            status_, warning_, note_})
        if (!l->isHidden() && !l->text().isEmpty())
            lines << l->text();
    return lines.join(QStringLiteral("\n"));
}

bool StatusPanel::warningVisible() const {
    return !warning_->isHidden();
}

QString StatusPanel::warningText() const {
    return warningVisible() ? warning_->text() : QString();
}

} // namespace jamscope
