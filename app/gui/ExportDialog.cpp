#include "ExportDialog.hpp"
#include "ImageExport.hpp"
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>

namespace jamscope {

namespace {

QSpinBox* sideBox(int value, int most, QWidget* parent) {
    auto* box = new QSpinBox(parent);
    box->setRange(16, most);
    box->setValue(std::clamp(value, 16, most));
    box->setSuffix(QObject::tr(" px"));
    return box;
}

QDoubleSpinBox* realBox(double lo, double hi, double value, int decimals, QWidget* parent) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setValue(value);
    return box;
}

} // namespace

ExportDialog::ExportDialog(Kind kind, QSize size, const render::MovieSettings& movie,
                           QWidget* parent)
    : QDialog(parent) {
    const bool picture = kind == Kind::Picture;
    setWindowTitle(picture ? tr("Export picture") : tr("Movie"));
    auto* form = new QFormLayout(this);
    // A movie frame is at most 8K; a picture's raster is checked against its pixel budget.
    const int most = picture ? render::maxImageSide : 7680;
    width_ = sideBox(size.width(), most, this);
    height_ = sideBox(size.height(), picture ? render::maxImageSide : 4320, this);
    width_->setObjectName("width");
    height_->setObjectName("height");
    auto* sizes = new QComboBox(this);
    sizes->addItem(tr("Choose a size..."));
    for (const QSize s : {QSize(1280, 720), QSize(1920, 1080), QSize(3840, 2160)})
        sizes->addItem(QStringLiteral("%1 x %2").arg(s.width()).arg(s.height()), s);
    connect(sizes, &QComboBox::activated, this, [this, sizes](int i) {
        const QSize s = sizes->itemData(i).toSize();
        if (s.isValid()) {
            width_->setValue(s.width());
            height_->setValue(s.height());
        }
    });
    form->addRow(tr("Width"), width_);
    form->addRow(tr("Height"), height_);
    form->addRow(QString(), sizes);
    if (picture) {
        scale_ = realBox(0.1, 16, 1, 2, this);
        scale_->setObjectName("scale");
        scale_->setToolTip(tr("Device pixels per pixel of a PNG (its DPI is 96 x scale); SVG and "
                              "PDF are vector drawings"));
        form->addRow(tr("Scale (PNG)"), scale_);
    } else {
        fps_ = realBox(0.1, 120, movie.fps, 1, this);
        fps_->setObjectName("fps");
        fps_->setSuffix(tr(" frames/s"));
        hold_ = realBox(0, 60, movie.holdSeconds, 1, this);
        hold_->setObjectName("hold");
        hold_->setSuffix(tr(" s"));
        hold_->setToolTip(tr("Extra time on each state reached by a contact change"));
        overlay_ = new QCheckBox(tr("strain, step and last change over the frames"), this);
        overlay_->setChecked(movie.overlay);
        plots_ = new QCheckBox(tr("the plots beside the packing"), this);
        plots_->setObjectName("plots");
        plots_->setChecked(movie.plots);
        form->addRow(tr("Frame rate"), fps_);
        form->addRow(tr("Hold on changes"), hold_);
        form->addRow(tr("Overlay"), overlay_);
        form->addRow(tr("Plots"), plots_);
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

QSize ExportDialog::size() const {
    return {width_->value(), height_->value()};
}

double ExportDialog::scale() const {
    return scale_ ? scale_->value() : 1.0;
}

render::MovieSettings ExportDialog::movieSettings(render::MovieSettings base) const {
    base.size = size();
    if (fps_) {
        base.fps = fps_->value();
        base.holdSeconds = hold_->value();
        base.overlay = overlay_->isChecked();
        base.plots = plots_->isChecked();
    }
    return base;
}

} // namespace jamscope
