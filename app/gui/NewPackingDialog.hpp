#pragma once
// "New packing": a disordered jammed packing (N, eta, alpha, seed, target pressure or phi) or a
// hexagonal crystal (nx, ny, phi). The generation runs in the engine thread, with a progress
// dialog (MainWindow::startGeneration) whose Cancel stops it.
#include "EngineWorker.hpp"
#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QStackedWidget;

namespace jamscope {

class NewPackingDialog : public QDialog {
    Q_OBJECT
public:
    explicit NewPackingDialog(QWidget* parent = nullptr);
    GenerateRequest request() const;

private:
    QComboBox* kind_;
    QStackedWidget* pages_;
    QSpinBox* n_;
    QDoubleSpinBox* eta_;
    QDoubleSpinBox* alpha_;
    QSpinBox* seed_;
    QComboBox* target_;
    QDoubleSpinBox* value_;
    QSpinBox* nx_;
    QSpinBox* ny_;
    QDoubleSpinBox* crystalPhi_;
};

} // namespace jamscope
