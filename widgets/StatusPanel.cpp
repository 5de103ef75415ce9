#include "StatusPanel.hpp"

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
    for (QLabel** l :
         {&phi_, &pressure_, &contacts_, &modulus_, &force_, &precision_, &status_, &warning_}) {
        *l = new QLabel(this);
        (*l)->setTextFormat(Qt::PlainText);
        (*l)->setTextInteractionFlags(Qt::TextSelectableByMouse);
        layout->addWidget(*l);
    }
    warning_->setWordWrap(true);
    warning_->setStyleSheet(QStringLiteral("color: #b00000; font-weight: bold;"));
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
        force_->setText(tr("force balance = —"));
        precision_->setText(tr("precision: —"));
        status_->setText(tr("minimization: —"));
        modulus_->hide();
        warning_->hide();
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
                       (f.rattlers > 0 ? tr(" (%1 rattlers)").arg(f.rattlers) : QString()));
    const bool compression = f.protocol == Protocol::Compression;
    const QString g = compression ? QStringLiteral("B") : QStringLiteral("G");
    modulus_->setText(
        QStringLiteral("%1 = %2  (affine %3)").arg(g, num(f.modulus, 6), num(f.modulusAffine, 6)));
    modulus_->show();
    force_->setText(tr("force balance Σ|f| = %1").arg(num(f.gradient, 3)));
    precision_->setText(tr("precision: %1").arg(precisionName(f.precision)));
    status_->setText(tr("minimization: %1").arg(QString::fromStdString(toString(f.status))));
    if (f.modulus < 0) {
        QString w;
        switch (f.protocol) {
        case Protocol::Shear:
            w = tr("G < 0: unstable to shear at this box shape");
            break;
        case Protocol::Polydispersity:
            w = tr("G < 0: unstable to polydispersity strain at this box shape");
            break;
        case Protocol::Compression:
            w = tr("B < 0: unstable to compression");
            break;
        }
        warning_->setText(w);
        warning_->show();
    } else {
        warning_->clear();
        warning_->hide();
    }
}

QString StatusPanel::text() const {
    QStringList lines;
    for (const QLabel* l :
         {phi_, pressure_, contacts_, modulus_, force_, precision_, status_, warning_})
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
