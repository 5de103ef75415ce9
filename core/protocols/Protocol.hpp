#pragma once
// The paper's five quasistatic deformations (Sec. II A-E): simple shear and polydispersity strain,
// each at fixed packing fraction or at fixed pressure, and isotropic compression. One step is an
// affine map followed by minimization of U (fixed phi) or of H = U + p_t A (fixed pressure).
//
// The strain coordinate q of each: gamma for shear, eta for polydispersity, phi for compression.
//   shear, fixed phi          Strain::Shear, box fixed
//   shear, fixed p            Strain::Shear, then the box area relaxes
//   polydispersity, fixed phi Strain::PolydispersityFixedPhi (box rescaled to keep phi)
//   polydispersity, fixed p   Strain::Polydispersity, then the box area relaxes
//   compression               box and positions scaled together, q = phi (fixed phi only)
#include "minimization/Minimization.hpp"
#include "packing/Strain.hpp"
#include <string>

namespace jamscope {

enum class Protocol { Shear, Polydispersity, Compression };
std::string toString(Protocol p);
/// "shear", "poly" (or "polydispersity"), "compress" (or "compression"); BadInput otherwise.
Protocol parseProtocol(const std::string& name);
/// "phi" or "pressure"; BadInput otherwise.
Ensemble parseEnsemble(const std::string& name);

struct ProtocolSpec {
    Protocol protocol = Protocol::Shear;
    Ensemble ensemble = Ensemble::FixedPhi;
    double targetPressure = 0;   ///< p_t, fixed pressure only
    MinimizerSettings minimizer; ///< tolerance, limits, cancel flag (ensemble fields are set here)
    void validate() const;
};

/// The paper's force-balance tolerance for an ensemble (Sec. II A-D): sum_i |f_i| < 1e-14 at fixed
/// phi, and sum over the particle and box coordinates of |grad H| < 1e-13 at fixed pressure. The
/// default of every run of a protocol (the app's sessions and presets, `jamscope-cli strain`).
double paperTolerance(Ensemble ensemble);

/// The strain coordinate whose derivatives the linear response takes for this protocol.
Strain responseStrain(const ProtocolSpec& spec);
/// The name of the protocol's strain variable: "gamma", "eta" or "phi".
std::string strainName(Protocol p);

} // namespace jamscope
