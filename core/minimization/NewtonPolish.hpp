#pragma once
// Newton's method with the exact sparse Hessian, for the last digits of force balance (DESIGN.md
// section 2: from 4e-8 to the rounding floor in two steps at N = 64). The backbone is solved by
// LinearResponse (sparse LDL^T, one disk held to remove the translations; at fixed pressure with
// the box row, so positions and box area move together); each rattler in contact takes its own 2x2
// step out of its contacts. A step is accepted only if it lowers the gradient measure (halving it
// up to eight times); otherwise the polish stops and reports why.
#include "minimization/LinearResponse.hpp"
#include "minimization/Minimization.hpp"
#include "packing/Interaction.hpp"
#include <memory>

namespace jamscope {

template <class Real>
class NewtonPolish {
public:
    explicit NewtonPolish(Ensemble ensemble = Ensemble::FixedPhi, double targetPressure = 0)
        : ensemble_(ensemble), targetPressure_(targetPressure) {}
    MinimizationReport run(Packing<Real>& p, Interaction<Real>& interaction, double tolerance,
                           int maxSteps, const std::atomic<bool>* cancel = nullptr) const;
    /// The polish of a state close to a known minimum, `nearby` (a quasistatic step's
    /// linear-response prediction from it): every step is solved with nearby's factorization
    /// (chord steps: a solve each, no factorization) and must lower the gradient measure by
    /// chordRate at least, or the polish stops with status unstable (the state is not on the
    /// branch of that minimum; the full minimization decides). Steps for a network with other
    /// rattlers than nearby's are Newton steps. If final is given and the polish converges or
    /// reaches the floor, *final receives the linear response of the final state: its one
    /// factorization says whether the state is a minimum and gives the motion field and the
    /// moduli. nearby may be null (then this is run()).
    MinimizationReport runNear(Packing<Real>& p, Interaction<Real>& interaction, double tolerance,
                               int maxSteps, const LinearResponse<Real>* nearby,
                               std::shared_ptr<const LinearResponse<Real>>* final,
                               const std::atomic<bool>* cancel = nullptr) const;
    static constexpr double chordRate = 0.1;

private:
    Ensemble ensemble_;
    double targetPressure_;
};

/// The stopping measure: sum_i |f_i| at fixed phi; at fixed pressure sum_i |f_i| + |dH/dLx|
/// with H = U + p_t A (the paper's |grad_{r, Lx} H|, Sec. II B).
template <class Real>
Real gradientMeasure(const Packing<Real>& p, const std::vector<Contact<Real>>& contacts,
                     Ensemble ensemble, double targetPressure, Real* energy = nullptr);

} // namespace jamscope
