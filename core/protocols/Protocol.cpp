#include "protocols/Protocol.hpp"
#include "Error.hpp"
#include <cmath>

namespace jamscope {

std::string toString(Protocol p) {
    switch (p) {
    case Protocol::Shear:
        return "shear";
    case Protocol::Polydispersity:
        return "poly";
    case Protocol::Compression:
        return "compress";
    }
    return "unknown";
}

Protocol parseProtocol(const std::string& name) {
    if (name == "shear")
        return Protocol::Shear;
    if (name == "poly" || name == "polydispersity")
        return Protocol::Polydispersity;
    if (name == "compress" || name == "compression")
        return Protocol::Compression;
    throw BadInput("protocol must be shear, poly or compress (got '" + name + "')");
}

Ensemble parseEnsemble(const std::string& name) {
    if (name == "phi")
        return Ensemble::FixedPhi;
    if (name == "pressure" || name == "p")
        return Ensemble::FixedPressure;
    throw BadInput("ensemble must be phi or pressure (got '" + name + "')");
}

std::string strainName(Protocol p) {
    switch (p) {
    case Protocol::Shear:
        return "gamma";
    case Protocol::Polydispersity:
        return "eta";
    case Protocol::Compression:
        return "phi";
    }
    return "q";
}

void ProtocolSpec::validate() const {
    if (protocol == Protocol::Compression && ensemble == Ensemble::FixedPressure)
        throw BadInput("isotropic compression changes phi and p together: use --ensemble phi");
    if (ensemble == Ensemble::FixedPressure &&
        !(std::isfinite(targetPressure) && targetPressure > 0))
        throw BadInput("fixed pressure needs a target pressure > 0 (--pressure)");
    if (!(minimizer.tolerance > 0))
        throw BadInput("the minimization tolerance must be > 0");
}

double paperTolerance(Ensemble ensemble) {
    return ensemble == Ensemble::FixedPressure ? 1e-13 : 1e-14;
}

Strain responseStrain(const ProtocolSpec& spec) {
    switch (spec.protocol) {
    case Protocol::Shear:
        return Strain::Shear;
    case Protocol::Polydispersity:
        return spec.ensemble == Ensemble::FixedPhi ? Strain::PolydispersityFixedPhi
                                                   : Strain::Polydispersity;
    case Protocol::Compression:
        return Strain::Compression;
    }
    return Strain::Shear;
}

} // namespace jamscope
