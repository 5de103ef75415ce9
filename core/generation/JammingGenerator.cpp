#include "generation/JammingGenerator.hpp"
#include "Error.hpp"
#include "NumberText.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "minimization/Minimizer.hpp"
#include "packing/ContactNetwork.hpp"
#include "packing/Interaction.hpp"
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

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
    if (!(pressureTolerance > 0 && pressureTolerance < 1))
        bad("the relative pressure tolerance must be in (0, 1)");
}

namespace {

template <class Real>
double pressureOf(const Packing<Real>& p, Interaction<Real>& interaction) {
    return static_cast<double>(virialPressure(interaction.contacts(p), p.alpha, p.box.area()));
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

/// The force balance sum_i |f_i| to which the compression's states are relaxed.
double intermediateTolerance(const JammingSpec& spec) {
    double tol = 1e-9 * spec.n;
    // p = (1/2A) sum_c f_c r_c: near jamming the contact forces are of order p_t, so the residual
    // forces must be far below p_t per disk for p to mean anything.
    if (spec.pressure)
        tol = std::min(tol, 1e-4 * *spec.pressure * spec.n);
    return std::max(tol, spec.minimizer.tolerance);
}

/// The tolerance of the enthalpy relaxation in double that ends a pressure target: near the
/// rounding floor, so that the final polish in Real has only Newton steps left. Near jamming the
/// softest modes have stiffness of order p_t, so residual forces of 1e-4 p_t would still move
/// the disks by 1e-4 and can unjam the packing.
double targetTolerance(const JammingSpec& spec, const Packing<double>& p) {
    const double tol = std::min(intermediateTolerance(spec), 100 * forceBalanceFloor(p));
    return std::max(tol, spec.minimizer.tolerance);
}

/// The compression in double: relaxations at fixed packing fraction and their progress reports.
class Compression {
public:
    Compression(const JammingSpec& spec,
                const std::function<void(const JammingProgress&)>& progress)
        : spec_(spec), progress_(progress) {}

    /// Relaxes q at its packing fraction to the intermediate tolerance; returns its pressure.
    double relax(Packing<double>& q) {
        return relaxIn(q, Ensemble::FixedPhi, intermediateTolerance(spec_), false, interaction_);
    }
    /// Relaxes the enthalpy H = U + p_t A of q with the box free (the stopping measure includes
    /// |dH/dLx| = |p - p_t| 2A/Lx); returns its pressure.
    double relaxAtTarget(Packing<double>& q) {
        Interaction<double> freeBox;
        return relaxIn(q, Ensemble::FixedPressure, targetTolerance(spec_, q), true, freeBox);
    }
    void report(double phi, double pressure) const {
        if (progress_)
            progress_({phi, pressure, compressionSteps + refinementSteps});
    }

    int compressionSteps = 0, refinementSteps = 0;

private:
    double relaxIn(Packing<double>& q, Ensemble ensemble, double tolerance, bool minimum,
                   Interaction<double>& interaction) {
        MinimizerSettings s = spec_.minimizer;
        s.tolerance = tolerance;
        s.requireMinimum = minimum;
        s.ensemble = ensemble;
        s.targetPressure = spec_.pressure.value_or(0);
        const MinimizationReport r = minimize(q, interaction, s);
        if (r.status == MinimizationStatus::Cancelled)
            throw Cancelled("generate: cancelled");
        return pressureOf(q, interaction);
    }

    const JammingSpec& spec_;
    const std::function<void(const JammingProgress&)>& progress_;
    Interaction<double> interaction_;
};

/// A relaxed state and its pressure.
struct Relaxed {
    Packing<double> packing;
    double pressure = 0;
};

/// Compresses from `state` in steps until the target phi, or until p >= p_t; returns the last
/// state and sets `below` to the one before it.
Relaxed compress(const JammingSpec& spec, Compression& c, Relaxed state, Relaxed& below) {
    // Far below jamming a step of 0.01 is safe; near the target use dphi.
    const double goal = spec.phi ? *spec.phi : 2.0;
    below = state;
    while (spec.phi ? state.packing.packingFraction() < goal : state.pressure < *spec.pressure) {
        below = state;
        const double phi = state.packing.packingFraction();
        const double step =
            (state.pressure > 0 || phi > 0.7) ? spec.dphi : std::max(spec.dphi, 0.01);
        setPackingFraction(state.packing, spec.phi ? std::min(phi + step, goal) : phi + step);
        state.pressure = c.relax(state.packing);
        ++c.compressionSteps;
        c.report(state.packing.packingFraction(), state.pressure);
        if (state.packing.packingFraction() > 1.5)
            throw BadInput("generate: the target pressure was not reached below phi = 1.5");
    }
    return state;
}

/// How far p is from the target, on a relative scale that puts an unjammed state (p = 0) last.
double miss(double p, double target) {
    return p > 0 ? std::abs(std::log(p / target)) : std::numeric_limits<double>::infinity();
}

/// Refines the bracket between `below` (p < p_t) and `above` (p >= p_t) by compressing trials
/// from below (regula falsi, bisection as safeguard) and returns the trial closest to p_t. Stops
/// within the relative tolerance, when the bracket reaches the resolution of double, or after 50
/// trials: p(phi) need not be continuous (a rearrangement can jump over p_t), which the final
/// enthalpy relaxation absorbs.
Relaxed refine(const JammingSpec& spec, Compression& c, Relaxed below, Relaxed above) {
    const double target = *spec.pressure;
    double lo = below.packing.packingFraction(), hi = above.packing.packingFraction();
    double pLo = below.pressure, pHi = above.pressure;
    Relaxed best = above;
    for (int it = 0; it < 50 && std::abs(best.pressure - target) > spec.pressureTolerance * target;
         ++it) {
        if (hi - lo <= 8 * std::numeric_limits<double>::epsilon() * hi)
            break;
        double phi = lo + (target - pLo) * (hi - lo) / (pHi - pLo);
        // Bisection whenever the secant would land near the bracket ends.
        if (!(phi > lo + 0.05 * (hi - lo) && phi < hi - 0.05 * (hi - lo)))
            phi = (lo + hi) / 2;
        Relaxed trial = below;
        setPackingFraction(trial.packing, phi);
        trial.pressure = c.relax(trial.packing);
        ++c.refinementSteps;
        if (miss(trial.pressure, target) < miss(best.pressure, target))
            best = trial;
        if (trial.pressure < target) {
            below = trial;
            lo = phi;
            pLo = trial.pressure;
        } else {
            hi = phi;
            pHi = trial.pressure;
        }
        c.report(phi, trial.pressure);
    }
    return best;
}

template <class Real>
bool onTarget(const JammingSpec& spec, const JammingResult<Real>& r, Interaction<Real>& in) {
    if (!spec.pressure)
        return true;
    const ContactNetwork<Real> network(r.packing.size(), in.contacts(r.packing));
    return network.jamming() != Jamming::Unjammed &&
           std::abs(r.pressure - *spec.pressure) <= spec.pressureTolerance * *spec.pressure;
}

/// Where rounding floors sum_i |f_i| in this state: positions known to eps L move each contact
/// force by k_c eps L, with k_c = d2U/dr2 the contact's stiffness. For alpha >= 2, k_c <= 1 in
/// these units and the floor is DESIGN.md's N L eps / 2 (forceBalanceFloor); for alpha < 2,
/// k_c = (alpha - 1) x^(alpha - 2) / sigma^2 diverges as the overlap x -> 0, and the weakest
/// contacts raise the floor by orders of magnitude (to about 1e-13 at alpha = 1.5, N = 64 in long
/// double, where the Newton polish ends at 2e-13).
template <class Real>
double roundingFloor(const Packing<Real>& p, Interaction<Real>& interaction) {
    if (p.alpha >= 2)
        return forceBalanceFloor(p);
    const PowerLawRepulsion<Real> v(p.alpha);
    double stiffness = 0;
    for (const auto& c : interaction.contacts(p))
        stiffness += std::max(1.0, static_cast<double>(v.evaluate(c.r, c.sigma).urr));
    const double unit = static_cast<double>(std::numeric_limits<Real>::epsilon()) *
                        std::sqrt(static_cast<double>(p.box.area()));
    return std::max(forceBalanceFloor(p), unit * stiffness);
}

/// A minimization of r.packing to `tolerance`, or to the rounding floor where that is higher
/// (below it the minimizer would only run into its iteration limit: then the status says
/// precision-floor).
template <class Real>
MinimizationReport minimizeToFloor(JammingResult<Real>& r, MinimizerSettings s, double floor) {
    const double wanted = s.tolerance;
    s.tolerance = std::max(wanted, floor);
    Interaction<Real> interaction;
    MinimizationReport report = minimize(r.packing, interaction, s);
    report.floorEstimate = std::max(report.floorEstimate, floor);
    if (report.converged() && report.forceBalance >= wanted)
        report.status = MinimizationStatus::PrecisionFloor;
    return report;
}

/// The final minimization in Real. For a pressure target the enthalpy at p_t first, with the box
/// free (its stopping measure includes |dH/dLx| = |p - p_t| 2A/Lx: below 2e-4 p_t Ly it keeps
/// |p - p_t| < 1e-4 p_t); then, as for a phi target, U at fixed box to the tolerance on
/// sum_i |f_i|, the measure the packing is reported with. Sets the report (of the last
/// minimization), the pressure and targetReached.
template <class Real>
void polish(const JammingSpec& spec, JammingResult<Real>& r) {
    Interaction<Real> interaction;
    const double floor = roundingFloor(r.packing, interaction);
    if (spec.pressure) {
        MinimizerSettings s = spec.minimizer;
        s.ensemble = Ensemble::FixedPressure;
        s.targetPressure = *spec.pressure;
        s.tolerance = std::min(s.tolerance, 2e-4 * *spec.pressure * double(r.packing.box.Ly));
        const MinimizationReport atTarget = minimizeToFloor(r, s, floor);
        if (atTarget.status == MinimizationStatus::Cancelled) {
            r.report = atTarget;
            return;
        }
    }
    r.report = minimizeToFloor(r, spec.minimizer, floor);
    r.pressure = pressureOf(r.packing, interaction);
    r.targetReached = onTarget(spec, r, interaction);
}

bool balanced(const MinimizationReport& r) {
    return r.status == MinimizationStatus::Converged ||
           r.status == MinimizationStatus::PrecisionFloor;
}

/// Moves the minimum r (at exponent `from`) to the exponent `to` by Newton steps alone (spec has
/// no FIRE budget), halving the step where they fail, which a contact change inside it can make
/// them do (positions are continuous across a point change, so a short enough step is again
/// within Newton's range); below 1e-4 in alpha, the full minimization with FIRE takes over.
template <class Real>
void followExponent(const JammingSpec& spec, const JammingSpec& newtonOnly, JammingResult<Real>& r,
                    Real from, Real to, int depth = 0) {
    JammingResult<Real> trial = r;
    trial.packing.alpha = to;
    polish(newtonOnly, trial);
    if (trial.report.status == MinimizationStatus::Cancelled)
        throw Cancelled("generate: cancelled");
    if (balanced(trial.report)) {
        r = std::move(trial);
        return;
    }
    if (depth < 7) {
        const Real mid = (from + to) / 2;
        followExponent(spec, newtonOnly, r, from, mid, depth + 1);
        followExponent(spec, newtonOnly, r, mid, to, depth + 1);
        return;
    }
    r.packing.alpha = to;
    polish(spec, r);
}

/// alpha < 2: x^(alpha - 1) is not Lipschitz at zero overlap and the stiffness of a
/// just-touching contact diverges, so the compression itself, where disks keep touching, stalls
/// every minimization at its iteration limit (2e6 FIRE steps per state: the hang at alpha =
/// 1.5). The packing is compressed with alpha = 2 instead, and its exponent then lowered to alpha
/// in steps of at most 0.01, each relaxed in the target's ensemble from the previous minimum by
/// Newton steps (three or four per step at N = 64; with steps of 0.05 the first Newton step
/// already opens contacts below alpha = 1.7, and FIRE, which then has to take over, needs 1e5
/// steps and more).
template <class Real>
JammingResult<Real> lowerExponent(const JammingSpec& spec,
                                  const std::function<void(const JammingProgress&)>& progress) {
    JammingSpec linear = spec;
    linear.alpha = 2;
    JammingResult<Real> r = generateJammed<Real>(linear, progress);
    JammingSpec newtonOnly = spec;
    // Newton from the first step (FIRE's hand-over never delays it) and never FIRE.
    newtonOnly.minimizer.newtonSwitch = 1;
    newtonOnly.minimizer.maxFireSteps = 0;
    const int steps = static_cast<int>(std::ceil((2 - spec.alpha) / 0.01));
    Real alpha = 2;
    for (int k = 1; k <= steps; ++k) {
        const Real next = k == steps ? Real(spec.alpha) : Real(2 - k * (2 - spec.alpha) / steps);
        followExponent(spec, newtonOnly, r, alpha, next);
        alpha = next;
    }
    return r;
}

/// For alpha < 2 the overlaps at p_t are about p_t^(1/(alpha - 1)) (1e-20 at alpha = 1.2, p_t =
/// 1e-4): they must stand well above the rounding unit of the positions, eps L.
template <class Real>
void checkResolvable(const JammingSpec& spec) {
    if (!spec.pressure || spec.alpha >= 2)
        return;
    const double overlap = std::pow(*spec.pressure, 1 / (spec.alpha - 1));
    // L = sqrt(A) ~ sqrt(N) near jamming.
    const double unit =
        static_cast<double>(std::numeric_limits<Real>::epsilon()) * std::sqrt(double(spec.n));
    if (overlap < 1e3 * unit) {
        std::ostringstream m;
        m << "generate: at alpha = " << spec.alpha << " the overlaps at p = " << *spec.pressure
          << " are about p^(1/(alpha - 1)) = " << overlap << ", too close to the rounding unit of "
          << (precisionOf<Real>() == Precision::Double ? "double" : "long double")
          << " positions in this box (" << unit << "): raise the pressure or alpha";
        throw BadInput(m.str());
    }
}

} // namespace

template <class Real>
JammingResult<Real> generateJammed(const JammingSpec& spec,
                                   const std::function<void(const JammingProgress&)>& progress) {
    spec.validate();
    checkResolvable<Real>(spec);
    if (spec.alpha < 2)
        return lowerExponent<Real>(spec, progress);
    Compression c(spec, progress);
    Relaxed state{randomPacking(spec), 0};
    state.packing.validate();
    state.pressure = c.relax(state.packing);
    Relaxed below;
    state = compress(spec, c, std::move(state), below);
    if (spec.pressure) {
        if (std::abs(state.pressure - *spec.pressure) > spec.pressureTolerance * *spec.pressure)
            state = refine(spec, c, std::move(below), std::move(state));
        // Relaxing what the intermediate tolerance left moves p (near jamming by far more than
        // 1e-3, even to unjamming), and the bracket may close on a rearrangement that jumps over
        // p_t: the enthalpy relaxation at p_t ends at p = p_t from wherever it starts.
        state.pressure = c.relaxAtTarget(state.packing);
    }
    JammingResult<Real> result;
    result.compressionSteps = c.compressionSteps;
    result.refinementSteps = c.refinementSteps;
    wrapIntoCell(state.packing);
    result.packing = convertPacking<Real>(state.packing);
    polish(spec, result);
    return result;
}

template JammingResult<double> generateJammed(const JammingSpec&,
                                              const std::function<void(const JammingProgress&)>&);
template JammingResult<long double>
generateJammed(const JammingSpec&, const std::function<void(const JammingProgress&)>&);

} // namespace jamscope
