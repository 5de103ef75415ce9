#include "NewPackingDialog.hpp"
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace jamscope {

NewPackingDialog::NewPackingDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("New packing"));
    auto* layout = new QVBoxLayout(this);
    kind_ = new QComboBox(this);
    kind_->addItems({tr("Disordered (compressed from phi = 0.1)"), tr("Hexagonal crystal")});
    layout->addWidget(kind_);
    pages_ = new QStackedWidget(this);

    auto* disordered = new QWidget(pages_);
    auto* f = new QFormLayout(disordered);
    n_ = new QSpinBox(disordered);
    n_->setRange(2, 100000);
    n_->setValue(64);
    eta_ = new QDoubleSpinBox(disordered);
    eta_->setRange(0, 1.99);
    eta_->setDecimals(3);
    eta_->setValue(0.2);
    alpha_ = new QDoubleSpinBox(disordered);
    alpha_->setRange(1.01, 10);
    alpha_->setValue(2);
    seed_ = new QSpinBox(disordered);
    seed_->setRange(0, 1 << 30);
    seed_->setValue(1);
    target_ = new QComboBox(disordered);
    target_->addItems({tr("Pressure"), tr("Packing fraction")});
    value_ = new QDoubleSpinBox(disordered);
    value_->setDecimals(8);
    value_->setRange(1e-8, 1.5);
    value_->setValue(1e-4);
    connect(target_, &QComboBox::currentIndexChanged, this,
            [this](int i) { value_->setValue(i == 0 ? 1e-4 : 0.86); });
    f->addRow(tr("Disks N"), n_);
    f->addRow(tr("Polydispersity eta"), eta_);
    f->addRow(tr("Exponent alpha"), alpha_);
    f->addRow(tr("Seed"), seed_);
    f->addRow(tr("Target"), target_);
    f->addRow(tr("Value"), value_);
    pages_->addWidget(disordered);

    auto* crystal = new QWidget(pages_);
    auto* g = new QFormLayout(crystal);
    nx_ = new QSpinBox(crystal);
    nx_->setRange(1, 1000);
    nx_->setValue(4);
    ny_ = new QSpinBox(crystal);
    ny_->setRange(2, 1000);
    ny_->setSingleStep(2);
    ny_->setValue(4);
    crystalPhi_ = new QDoubleSpinBox(crystal);
    crystalPhi_->setDecimals(6);
    crystalPhi_->setRange(0.1, 2.4);
    crystalPhi_->setValue(0.92);
    g->addRow(tr("Columns nx"), nx_);
    g->addRow(tr("Rows ny (even)"), ny_);
    g->addRow(tr("Packing fraction"), crystalPhi_);
    pages_->addWidget(crystal);
    layout->addWidget(pages_);
    connect(kind_, &QComboBox::currentIndexChanged, pages_, &QStackedWidget::setCurrentIndex);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

GenerateRequest NewPackingDialog::request() const {
    GenerateRequest r;
    r.crystal = kind_->currentIndex() == 1;
    r.jamming.n = n_->value();
    r.jamming.eta = eta_->value();
    r.jamming.alpha = alpha_->value();
    r.jamming.seed = static_cast<std::uint64_t>(seed_->value());
    if (target_->currentIndex() == 0)
        r.jamming.pressure = value_->value();
    else
        r.jamming.phi = value_->value();
    r.lattice.nx = nx_->value();
    r.lattice.ny = ny_->value() + ny_->value() % 2;
    r.lattice.phi = crystalPhi_->value();
    r.lattice.alpha = alpha_->value();
    r.lattice.seed = r.jamming.seed;
    return r;
}

} // namespace jamscope
