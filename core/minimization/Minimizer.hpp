#pragma once
// Energy minimization at fixed box: FIRE until the forces are small, then the Newton polish; if the
// polish meets a contact change or an unstable Hessian, FIRE goes on to a tighter hand-over level
// and the polish is tried again.
#include "minimization/FireMinimizer.hpp"
#include "minimization/NewtonPolish.hpp"

namespace jamscope {

template <class Real>
MinimizationReport minimize(Packing<Real>& p, Interaction<Real>& interaction,
                            const MinimizerSettings& settings = {});

template <class Real>
MinimizationReport minimize(Packing<Real>& p, const MinimizerSettings& settings = {}) {
    Interaction<Real> interaction;
    return minimize(p, interaction, settings);
}

} // namespace jamscope
