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
/// How far (in <sigma>) minimizeNear's Newton steps may move a disk from the start: a point
/// change moves the disks continuously (by about dq |delta(dr/dq)|), a jump change by 1e-2 <sigma>
/// and more (docs/events.md); where that would go is FIRE's to find.
constexpr double nearReach = 1e-3;

/// Minimization from a state close to a known minimum `nearby` (a quasistatic step's
/// linear-response prediction from it): if the start is within nearHandOver times the Newton
/// hand-over: chord steps on nearby's factorization (NewtonPolish::runNear), or if they do not
/// converge fast (the state is across a contact change), Newton steps; either must end with no
/// disk further than nearReach from the start. *response is then the linear response of the final
/// state, which must be a minimum (its Hessian positive definite) unless the settings do not
/// require one. Otherwise minimize() from the same start (and *response empty). On the path that a
/// quasistatic step takes this is one factorization per state instead of four.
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
