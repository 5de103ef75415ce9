#include "LandscapeDialog.hpp"
#include "Error.hpp"
#include "landscape/ParallelFor.hpp"
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace jamscope {

namespace {

QString text(double v) {
    return QString::number(v, 'g', 10);
}

/// The number in a field; BadInput naming it.
double value(const QLineEdit* field, const QString& name) {
    bool ok = false;
    const double v = field->text().trimmed().toDouble(&ok);
    if (!ok)
        throw BadInput(
            (QObject::tr("%1: '%2' is not a number").arg(name, field->text())).toStdString());
    return v;
}

Axis axisOf(const QLineEdit* from, const QLineEdit* to, const QLineEdit* step,
            const QString& name) {
    const QString range = QStringLiteral("%1:%2:%3")
                              .arg(text(value(from, name + QObject::tr(" from"))))
                              .arg(text(value(to, name + QObject::tr(" to"))))
                              .arg(text(value(step, name + QObject::tr(" step"))));
    return parseAxis(range.toStdString(), name.toStdString());
}

} // namespace

LandscapeDialog::LandscapeDialog(double gamma, double eta, QWidget* parent)
    : QDialog(parent), gamma_(gamma), eta_(eta) {
    setWindowTitle(tr("Landscape around this packing"));
    setObjectName("landscapeDialog");
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(
        tr("The packing is brought to φ = <i>below</i> (below jamming), strained there through "
           "the strain range, and each of these states is compressed through the φ range (paper "
           "Sec. III C). Every (strain, φ) pair is a cell."),
        this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto* form = new QFormLayout;
    kind_ = new QComboBox(this);
    kind_->setObjectName("kind");
    kind_->addItem(tr("φ–γ: simple shear"), int(Protocol::Shear));
    kind_->addItem(tr("φ–η: polydispersity strain"), int(Protocol::Polydispersity));
    form->addRow(tr("Kind"), kind_);
    auto edit = [&](const QString& name) {
        auto* e = new QLineEdit(this);
        e->setObjectName(name);
        connect(e, &QLineEdit::textChanged, this, &LandscapeDialog::updateCount);
        return e;
    };
    auto row = [&](QLineEdit* a, QLineEdit* b, QLineEdit* c) {
        auto* w = new QWidget(this);
        auto* h = new QHBoxLayout(w);
        h->setContentsMargins(0, 0, 0, 0);
        h->addWidget(a);
        h->addWidget(new QLabel(tr("to"), w));
        h->addWidget(b);
        h->addWidget(new QLabel(tr("step"), w));
        h->addWidget(c);
        return w;
    };
    strainFrom_ = edit("strainFrom");
    strainTo_ = edit("strainTo");
    strainStep_ = edit("strainStep");
    phiFrom_ = edit("phiFrom");
    phiTo_ = edit("phiTo");
    phiStep_ = edit("phiStep");
    below_ = edit("below");
    form->addRow(tr("Strain from"), row(strainFrom_, strainTo_, strainStep_));
    form->addRow(tr("φ from"), row(phiFrom_, phiTo_, phiStep_));
    form->addRow(tr("Strain chain at φ ="), below_);
    threads_ = new QSpinBox(this);
    threads_->setObjectName("threads");
    threads_->setRange(1, 1024);
    threads_->setValue(hardwareThreads());
    form->addRow(tr("Threads"), threads_);
    precision_ = new QComboBox(this);
    precision_->addItem(tr("double (as the presets)"), int(Precision::Double));
    precision_->addItem(tr("long double"), int(Precision::LongDouble));
    form->addRow(tr("Precision"), precision_);
    layout->addLayout(form);
    count_ = new QLabel(this);
    count_->setObjectName("cellCount");
    layout->addWidget(count_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Compute"));
    connect(buttons, &QDialogButtonBox::accepted, this, &LandscapeDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    connect(kind_, &QComboBox::currentIndexChanged, this,
            [this] { setKind(Protocol(kind_->currentData().toInt())); });
    setKind(Protocol::Shear);
}

QLineEdit* LandscapeDialog::field(const QString& name) const {
    return findChild<QLineEdit*>(name);
}

void LandscapeDialog::setKind(Protocol strain) {
    kind_->blockSignals(true);
    kind_->setCurrentIndex(kind_->findData(int(strain)));
    kind_->blockSignals(false);
    // The paper's figures GammaPhiLandscape and EtaPhiLandscape.
    const bool shear = strain == Protocol::Shear;
    const double start = shear ? gamma_ : eta_;
    const double below = shear ? 0.79 : 0.81;
    strainFrom_->setText(text(start));
    strainTo_->setText(text(start + (shear ? 0.06 : 0.02)));
    strainStep_->setText(shear ? "1e-4" : "5e-5");
    phiFrom_->setText(text(below));
    phiTo_->setText(text(shear ? 0.83 : 0.826));
    phiStep_->setText(shear ? "1e-4" : "1e-5");
    below_->setText(text(below));
    updateCount();
}

LandscapeRequest LandscapeDialog::request() const {
    LandscapeRequest r;
    r.spec.strain = Protocol(kind_->currentData().toInt());
    r.spec.strainAxis = axisOf(strainFrom_, strainTo_, strainStep_, tr("strain"));
    r.spec.phiAxis = axisOf(phiFrom_, phiTo_, phiStep_, tr("φ"));
    r.spec.below = value(below_, tr("strain chain φ"));
    r.spec.validate();
    r.threads = threads_->value();
    r.precision = Precision(precision_->currentData().toInt());
    return r;
}

void LandscapeDialog::updateCount() {
    try {
        const LandscapeRequest r = request();
        count_->setText(tr("%1 × %2 = %3 cells")
                            .arg(r.spec.strainAxis.count)
                            .arg(r.spec.phiAxis.count)
                            .arg(QLocale().toString(qlonglong(r.spec.cellCount()))));
    } catch (const std::exception& e) {
        count_->setText(QString::fromStdString(e.what()));
    }
}

void LandscapeDialog::accept() {
    try {
        request();
    } catch (const std::exception& e) {
        QMessageBox::warning(this, windowTitle(), QString::fromStdString(e.what()));
        return;
    }
    QDialog::accept();
}

} // namespace jamscope
