#pragma once
// A run of a quasistatic protocol over a strain range: uniform steps (what the paper did) or
// adaptive steps, with every contact change located and classified.
//
// Refinement: between two accepted states whose networks differ, narrow the bracket in strain,
// always restarting from the earlier minimized state, until it is narrower than the refinement
// width (or the floating-point floor). The trial strains are placed around the strain that the
// earlier state's linear response predicts for the change (the overlap of the contact that opens
// or closes reaches zero), so that two trials usually bracket it; bisection is the safeguard and
// can be asked for (EventLocator). A step may hold several changes; they are found one after the
// other.
//
// Adaptive stepping: a step whose network is unchanged is accepted only if the minimized positions
// agree with the linear-response prediction r + (dr/dq) dq to within predictionTolerance times the
// predicted non-affine displacement |dq| max_i |dr_i/dq|. A continuous path deviates by O(dq^2),
// a relative O(dq); a pair of changes hidden inside one step (a contact added and removed again, a
// hyperstatic window of width w) bends the path and deviates at first order, by about w |dv|, so
// windows down to ~predictionTolerance of the step are caught.
// The step doubles while the deviation stays below a quarter of the tolerance and is halved when it
// exceeds it; after an event it restarts from the initial step.
#include "protocols/ContactChange.hpp"
#include "protocols/QuasistaticProtocol.hpp"
#include <atomic>
#include <functional>

namespace jamscope {

/// How a contact change is bracketed: around the strain that linear response predicts for it
/// (a safeguarded Newton step on the overlap of the contact that opens or closes, two or three
/// minimizations per change), or by plain bisection (about log2(step / refine) of them).
enum class EventLocator { Predicted, Bisection };

struct RunSettings {
    double target = 0;  ///< final strain (gamma, eta or phi)
    double step = 1e-4; ///< uniform step, or the initial step when adaptive (magnitude)
    bool adaptive = false;
    double refine = 1e-9; ///< bracket width for events (at most classificationWidth)
    double maxStep = 1e-2;
    double minStep = 1e-12;
    double predictionTolerance = 1e-2; ///< adaptive only, relative (see above)
    EventLocator locator = EventLocator::Predicted;
    long maxSteps = 10000000;
    const std::atomic<bool>* cancel = nullptr;
    /// BadInput unless every setting is in range.
    void validate() const;
    /// Also checks the run from start in a precision of `digits` binary digits: every step must
    /// change the strain: exceed half the spacing of the numbers at the largest |q| of the run.
    /// (An adaptive run never halves its step below that either.)
    void validate(double start, int digits) const;
};

template <class Real>
struct RunResult {
    /// Every accepted state, the initial one first, and its packing (empty unless the callbacks
    /// ask to keep them).
    std::vector<StateRecord<Real>> records;
    std::vector<Packing<Real>> states;
    long steps = 0; ///< states accepted after the initial one
    std::vector<ContactChange> events;
    long minimizations = 0;
    bool cancelled = false;
    std::string stopReason; ///< empty when the target was reached
};

template <class Real>
struct RunCallbacks {
    std::function<void(const StateRecord<Real>&, const Packing<Real>&)> onStep;
    std::function<void(const ContactChange&)> onEvent;
    /// Keep every state and record in the result (a trajectory writer wants them). A caller that
    /// takes them from onStep (the app's session, with its own bounded history) clears it, and a
    /// run of any length then holds only the few states it works on (about 33 kB each at N = 256).
    bool keepStates = true;
};

template <class Real>
RunResult<Real> runStrain(QuasistaticProtocol<Real>& protocol, const RunSettings& settings,
                          const RunCallbacks<Real>& callbacks = {});

} // namespace jamscope
