#pragma once
// The exact name of the modulus a frame reports: which second derivative, of U or of the enthalpy
// H = U + p_t A, along which quasistatic path (DESIGN.md section 1). The status, the plots and the
// events table all use it, so that the modulus along the fixed-pressure path is not taken for the
// fixed-box one that `jamscope-cli measure` reports: for the gamma-pressure preset's first state
// the first is -0.000905 and the second +0.000405, and both are right.
#include "protocols/Protocol.hpp"
#include <QString>

namespace jamscope {

struct ModulusName {
    QString symbol;     ///< "G_γ", "G_η" or "B"
    QString path;       ///< "along the fixed-p path", "at fixed φ", ...
    QString definition; ///< "(1/A) d²H/dγ²", ...
    QString details;    ///< a few sentences for tooltips: what is relaxed, what is not
};

ModulusName modulusName(Protocol protocol, Ensemble ensemble);

/// "H" at fixed pressure (the enthalpy U + p_t A), else "U".
QString energySymbol(Ensemble ensemble);

} // namespace jamscope
