#include "Session.hpp"
#include "Error.hpp"
#include "io/TrajectoryFile.hpp"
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

    Precision precision() const override { return precisionOf<Real>(); }
    const SessionSettings& settings() const override { return settings_; }
    FramePtr current() const override { return history_.back().frame; }
    long index() const override { return history_.back().frame->index; }
    double strain() const override { return protocol_.strain(); }
    Packing<long double> state() const override {
        return convertPacking<long double>(protocol_.state());
    }

    FramePtr configure(const SessionSettings& s) override {
        const bool rebuild = s.spec.protocol != settings_.spec.protocol ||
                             s.spec.ensemble != settings_.spec.ensemble ||
                             s.spec.targetPressure != settings_.spec.targetPressure;
        settings_ = s;
        if (rebuild) {
            protocol_ = QuasistaticProtocol<Real>(protocol_.state(), s.spec);
            push(protocol_.state(), protocol_.record(), {});
        } else if (s.motion && history_.back().frame->motionX.empty()) {
            // The motion field was hidden: compute it for the current frame now.
            history_.back().frame = std::make_shared<const Frame>(
                makeFrame(protocol_, protocol_.state(), protocol_.record(), index(), true));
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
        SessionSettings s = settings_;
        s.spec.minimizer.cancel = cancel;
        protocol_ = QuasistaticProtocol<Real>(protocol_.state(), protocol_.record(), s.spec);
        std::vector<ContactChange> pending;
        RunCallbacks<Real> cb;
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
            run.states.push_back(e.state);
            run.records.push_back(e.record);
        }
        writeTrajectory(path, settings_.spec, run);
    }

    bool back() override {
        if (history_.size() < 2)
            return false;
        history_.pop_back();
        restore();
        return true;
    }

    void reset() override {
        history_.erase(history_.begin() + 1, history_.end());
        restore();
    }

private:
    struct Entry {
        Packing<Real> state;
        StateRecord<Real> record;
        FramePtr frame;
    };

    void push(const Packing<Real>& p, const StateRecord<Real>& r,
              std::vector<ContactChange> events) {
        const long next = history_.empty() ? 0 : history_.back().frame->index + 1;
        Frame f = makeFrame(protocol_, p, r, next, settings_.motion);
        f.events = std::move(events);
        history_.push_back({p, r, std::make_shared<const Frame>(std::move(f))});
        // Bounded memory: past the budget the oldest states are forgotten (their frames, which
        // the app keeps for the timeline, stay with it).
        while (history_.size() > maxHistory)
            history_.pop_front();
    }

    void restore() {
        const Entry& e = history_.back();
        protocol_ = QuasistaticProtocol<Real>(e.state, e.record, settings_.spec);
    }

    static constexpr std::size_t maxHistory = 4096;
    SessionSettings settings_;
    QuasistaticProtocol<Real> protocol_;
    std::deque<Entry> history_;
};

} // namespace

std::unique_ptr<Session> Session::create(Precision precision, const Packing<long double>& initial,
                                         const SessionSettings& settings) {
    if (precision == Precision::LongDouble)
        return std::make_unique<SessionImpl<long double>>(initial, settings);
    return std::make_unique<SessionImpl<double>>(initial, settings);
}

} // namespace jamscope
