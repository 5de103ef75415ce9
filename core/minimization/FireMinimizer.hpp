#pragma once
// FIRE, the fast inertial relaxation engine (Bitzek et al. 2006), as used in the paper (Sec. II):
// damped dynamics whose velocity is mixed towards the force and reset when the power turns
// negative. Robust far from a minimum; slow at tight tolerances, where NewtonPolish takes over.
//
// At fixed pressure the box is one more coordinate, as in the paper's enthalpy minimization: the
// linear size L = sqrt(A) (aspect ratio and shear strain held) with unit mass and the generalized
// force -dH/dL = 2L (p - p_t), H = U + p_t A; a change of L carries every disk affinely.
#include "minimization/Minimization.hpp"
#include "packing/Interaction.hpp"

namespace jamscope {

template <class Real>
class FireMinimizer {
public:
    explicit FireMinimizer(FireParameters parameters = {}, Ensemble ensemble = Ensemble::FixedPhi,
                           double targetPressure = 0)
        : par_(parameters), ensemble_(ensemble), targetPressure_(targetPressure) {}
    /// Runs until the gradient measure (sum_i |f_i|, plus |dH/dLx| at fixed pressure) is below
    /// tolerance or maxSteps; returns the steps taken in the report.
    MinimizationReport run(Packing<Real>& p, Interaction<Real>& interaction, double tolerance,
                           long maxSteps, const std::atomic<bool>* cancel = nullptr) const;

private:
    /// One FIRE 2.0 step (FireParameters::version2) from forces f, power f.v, box area A.
    void step2(Packing<Real>& p, const Vector<Real>& f, Real fBox, Vector<Real>& v, Real& vBox,
               Real& dt, Real& a, int& positive, long step, Real power, Real A) const;

    FireParameters par_;
    Ensemble ensemble_;
    double targetPressure_;
};

} // namespace jamscope
