#pragma once
// Disordered jammed packings as in the paper (Sec. II): N disks placed at random at phi0 = 0.1 in a
// square box, then compressed isotropically in steps dphi, each followed by energy minimization,
// until a target packing fraction or a target pressure. For a target pressure the last bracket
// [phi_lo, phi_hi] around p_t is refined (regula falsi with bisection as safeguard) until p lands
// within the relative tolerance of p_t. Seeded and reproducible.
//
// The compression runs in double; the final state is converted to the requested type and polished
// there to the final tolerance (the extended type only matters for the last digits). For a
// pressure target, intermediate states are relaxed until the residual force per disk is below
// 1e-4 p_t (near jamming the overlaps, and so the contact forces, are of order p_t: a looser
// relaxation lets an unjammed state that is still relaxing pass for one jammed at p_t). If the
// final polish moves p off the target (it relaxes what the intermediate tolerance left, and the
// bracket may close on a rearrangement that jumps over p_t), the enthalpy H = U + p_t A is
// minimized with the box free, which ends at p = p_t. The pressure is checked after the final
// minimization: targetReached says whether it is within the tolerance and the packing jammed.
#include "minimization/Minimization.hpp"
#include "packing/Packing.hpp"
#include <functional>
#include <optional>

namespace jamscope {

struct JammingSpec {
    int n = 64;
    double eta = 0.2; ///< polydispersity, sigma_i = 1 + eta delta_i
    double alpha = 2;
    std::uint64_t seed = 1;
    std::optional<double> phi;      ///< target packing fraction, or
    std::optional<double> pressure; ///< target pressure
    double phi0 = 0.1;
    double dphi = 1e-3;              ///< compression step near jamming
    double pressureTolerance = 1e-3; ///< relative
    double aspect = 1;               ///< Ly / Lx
    MinimizerSettings minimizer;     ///< final tolerance and limits

    void validate() const; ///< throws BadInput naming the bad parameter
};

struct JammingProgress {
    double phi = 0, pressure = 0;
    int step = 0;
};

template <class Real>
struct JammingResult {
    Packing<Real> packing;
    MinimizationReport report; ///< of the final polish
    int compressionSteps = 0;
    int refinementSteps = 0;
    double pressure = 0;        ///< p of the final state (virial, every contact)
    bool targetReached = false; ///< phi target: always; pressure target: |p - p_t| within the
                                ///< relative tolerance and the packing jammed (not all rattlers)
};

template <class Real>
JammingResult<Real>
generateJammed(const JammingSpec& spec,
               const std::function<void(const JammingProgress&)>& progress = {});

} // namespace jamscope
