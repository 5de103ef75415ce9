#pragma once
// Newton's method with the exact sparse Hessian, for the last digits of force balance (DESIGN.md
// section 2: from 4e-8 to the rounding floor in two steps at N = 64). The backbone is solved by
// LinearResponse (sparse LDL^T, one disk held to remove the translations; at fixed pressure with
// the box row, so positions and box area move together); each rattler in contact takes its own 2x2
// step out of its contacts. A step is accepted only if it lowers the gradient measure (halving it
// up to eight times); otherwise the polish stops and reports why.
#include "packing/Interaction.hpp"
#include "minimization/Minimization.hpp"

namespace jamscope {

template <class Real>
class NewtonPolish {
public:
    explicit NewtonPolish(Ensemble ensemble = Ensemble::FixedPhi, double targetPressure = 0)
        : ensemble_(ensemble), targetPressure_(targetPressure) {}
    MinimizationReport run(Packing<Real>& p, Interaction<Real>& interaction, double tolerance,
                           int maxSteps, const std::atomic<bool>* cancel = nullptr) const;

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
