#include "landscape/LandscapeSpec.hpp"
#include "Error.hpp"
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace jamscope {

namespace {

double number(const std::string& text, const std::string& what) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
        throw BadInput(what + ": '" + text + "' is not a number");
    return v;
}

std::string shortest(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

} // namespace

Axis parseAxis(const std::string& text, const std::string& what, int maxCount) {
    const auto a = text.find(':');
    const auto b = a == std::string::npos ? a : text.find(':', a + 1);
    if (b == std::string::npos || text.find(':', b + 1) != std::string::npos)
        throw BadInput(what + " must be A:B:D (from A to B in steps D), got '" + text + "'");
    const double lo = number(text.substr(0, a), what);
    const double hi = number(text.substr(a + 1, b - a - 1), what);
    const double step = number(text.substr(b + 1), what);
    if (!(step > 0))
        throw BadInput(what + ": the step D must be > 0, got '" + text + "'");
    if (hi < lo)
        throw BadInput(what + ": the end B must not be below the start A, got '" + text + "'");
    const double intervals = std::floor((hi - lo) / step + 1e-9);
    if (!(intervals + 1 <= maxCount))
        throw BadInput(what + ": '" + text + "' has more than " + std::to_string(maxCount) +
                       " values");
    return {lo, step, static_cast<int>(intervals) + 1};
}

std::string toString(const Axis& axis) {
    return shortest(axis.start) + ":" + shortest(axis.last()) + ":" + shortest(axis.step);
}

Protocol parseLandscapeKind(const std::string& name) {
    if (name == "shear")
        return Protocol::Shear;
    if (name == "poly" || name == "polydispersity")
        return Protocol::Polydispersity;
    throw BadInput("the landscape kind must be shear or poly (got '" + name + "')");
}

void LandscapeSpec::validate() const {
    if (strain != Protocol::Shear && strain != Protocol::Polydispersity)
        throw BadInput("a landscape strains by shear or poly, not " + toString(strain));
    auto axisOk = [](const Axis& a) {
        return std::isfinite(a.start) && std::isfinite(a.step) && a.step > 0 && a.count >= 1 &&
               std::isfinite(a.last());
    };
    if (!axisOk(strainAxis))
        throw BadInput("the strain axis needs a finite start, a step > 0 and at least one value");
    if (!axisOk(phiAxis))
        throw BadInput("the phi axis needs a finite start, a step > 0 and at least one value");
    if (!(phiAxis.start > 0 && phiAxis.last() < 1.5))
        throw BadInput("the phi axis must lie in (0, 1.5)");
    if (!(std::isfinite(below) && below > 0 && below <= phiAxis.start))
        throw BadInput("--below (the phi of the strain chain) must be in (0, " +
                       shortest(phiAxis.start) + "], the start of the phi axis; got " +
                       shortest(below));
    if (!(jammedPressure > 0 && std::isfinite(jammedPressure)))
        throw BadInput("the jammed-pressure threshold must be > 0");
    if (!(tolerance > 0 && std::isfinite(tolerance)))
        throw BadInput("the minimization tolerance must be > 0");
    if (!(refine > 0 && refine <= 1e-7))
        throw BadInput("the refinement width must be in (0, 1e-7]");
    if (!(approachStep > 0 && approachStep <= 0.1))
        throw BadInput("the approach step must be in (0, 0.1]");
    if (cellCount() > maxCells)
        throw BadInput("the grid has " + std::to_string(cellCount()) + " cells, more than " +
                       std::to_string(maxCells));
}

bool LandscapeSpec::operator==(const LandscapeSpec& o) const {
    return strain == o.strain && strainAxis == o.strainAxis && phiAxis == o.phiAxis &&
           below == o.below && jammedPressure == o.jammedPressure && tolerance == o.tolerance &&
           refine == o.refine && approachStep == o.approachStep;
}

ProtocolSpec strainProtocolSpec(const LandscapeSpec& spec, const std::atomic<bool>* cancel) {
    ProtocolSpec p;
    p.protocol = spec.strain;
    p.ensemble = Ensemble::FixedPhi;
    p.minimizer.tolerance = spec.tolerance;
    p.minimizer.cancel = cancel;
    return p;
}

ProtocolSpec compressionProtocolSpec(const LandscapeSpec& spec, const std::atomic<bool>* cancel) {
    ProtocolSpec p = strainProtocolSpec(spec, cancel);
    p.protocol = Protocol::Compression;
    return p;
}

} // namespace jamscope
