#pragma once
// "Landscape around this packing": what to compute (core/landscape/LandscapeSpec.hpp) around the
// packing shown: the kind (phi-gamma under simple shear, phi-eta under polydispersity strain), the
// strain range and step, the phi range and step, phi of the strain chain below jamming, the
// threads and the precision. The defaults follow the paper (Sec. III C): the chain at phi = 0.79
// for shear and 0.81 for polydispersity strain, shear steps of 1e-4 in gamma and phi, eta steps of
// 5e-5 with phi steps of 1e-5, starting at the packing's own gamma or eta. OK checks the values as
// `jamscope-cli landscape` does and says what is wrong without closing.
#include "landscape/LandscapeSpec.hpp"
#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace jamscope {

struct LandscapeRequest {
    LandscapeSpec spec;
    int threads = 1;
    Precision precision = Precision::Double;
};

class LandscapeDialog : public QDialog {
    Q_OBJECT
public:
    /// The defaults around a packing at this gamma and eta.
    LandscapeDialog(double gamma, double eta, QWidget* parent = nullptr);

    /// The request as entered; BadInput naming the field for anything out of range.
    LandscapeRequest request() const;
    /// Sets the kind and its defaults.
    void setKind(Protocol strain);
    /// The field of this name ("strainFrom", "strainTo", "strainStep", "phiFrom", "phiTo",
    /// "phiStep", "below").
    QLineEdit* field(const QString& name) const;

    void accept() override;

private:
    void updateCount();

    double gamma_, eta_;
    QComboBox* kind_;
    QLineEdit *strainFrom_, *strainTo_, *strainStep_, *phiFrom_, *phiTo_, *phiStep_, *below_;
    QSpinBox* threads_;
    QComboBox* precision_;
    QLabel* count_;
};

} // namespace jamscope
