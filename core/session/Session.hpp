#pragma once
// An interactive session on one packing: the state a user steps forward and back through. It owns
// the quasistatic protocol in the chosen precision, the history of accepted states (bounded), and
// turns each state into a Frame. No Qt: the app's worker thread drives it, tests call it directly.
#include "Real.hpp"
#include "protocols/StrainRun.hpp"
#include "session/Frame.hpp"
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>

namespace jamscope {

struct Preset;

/// Everything that decides how a session steps. The app keeps one copy, in its engine thread.
struct SessionSettings {
    ProtocolSpec spec;
    Precision precision = Precision::LongDouble;
    double step = 1e-4;   ///< magnitude of one step
    double direction = 1; ///< +1 or -1 (reverse flips it)
    bool adaptive = false;
    FrameContent content; ///< what the frames carry: what the scene shows
    double refine = 1e-9;
    /// Where a Run stops when it lies ahead in the current direction (NaN: nowhere); a preset's
    /// end strain.
    double stopAt = std::numeric_limits<double>::quiet_NaN();
    /// Memory for past states (step back); past it the oldest are forgotten.
    std::size_t historyBytes = std::size_t(256) << 20;
};

/// The settings of a preset's protocol (protocol, ensemble, target pressure, the paper's
/// tolerance, step, end strain and direction), the rest taken from base.
SessionSettings presetSettings(const Preset& preset, SessionSettings base = {});

class Session {
public:
    /// Minimizes the initial packing in the protocol's ensemble; throws BadInput.
    /// In settings.precision.
    static std::unique_ptr<Session> create(const Packing<long double>& initial,
                                           const SessionSettings& settings);
    /// A session that goes on from a saved trajectory (of `strain -o` or Save session,
    /// io/TrajectoryFile.hpp), in the file's precision and its protocol, ensemble and target
    /// pressure, the size and direction of its last step (the rest of settings kept): its history
    /// holds the states with the observables the file stores and the events of the step that
    /// reached each (as far as the history's budget allows), the last state current. onFrame
    /// receives every frame, in order. Throws BadInput naming the file.
    static std::unique_ptr<Session> resume(const std::string& path, SessionSettings settings,
                                           const std::function<void(FramePtr)>& onFrame);
    virtual ~Session() = default;

    virtual const SessionSettings& settings() const = 0;
    /// Replaces the protocol settings; a change of protocol, ensemble or target pressure
    /// re-minimizes the current state in the new ensemble (a new history entry).
    virtual FramePtr configure(const SessionSettings& settings) = 0;
    virtual FramePtr current() const = 0;
    virtual long index() const = 0;
    virtual double strain() const = 0;

    /// Steps from the current state to `target` (uniform or adaptive steps, events located),
    /// calling onFrame for every accepted state; stops early when cancel is set. Returns why it
    /// stopped early ("" when the target was reached).
    virtual std::string advance(double target, const std::atomic<bool>* cancel,
                                const std::function<void(FramePtr)>& onFrame) = 0;
    /// Back to the previous accepted state; false at the start of the history.
    virtual bool back() = 0;
    /// Back to the first state.
    virtual void reset() = 0;
    /// The current state, in extended precision (for saving, or for a change of precision).
    virtual Packing<long double> state() const = 0;
    /// Writes the states in memory (up to the current one) and the events found on the way to
    /// them as an H5MD trajectory, atomically.
    virtual void saveTrajectory(const std::string& path) const = 0;
};

} // namespace jamscope
