#include "ControlPanel.hpp"
#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>
#include <QVBoxLayout>
#include <cmath>

namespace jamscope {

namespace {

constexpr double minStep = 1e-12, maxStep = 0.1;
constexpr double minPressure = 1e-12, maxPressure = 1;
constexpr double maxStrain = 1e6;

QString number(double v) {
    return QString::number(v, 'g', 6);
}

/// The number in the text, or NaN.
double parsed(const QString& text) {
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    return ok ? v : std::nan("");
}

} // namespace

ControlPanel::ControlPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* run = new QGroupBox(tr("Deformation"), this);
    auto* form = new QFormLayout(run);
    protocol_ = new QComboBox(run);
    protocol_->addItem(tr("Simple shear (γ)"), int(Protocol::Shear));
    protocol_->addItem(tr("Polydispersity strain (η)"), int(Protocol::Polydispersity));
    protocol_->addItem(tr("Isotropic compression (φ)"), int(Protocol::Compression));
    ensemble_ = new QComboBox(run);
    ensemble_->addItem(tr("Fixed packing fraction"), int(Ensemble::FixedPhi));
    ensemble_->addItem(tr("Fixed pressure"), int(Ensemble::FixedPressure));
    pressure_ = new QLineEdit(number(1e-4), run);
    pressure_->setToolTip(tr("Target pressure p_t (units ε/⟨σ⟩²), in [1e-12, 1]"));
    step_ = new QLineEdit(number(shown_.step), run);
    step_->setToolTip(tr("Strain step, in [1e-12, 0.1]"));
    adaptive_ = new QCheckBox(tr("adaptive"), run);
    adaptive_->setToolTip(tr("Grow the step while the contact network is unchanged and linear "
                             "response predicts the positions; every event is still located"));
    stopAt_ = new QLineEdit(run);
    stopAt_->setPlaceholderText(tr("until paused"));
    stopAt_->setToolTip(tr("Run stops at this strain when it lies ahead (a preset's end); Run "
                           "again to go on past it. Empty: Run goes on until paused."));
    precision_ = new QComboBox(run);
    precision_->addItem(tr("long double (80-bit)"), int(Precision::LongDouble));
    precision_->addItem(tr("double"), int(Precision::Double));
    // Combos as narrow as a dozen characters: the column's width is the view's.
    for (QComboBox* c : {protocol_, ensemble_, precision_}) {
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(12);
    }
    error_ = new QLabel(run);
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00000;"));
    error_->hide();
    protocol_->setObjectName("protocol");
    ensemble_->setObjectName("ensemble");
    pressure_->setObjectName("targetPressure");
    step_->setObjectName("step");
    adaptive_->setObjectName("adaptive");
    stopAt_->setObjectName("stopAt");
    precision_->setObjectName("precision");
    form->addRow(tr("Protocol"), protocol_);
    form->addRow(tr("Ensemble"), ensemble_);
    form->addRow(tr("Target p"), pressure_);
    auto* stepRow = new QHBoxLayout;
    stepRow->addWidget(step_, 1);
    stepRow->addWidget(adaptive_);
    form->addRow(tr("Step"), stepRow);
    form->addRow(tr("Run stops at"), stopAt_);
    form->addRow(tr("Precision"), precision_);
    form->addRow(error_);
    layout->addWidget(run);

    auto* view = new QGroupBox(tr("Display"), this);
    auto* vform = new QFormLayout(view);
    coloring_ = new QComboBox(view);
    coloring_->addItem(tr("Uniform"), int(DiskColoring::Uniform));
    coloring_->addItem(tr("Diameter"), int(DiskColoring::Size));
    coloring_->addItem(tr("Pressure per disk"), int(DiskColoring::Pressure));
    coloring_->addItem(tr("Contact number"), int(DiskColoring::ContactNumber));
    contacts_ = new QCheckBox(tr("contacts"), view);
    contacts_->setToolTip(tr("The contact network, each contact as wide as its force"));
    contacts_->setChecked(true);
    motion_ = new QCheckBox(tr("dr/dq"), view);
    motion_->setToolTip(
        tr("The motion field dr/dq as arrows (kept in the frames only while shown)"));
    motion_->setChecked(true);
    images_ = new QCheckBox(tr("images"), view);
    images_->setToolTip(tr("The periodic images of the disks and contacts around the cell"));
    coloring_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    coloring_->setMinimumContentsLength(12);
    vform->addRow(tr("Colour by"), coloring_);
    auto* shown = new QHBoxLayout;
    for (QCheckBox* c : {contacts_, motion_, images_})
        shown->addWidget(c);
    shown->addStretch(1);
    vform->addRow(tr("Show"), shown);
    layout->addWidget(view);
    layout->addStretch(1);

    const auto changed = [this] {
        pressure_->setEnabled(ensemble_->currentData().toInt() == int(Ensemble::FixedPressure));
        error_->clear();
        error_->hide();
        emit settingsChanged();
    };
    connect(protocol_, &QComboBox::currentIndexChanged, this, changed);
    connect(ensemble_, &QComboBox::currentIndexChanged, this, changed);
    connect(pressure_, &QLineEdit::editingFinished, this, [this, changed] {
        if (accept(pressure_, tr("The target pressure"), minPressure, maxPressure, false,
                   shown_.spec.ensemble == Ensemble::FixedPressure ? shown_.spec.targetPressure
                                                                   : 1e-4))
            changed();
    });
    connect(step_, &QLineEdit::editingFinished, this, [this, changed] {
        if (accept(step_, tr("The step"), minStep, maxStep, false, shown_.step))
            changed();
    });
    connect(stopAt_, &QLineEdit::editingFinished, this, [this, changed] {
        if (accept(stopAt_, tr("The strain where Run stops"), -maxStrain, maxStrain, true,
                   shown_.stopAt))
            changed();
    });
    connect(adaptive_, &QCheckBox::toggled, this, changed);
    connect(precision_, &QComboBox::currentIndexChanged, this, changed);
    // What the view shows goes to the engine too: its frames carry only that (the motion field,
    // the per-disk pressure).
    connect(motion_, &QCheckBox::toggled, this, changed);
    connect(coloring_, &QComboBox::currentIndexChanged, this, changed);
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

bool ControlPanel::accept(QLineEdit* field, const QString& what, double lo, double hi,
                          bool mayBeEmpty, double current) {
    const QString text = field->text().trimmed();
    const double v = parsed(text);
    if ((mayBeEmpty && text.isEmpty()) || (std::isfinite(v) && v >= lo && v <= hi))
        return true;
    const QString kept = std::isfinite(current) ? number(current) : tr("none");
    error_->setText(tr("%1 must be a number in [%2, %3]%4, not '%5': it stays %6.")
                        .arg(what, number(lo), number(hi), mayBeEmpty ? tr(" or empty") : QString(),
                             text, kept));
    error_->show();
    const QSignalBlocker block(field);
    field->setText(std::isfinite(current) ? number(current) : QString());
    return false;
}

QString ControlPanel::inputError() const {
    return error_->isHidden() ? QString() : error_->text();
}

void ControlPanel::saveDisplay() const {
    QSettings settings;
    settings.setValue("display/coloring", coloring_->currentIndex());
    settings.setValue("display/contacts", contacts_->isChecked());
    settings.setValue("display/motion", motion_->isChecked());
    settings.setValue("display/images", images_->isChecked());
}

ControlChoices ControlPanel::choices() const {
    // The fields hold valid numbers (accept() puts the setting back otherwise); what cannot be
    // read falls back to the setting shown.
    ControlChoices c;
    c.protocol = Protocol(protocol_->currentData().toInt());
    c.ensemble = Ensemble(ensemble_->currentData().toInt());
    const double p = parsed(pressure_->text());
    c.targetPressure = p > 0 ? p : 1e-4;
    const double step = parsed(step_->text());
    c.step = step > 0 ? step : shown_.step;
    c.adaptive = adaptive_->isChecked();
    c.stopAt = stopAt_->text().trimmed().isEmpty() ? std::nan("") : parsed(stopAt_->text());
    c.motion = motion_->isChecked();
    c.diskPressure = coloring() == DiskColoring::Pressure;
    c.precision = Precision(precision_->currentData().toInt());
    return c;
}

void ControlPanel::showStopAt(double stopAt) {
    stopAt_->setText(std::isfinite(stopAt) ? QString::number(stopAt, 'g', 10) : QString());
}

void ControlPanel::setSettings(const SessionSettings& s) {
    shown_ = s;
    const QSignalBlocker b1(protocol_), b2(ensemble_), b3(pressure_), b4(step_), b5(adaptive_),
        b6(precision_), b7(stopAt_);
    protocol_->setCurrentIndex(protocol_->findData(int(s.spec.protocol)));
    ensemble_->setCurrentIndex(ensemble_->findData(int(s.spec.ensemble)));
    if (s.spec.ensemble == Ensemble::FixedPressure)
        pressure_->setText(number(s.spec.targetPressure));
    pressure_->setEnabled(s.spec.ensemble == Ensemble::FixedPressure);
    step_->setText(number(s.step));
    adaptive_->setChecked(s.adaptive);
    showStopAt(s.stopAt);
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
