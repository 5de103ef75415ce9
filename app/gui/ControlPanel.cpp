#include "ControlPanel.hpp"
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleValidator>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QSettings>
#include <QVBoxLayout>

namespace jamscope {

ControlPanel::ControlPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    auto* run = new QGroupBox(tr("Deformation"), this);
    auto* form = new QFormLayout(run);
    protocol_ = new QComboBox(run);
    protocol_->addItem(tr("Simple shear (gamma)"), int(Protocol::Shear));
    protocol_->addItem(tr("Polydispersity strain (eta)"), int(Protocol::Polydispersity));
    protocol_->addItem(tr("Isotropic compression (phi)"), int(Protocol::Compression));
    ensemble_ = new QComboBox(run);
    ensemble_->addItem(tr("Fixed packing fraction"), int(Ensemble::FixedPhi));
    ensemble_->addItem(tr("Fixed pressure"), int(Ensemble::FixedPressure));
    pressure_ = new QLineEdit(QStringLiteral("1e-4"), run);
    pressure_->setValidator(new QDoubleValidator(1e-12, 1.0, 12, pressure_));
    pressure_->setToolTip(tr("Target pressure p_t (units eps/<sigma>^2)"));
    step_ = new QLineEdit(QStringLiteral("1e-4"), run);
    step_->setValidator(new QDoubleValidator(1e-12, 0.1, 14, step_));
    adaptive_ = new QCheckBox(tr("Adaptive steps"), run);
    adaptive_->setToolTip(tr("Grow the step while the contact network is unchanged and linear "
                             "response predicts the positions; every event is still located"));
    precision_ = new QComboBox(run);
    precision_->addItem(tr("long double (80-bit)"), int(Precision::LongDouble));
    precision_->addItem(tr("double"), int(Precision::Double));
    protocol_->setObjectName("protocol");
    ensemble_->setObjectName("ensemble");
    pressure_->setObjectName("targetPressure");
    step_->setObjectName("step");
    adaptive_->setObjectName("adaptive");
    precision_->setObjectName("precision");
    form->addRow(tr("Protocol"), protocol_);
    form->addRow(tr("Ensemble"), ensemble_);
    form->addRow(tr("Target p"), pressure_);
    form->addRow(tr("Step"), step_);
    form->addRow(QString(), adaptive_);
    form->addRow(tr("Precision"), precision_);
    layout->addWidget(run);

    auto* view = new QGroupBox(tr("Display"), this);
    auto* vform = new QFormLayout(view);
    coloring_ = new QComboBox(view);
    coloring_->addItem(tr("Uniform"), int(DiskColoring::Uniform));
    coloring_->addItem(tr("Diameter"), int(DiskColoring::Size));
    coloring_->addItem(tr("Pressure per disk"), int(DiskColoring::Pressure));
    coloring_->addItem(tr("Contact number"), int(DiskColoring::ContactNumber));
    contacts_ = new QCheckBox(tr("Contact network (width ~ force)"), view);
    contacts_->setChecked(true);
    motion_ = new QCheckBox(tr("Motion field dr/dq"), view);
    motion_->setChecked(true);
    images_ = new QCheckBox(tr("Periodic images"), view);
    vform->addRow(tr("Colour by"), coloring_);
    vform->addRow(contacts_);
    vform->addRow(motion_);
    vform->addRow(images_);
    layout->addWidget(view);
    layout->addStretch(1);

    const auto changed = [this] {
        pressure_->setEnabled(ensemble_->currentData().toInt() == int(Ensemble::FixedPressure));
        emit settingsChanged();
    };
    connect(protocol_, &QComboBox::currentIndexChanged, this, changed);
    connect(ensemble_, &QComboBox::currentIndexChanged, this, changed);
    connect(pressure_, &QLineEdit::editingFinished, this, changed);
    connect(step_, &QLineEdit::editingFinished, this, changed);
    connect(adaptive_, &QCheckBox::toggled, this, changed);
    connect(precision_, &QComboBox::currentIndexChanged, this, changed);
    // The motion field costs a solve per state: hiding it stops the engine computing it.
    connect(motion_, &QCheckBox::toggled, this, changed);
    const auto display = [this] { emit displayChanged(); };
    connect(coloring_, &QComboBox::currentIndexChanged, this, display);
    connect(contacts_, &QCheckBox::toggled, this, display);
    connect(motion_, &QCheckBox::toggled, this, display);
    connect(images_, &QCheckBox::toggled, this, display);
    pressure_->setEnabled(false);
    const QSettings settings;
    coloring_->setCurrentIndex(settings.value("display/coloring", 0).toInt());
    contacts_->setChecked(settings.value("display/contacts", true).toBool());
    motion_->setChecked(settings.value("display/motion", true).toBool());
    images_->setChecked(settings.value("display/images", false).toBool());
}

void ControlPanel::saveDisplay() const {
    QSettings settings;
    settings.setValue("display/coloring", coloring_->currentIndex());
    settings.setValue("display/contacts", contacts_->isChecked());
    settings.setValue("display/motion", motion_->isChecked());
    settings.setValue("display/images", images_->isChecked());
}

ControlChoices ControlPanel::choices() const {
    ControlChoices c;
    c.protocol = Protocol(protocol_->currentData().toInt());
    c.ensemble = Ensemble(ensemble_->currentData().toInt());
    c.targetPressure = pressure_->text().toDouble();
    c.step = step_->text().toDouble();
    if (!(c.step > 0))
        c.step = 1e-4;
    c.adaptive = adaptive_->isChecked();
    c.motion = motion_->isChecked();
    c.precision = Precision(precision_->currentData().toInt());
    return c;
}

void ControlPanel::setSettings(const SessionSettings& s) {
    const QSignalBlocker b1(protocol_), b2(ensemble_), b3(pressure_), b4(step_), b5(adaptive_),
        b6(precision_);
    protocol_->setCurrentIndex(protocol_->findData(int(s.spec.protocol)));
    ensemble_->setCurrentIndex(ensemble_->findData(int(s.spec.ensemble)));
    if (s.spec.ensemble == Ensemble::FixedPressure)
        pressure_->setText(QString::number(s.spec.targetPressure, 'g', 6));
    pressure_->setEnabled(s.spec.ensemble == Ensemble::FixedPressure);
    step_->setText(QString::number(s.step, 'g', 6));
    adaptive_->setChecked(s.adaptive);
    precision_->setCurrentIndex(precision_->findData(int(s.precision)));
}

DiskColoring ControlPanel::coloring() const {
    return DiskColoring(coloring_->currentData().toInt());
}
bool ControlPanel::showContacts() const {
    return contacts_->isChecked();
}
bool ControlPanel::showMotion() const {
    return motion_->isChecked();
}
bool ControlPanel::showImages() const {
    return images_->isChecked();
}

} // namespace jamscope
