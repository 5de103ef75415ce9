#include "session/Session.hpp"
#include "Error.hpp"
#include "io/TrajectoryFile.hpp"
#include "protocols/Preset.hpp"
#include "session/StoredFrame.hpp"
#include <cmath>
#include <deque>

namespace jamscope {

namespace {

template <class Real>
class SessionImpl final : public Session {
public:
    SessionImpl(const Packing<long double>& initial, const SessionSettings& s)
        : settings_(s), protocol_(convertPacking<Real>(initial), s.spec) {
        push(protocol_.state(), protocol_.record(), {});
    }

    /// The states of a saved run, each with its stored record and the events that reached it.
    SessionImpl(const Trajectory<Real>& t, const SessionSettings& s,
                const std::function<void(FramePtr)>& onFrame)
        : settings_(s), protocol_(t.frames.at(0), StateRecord<Real>{}, s.spec) {
        for (std::size_t k = 0; k < t.frames.size(); ++k) {
            std::vector<ContactChange> events;
            for (const ContactChange& e : t.events)
                if (e.stepIndex == static_cast<int>(k))
                    events.push_back(e);
            push(t.frames[k], storedRecord(protocol_, t, k), std::move(events));
            if (onFrame)
                onFrame(current());
        }
        restore();
    }

    const SessionSettings& settings() const override { return settings_; }
    FramePtr current() const override { return frame_; }
    long index() const override { return history_.back().index; }
    double strain() const override { return protocol_.strain(); }
    Packing<long double> state() const override {
        return convertPacking<long double>(protocol_.state());
    }

    FramePtr configure(const SessionSettings& s) override {
        const bool rebuild = s.spec.protocol != settings_.spec.protocol ||
                             s.spec.ensemble != settings_.spec.ensemble ||
                             s.spec.targetPressure != settings_.spec.targetPressure;
        settings_ = s;
        protocolStale_ = true; // its spec may differ from the new one in more than the cancel flag
        if (rebuild) {
            protocol_ = QuasistaticProtocol<Real>(protocol_.state(), s.spec);
            push(protocol_.state(), protocol_.record(), {});
        } else if (!frameContent_.covers(s.content)) {
            // A part the scene hid is shown again: the current frame is built again with it.
            rebuildFrame();
        }
        return current();
    }

    std::string advance(double target, const std::atomic<bool>* cancel,
                        const std::function<void(FramePtr)>& onFrame) override {
        RunSettings run;
        run.target = target;
        run.step = settings_.step;
        run.adaptive = settings_.adaptive;
        run.refine = settings_.refine;
        run.cancel = cancel;
        // The protocol is kept from one advance to the next (a Step at a time is one advance),
        // and with it what it reuses (the last factorizations, the neighbour list): it is made
        // again only for new settings or another cancel flag.
        if (protocolStale_ || protocol_.spec().minimizer.cancel != cancel) {
            protocolStale_ = false;
            SessionSettings s = settings_;
            s.spec.minimizer.cancel = cancel;
            protocol_ = QuasistaticProtocol<Real>(protocol_.state(), protocol_.record(), s.spec);
        }
        std::vector<ContactChange> pending;
        RunCallbacks<Real> cb;
        cb.keepStates = false; // history_ keeps them, within its budget
        cb.onEvent = [&](const ContactChange& e) { pending.push_back(e); };
        cb.onStep = [&](const StateRecord<Real>& r, const Packing<Real>& p) {
            push(p, r, std::move(pending));
            pending.clear();
            if (onFrame)
                onFrame(current());
        };
        const RunResult<Real> result = runStrain(protocol_, run, cb);
        return result.cancelled ? "cancelled" : result.stopReason;
    }

    void saveTrajectory(const std::string& path) const override {
        RunResult<Real> run;
        for (const Entry& e : history_) {
            // The events of the step that reached this state, renumbered to its frame (each
            // advance numbers its own steps; the first state's step left the history).
            if (!run.states.empty())
                for (ContactChange c : e.events) {
                    c.stepIndex = static_cast<int>(run.states.size());
                    run.events.push_back(std::move(c));
                }
            run.states.push_back(e.state);
            run.records.push_back(e.record);
        }
        writeTrajectory(path, settings_.spec, run);
    }

    bool back() override {
        if (history_.size() < 2)
            return false;
        bytes_ -= history_.back().bytes;
        history_.pop_back();
        restore();
        return true;
    }

    void reset() override {
        while (history_.size() > 1) {
            bytes_ -= history_.back().bytes;
            history_.pop_back();
        }
        restore();
    }

private:
    // A past state: enough to continue from it and to rebuild its frame. Frames are not kept
    // here (only the current one): the app keeps the frames of the timeline in its own bounded,
    // spilling history, and a step back rebuilds the frame it lands on, identical to the first.
    struct Entry {
        Packing<Real> state;
        StateRecord<Real> record;
        long index = 0;
        std::vector<ContactChange> events; ///< found in the step that led to this state
        std::size_t bytes = 0;
    };

    static std::size_t bytesOf(const Entry& e) {
        const std::size_t n = static_cast<std::size_t>(e.state.size());
        return sizeof(Entry) + sizeof(Real) * (5 * n + 8) + n + // positions, delta, motion, flags
               sizeof(PairImage) * e.record.contactSet.capacity() +
               e.events.size() * sizeof(ContactChange);
    }

    void push(const Packing<Real>& p, const StateRecord<Real>& r,
              std::vector<ContactChange> events) {
        Entry e{p, r, history_.empty() ? 0 : history_.back().index + 1, std::move(events), 0};
        e.bytes = bytesOf(e);
        bytes_ += e.bytes;
        history_.push_back(std::move(e));
        rebuildFrame();
        // Bounded memory: past the budget the oldest states are forgotten (a step back stops at
        // the oldest one kept).
        while (history_.size() > 2 &&
               (bytes_ > settings_.historyBytes || history_.size() > maxHistory)) {
            bytes_ -= history_.front().bytes;
            history_.pop_front();
        }
    }

    void rebuildFrame() {
        const Entry& e = history_.back();
        Frame f = makeFrame(protocol_, e.state, e.record, e.index, settings_.content);
        frameContent_ = settings_.content;
        f.events = e.events;
        frame_ = std::make_shared<const Frame>(std::move(f));
    }

    void restore() {
        const Entry& e = history_.back();
        protocol_ = QuasistaticProtocol<Real>(e.state, e.record, settings_.spec);
        rebuildFrame();
    }

    static constexpr std::size_t maxHistory = 4096;
    SessionSettings settings_;
    QuasistaticProtocol<Real> protocol_;
    std::deque<Entry> history_;
    std::size_t bytes_ = 0;
    FramePtr frame_;
    FrameContent frameContent_; ///< what frame_ was built with
    bool protocolStale_ = true; ///< protocol_ was made before the last configure()
};

} // namespace

SessionSettings presetSettings(const Preset& preset, SessionSettings base) {
    base.spec.protocol = preset.protocol;
    base.spec.ensemble = preset.ensemble;
    base.spec.targetPressure = preset.pressure;
    base.spec.minimizer.tolerance = paperTolerance(preset.ensemble);
    base.step = preset.step;
    base.stopAt = preset.to;
    base.direction = 1;
    return base;
}

std::unique_ptr<Session> Session::resume(const std::string& path, SessionSettings settings,
                                         const std::function<void(FramePtr)>& onFrame) {
    settings.precision = trajectoryPrecision(path);
    return withPrecision(settings.precision, [&](auto zero) -> std::unique_ptr<Session> {
        using Real = decltype(zero);
        const Trajectory<Real> t = readTrajectory<Real>(path);
        const ProtocolSpec spec = trajectorySpec(t);
        settings.spec.protocol = spec.protocol;
        settings.spec.ensemble = spec.ensemble;
        settings.spec.targetPressure = spec.targetPressure;
        settings.spec.minimizer.tolerance = paperTolerance(spec.ensemble);
        // On in the run's own steps and direction: those of its last step.
        const std::size_t n = t.observables.size();
        if (n >= 2) {
            const double last = t.observables[n - 1].strain - t.observables[n - 2].strain;
            if (last != 0) {
                settings.step = std::abs(last);
                settings.direction = last > 0 ? 1 : -1;
            }
        }
        return std::make_unique<SessionImpl<Real>>(t, settings, onFrame);
    });
}

std::unique_ptr<Session> Session::create(const Packing<long double>& initial,
                                         const SessionSettings& settings) {
    if (settings.precision == Precision::LongDouble)
        return std::make_unique<SessionImpl<long double>>(initial, settings);
    return std::make_unique<SessionImpl<double>>(initial, settings);
}

} // namespace jamscope
