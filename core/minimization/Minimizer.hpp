#pragma once
// Energy minimization at fixed box: FIRE until the forces are small, then the Newton polish; if the
// polish meets a contact change or an unstable Hessian, FIRE goes on to a tighter hand-over level
// and the polish is tried again.
#include "minimization/FireMinimizer.hpp"
#include "minimization/NewtonPolish.hpp"
#include <memory>

namespace jamscope {

template <class Real>
MinimizationReport minimize(Packing<Real>& p, Interaction<Real>& interaction,
                            const MinimizerSettings& settings = {});

/// How far above MinimizerSettings::newtonSwitch a start may be for minimizeNear's polish.
constexpr double nearHandOver = 100;

/// Minimization from a state close to a known minimum `nearby` (a quasistatic step's
/// linear-response prediction from it): if the start is within nearHandOver times the Newton
/// hand-over, the polish near it (NewtonPolish::runNear: chord steps on nearby's factorization,
/// then Newton steps), and *response the linear response of the final state, which must be a
/// minimum (its Hessian positive definite) unless the settings do not require one. Otherwise, or
/// if that polish does not end in a minimum, minimize() from the same start (and *response
/// empty). On the path that a quasistatic step takes this is one factorization per state instead
/// of four.
template <class Real>
MinimizationReport minimizeNear(Packing<Real>& p, Interaction<Real>& interaction,
                                const MinimizerSettings& settings,
                                const LinearResponse<Real>* nearby,
                                std::shared_ptr<const LinearResponse<Real>>& response);

template <class Real>
MinimizationReport minimize(Packing<Real>& p, const MinimizerSettings& settings = {}) {
    Interaction<Real> interaction;
    return minimize(p, interaction, settings);
}

} // namespace jamscope
