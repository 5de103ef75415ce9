#include "generation/JammingGenerator.hpp"
#include "Error.hpp"
#include "NumberText.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "minimization/Minimizer.hpp"
#include "packing/Interaction.hpp"
#include <cmath>
#include <random>

namespace jamscope {

void JammingSpec::validate() const {
    auto bad = [](const std::string& what) { throw BadInput("generate: " + what); };
    if (n < 1)
        bad("--n must be a positive number of disks (got " + std::to_string(n) + ")");
    if (!std::isfinite(eta) || eta < 0 || eta >= 2)
        bad("--eta must be in [0, 2) so that every diameter 1 + eta delta is positive");
    if (!std::isfinite(alpha) || alpha <= 1)
        bad("--alpha must be > 1");
    if (phi.has_value() == pressure.has_value())
        bad("give exactly one of --phi and --pressure");
    if (phi && !(*phi > phi0 && *phi < 1.5))
        bad("--phi must be in (" + numberText(phi0) + ", 1.5)");
    if (pressure && !(*pressure > 0 && *pressure < 1))
        bad("--pressure must be in (0, 1)");
    if (!(dphi > 0 && dphi < 0.1) || !(phi0 > 0 && phi0 < 0.8) || !(aspect > 0))
        bad("dphi, phi0 and aspect must be positive (dphi < 0.1, phi0 < 0.8)");
    if (!(minimizer.tolerance > 0))
        bad("--tol must be positive");
}

namespace {

double pressureOf(const Packing<double>& p, Interaction<double>& interaction) {
    double virial = 0;
    for (const auto& c : interaction.contacts(p)) {
        const double x = 1 - c.r / c.sigma;
        virial += std::pow(x, p.alpha - 1) * c.r / c.sigma;
    }
    return virial / (2 * p.box.area());
}

void setPackingFraction(Packing<double>& p, double phi) {
    const double s = std::sqrt(p.packingFraction() / phi);
    p.box.Lx *= s;
    p.box.Ly *= s;
    p.positions *= s;
}

Packing<double> randomPacking(const JammingSpec& spec) {
    Packing<double> p;
    p.delta = drawDeltas<double>(spec.n, spec.seed);
    p.eta = spec.eta;
    p.alpha = spec.alpha;
    p.seed = spec.seed;
    const double area = p.diskArea() / spec.phi0;
    p.box.Lx = std::sqrt(area / spec.aspect);
    p.box.Ly = spec.aspect * p.box.Lx;
    // A second stream for positions, so the diameters do not depend on how positions are drawn.
    std::mt19937_64 rng(spec.seed ^ 0x9e3779b97f4a7c15ull);
    p.positions.resize(2 * spec.n);
    for (int i = 0; i < spec.n; ++i) {
        p.positions[2 * i] = (rng() >> 11) * (1.0 / 9007199254740992.0) * p.box.Lx;
        p.positions[2 * i + 1] = (rng() >> 11) * (1.0 / 9007199254740992.0) * p.box.Ly;
    }
    return p;
}

} // namespace

template <class Real>
JammingResult<Real> generateJammed(const JammingSpec& spec,
                                   const std::function<void(const JammingProgress&)>& progress) {
    spec.validate();
    Packing<double> p = randomPacking(spec);
    p.validate();
    Interaction<double> interaction;
    // Intermediate states need force balance well below the pressures of interest, not the
    // final tolerance.
    MinimizerSettings coarse = spec.minimizer;
    coarse.tolerance = std::max(spec.minimizer.tolerance, 1e-9 * spec.n);
    coarse.requireMinimum = false;
    JammingResult<Real> result;
    auto relax = [&](Packing<double>& q) {
        const MinimizationReport r = minimize(q, interaction, coarse);
        if (r.status == MinimizationStatus::Cancelled)
            throw Cancelled("generate: cancelled");
        return pressureOf(q, interaction);
    };
    auto report = [&](double phi, double pressure) {
        if (progress)
            progress({phi, pressure, result.compressionSteps + result.refinementSteps});
    };

    double pr = relax(p);
    // Far below jamming a step of 0.01 is safe; near the target use dphi.
    const double goal = spec.phi ? *spec.phi : 2.0;
    Packing<double> below = p;
    double pBelow = pr;
    while (spec.phi ? p.packingFraction() < goal : pr < *spec.pressure) {
        below = p;
        pBelow = pr;
        const double phi = p.packingFraction();
        const double step = (pr > 0 || phi > 0.7) ? spec.dphi : std::max(spec.dphi, 0.01);
        setPackingFraction(p, spec.phi ? std::min(phi + step, goal) : phi + step);
        pr = relax(p);
        ++result.compressionSteps;
        report(p.packingFraction(), pr);
        if (p.packingFraction() > 1.5)
            throw BadInput("generate: the target pressure was not reached below phi = 1.5");
    }
    if (spec.pressure) {
        // Refine between 'below' (p < p_t) and 'above' (p >= p_t). Trials compress from below;
        // if the bracket closes on a discontinuity of p(phi) (a rearrangement jumps over p_t),
        // they decompress from above instead, along the branch that is already jammed.
        const double target = *spec.pressure;
        Packing<double> above = p;
        double lo = below.packingFraction(), hi = p.packingFraction(), pLo = pBelow, pHi = pr;
        Packing<double> best = p;
        double pBest = pr;
        bool fromAbove = false;
        for (int it = 0; it < 120 && std::abs(pBest - target) > spec.pressureTolerance * target;
             ++it) {
            if (!fromAbove && hi - lo < 1e-10 * hi) {
                fromAbove = true;
                lo = 0.95 * lo; // room to decompress along the upper branch
                pLo = 0;
            }
            double phi = lo + (target - pLo) * (hi - lo) / (pHi - pLo);
            // Bisection whenever the secant would land near the bracket ends.
            if (!(phi > lo + 0.05 * (hi - lo) && phi < hi - 0.05 * (hi - lo)))
                phi = (lo + hi) / 2;
            Packing<double> trial = fromAbove ? above : below;
            setPackingFraction(trial, phi);
            const double pt = relax(trial);
            ++result.refinementSteps;
            if (std::abs(pt - target) < std::abs(pBest - target)) {
                best = trial;
                pBest = pt;
            }
            if (pt < target) {
                if (!fromAbove)
                    below = trial;
                lo = phi;
                pLo = pt;
            } else {
                if (fromAbove)
                    above = trial;
                hi = phi;
                pHi = pt;
            }
            report(phi, pt);
        }
        if (std::abs(pBest - target) > spec.pressureTolerance * target)
            throw BadInput("generate: could not reach pressure " + numberText(target) +
                           " within the relative tolerance (closest " + numberText(pBest) +
                           "); try another seed");
        p = best;
    }
    wrapIntoCell(p);
    result.packing = convertPacking<Real>(p);
    Interaction<Real> fine;
    result.report = minimize(result.packing, fine, spec.minimizer);
    double virial = 0;
    for (const auto& c : fine.contacts(result.packing))
        virial += std::pow(static_cast<double>(1 - c.r / c.sigma), spec.alpha - 1) *
                  static_cast<double>(c.r / c.sigma);
    result.pressure = virial / (2 * static_cast<double>(result.packing.box.area()));
    return result;
}

template JammingResult<double> generateJammed(const JammingSpec&,
                                              const std::function<void(const JammingProgress&)>&);
template JammingResult<long double>
generateJammed(const JammingSpec&, const std::function<void(const JammingProgress&)>&);

} // namespace jamscope
