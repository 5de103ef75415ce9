#pragma once
// What a minimization reports. Failure to converge is a status, never silent.
#include <atomic>
#include <string>

namespace jamscope {

enum class MinimizationStatus {
    Converged,      ///< sum_i |f_i| < tolerance
    PrecisionFloor, ///< stopped improving at the rounding floor of this floating-point type
    IterationLimit, ///< ran out of iterations above the tolerance
    Cancelled,      ///< stopped by the caller; the state is the best one reached
    Unstable        ///< the polish found no stable minimum (Hessian not positive definite)
};
std::string toString(MinimizationStatus s);

struct MinimizationReport {
    MinimizationStatus status = MinimizationStatus::IterationLimit;
    long fireSteps = 0;
    int newtonSteps = 0;
    double forceBalance = 0;  ///< sum_i |f_i| reached
    double floorEstimate = 0; ///< N L eps / 2, the rounding floor of the force balance (DESIGN 2)
    double energy = 0;
    double seconds = 0;
    bool converged() const { return status == MinimizationStatus::Converged; }
};

/// FIRE parameters of Bitzek et al., PRL 97, 170201 (2006); time in units of sigma sqrt(m/eps).
/// fire2() gives FIRE 2.0 (Guenole et al., Comput. Mater. Sci. 175, 109584 (2020)).
struct FireParameters {
    double dt = 0.05;
    double dtMax = 0.5; ///< 10 dt
    int nMin = 5;       ///< N_delay: positive-power steps before dt may grow
    double fInc = 1.1;
    double fDec = 0.5;
    double alphaStart = 0.1;
    double fAlpha = 0.99;
    /// Stop with PrecisionFloor when sum_i |f_i| is within 100x of the rounding floor and has not
    /// improved by 10% for this many steps.
    long stallSteps = 20000;
    /// FIRE 2.0 (Guenole et al. 2020, Algorithm 2): at a negative power the positions step back
    /// by dt v / 2 (the "inertia correction") before v = 0; dt is not decreased during the first
    /// nMin steps ("initial delay") nor below dtMin; the mixing v <- (1 - a) v + a |v| f / |f|
    /// comes after the velocity update of the semi-implicit Euler step, with |v| and |f| of the
    /// step's start (as in LAMMPS's min_style fire).
    bool version2 = false;
    double dtMin = 0; ///< FIRE 2.0: 0.02 dt

    /// The parameters recommended by Guenole et al. (their Table 1): N_delay = 20, alpha_start =
    /// 0.25, dt_max = 10 dt, dt_min = 0.02 dt, with the time step of the 2006 defaults here.
    static FireParameters fire2() {
        FireParameters f;
        f.version2 = true;
        f.nMin = 20;
        f.alphaStart = 0.25;
        f.dtMin = 0.02 * f.dt;
        return f;
    }
};

/// Fixed packing fraction (minimize U in a fixed box) or fixed pressure (minimize the enthalpy
/// H = U + p_t A with the box area free, aspect ratio and shear strain held).
enum class Ensemble { FixedPhi, FixedPressure };
std::string toString(Ensemble e);

struct MinimizerSettings {
    /// On sum_i |f_i| (the paper's 1e-14), at fixed pressure on sum_i |f_i| + |dH/dLx| (the
    /// paper uses 1e-13 there).
    double tolerance = 1e-14;
    Ensemble ensemble = Ensemble::FixedPhi;
    double targetPressure = 0; ///< p_t at fixed pressure
    long maxFireSteps = 2000000;
    int maxNewtonSteps = 60;
    /// FIRE hands over to the Newton polish once sum_i |f_i| / N falls below this.
    double newtonSwitch = 1e-7;
    bool useNewton = true;
    /// Check that a converged state is a minimum and leave it along its softest mode if it is a
    /// saddle (quasistatic protocols need this; a compression to jamming does not).
    bool requireMinimum = true;
    FireParameters fire;
    const std::atomic<bool>* cancel = nullptr;
};

} // namespace jamscope
