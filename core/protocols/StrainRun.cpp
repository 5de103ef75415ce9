#include "protocols/StrainRun.hpp"
#include "Error.hpp"
#include "NumberText.hpp"
#include <cmath>
#include <limits>

namespace jamscope {

void RunSettings::validate() const {
    if (!std::isfinite(target))
        throw BadInput("the target strain (--to) must be finite");
    if (!(std::isfinite(step) && step > 0))
        throw BadInput("the strain step must be finite and > 0");
    if (!(refine > 0) || !(maxStep > 0) || !(minStep > 0) || !(predictionTolerance > 0))
        throw BadInput("refinement width, step limits and prediction tolerance must be > 0");
}

namespace {

/// Half the spacing of the numbers of `digits` binary digits at |q|: a step that is not larger
/// leaves q + step == q (round to nearest).
double halfSpacing(double q, int digits) {
    return q == 0 ? 0 : std::ldexp(1.0, std::ilogb(q) - digits);
}

} // namespace

void RunSettings::validate(double start, int digits) const {
    validate();
    if (!std::isfinite(start))
        throw BadInput("the starting strain must be finite");
    const double scale = std::max(std::abs(start), std::abs(target));
    const double floor = halfSpacing(scale, digits);
    const std::string precision = digits > std::numeric_limits<double>::digits ? "long" : "double";
    if (step <= floor)
        throw BadInput("the strain step " + numberText(step) +
                       " cannot change the strain: at |q| = " + numberText(scale) +
                       " numbers of precision " + precision + " are " + numberText(2 * floor) +
                       " apart, and a step must exceed half of that, " + numberText(floor));
}

namespace {

template <class Real>
struct Side {
    Packing<Real> state;
    StateRecord<Real> record;
};

template <class Real>
class Runner {
public:
    Runner(QuasistaticProtocol<Real>& protocol, const RunSettings& s, const RunCallbacks<Real>& cb)
        : protocol_(protocol), s_(s), cb_(cb) {}

    // A step that makes the packing invalid (eta giving a diameter <= 0, a box smaller than a
    // disk) ends the run with the reason; every state computed so far is kept.
    RunResult<Real> run() {
        try {
            return steps();
        } catch (const BadInput& e) {
            return stop(e.what());
        }
    }

private:
    RunResult<Real> steps() {
        keep();
        const double start = protocol_.strain();
        const double direction = s_.target >= start ? 1.0 : -1.0;
        double dq = s_.step;
        // The run ends with the step that goes to the target, exactly there up to the rounding of
        // the strain, whatever the step and the strain's size (a run of steps of 1e-15 to 1e-11
        // ends at 1e-11, not a step before). A target closer than a tiny part of a step is there.
        const double eps = 1e-9 * s_.step;
        bool reached = false;
        for (long k = 0; !reached && direction * (s_.target - protocol_.strain()) > eps; ++k) {
            if (k >= s_.maxSteps)
                return stop("step limit reached");
            if (cancelled())
                return cancel();
            const double q = protocol_.strain();
            // A remainder within the rounding drift of many steps (a thousandth of one) joins the
            // last step rather than making a sliver of a step.
            const double remaining = direction * (s_.target - q);
            const bool last = remaining <= dq * (1 + 1e-3);
            const double h = direction * (last ? remaining : dq);
            Side<Real> next;
            if (!minimized(Side<Real>{protocol_.state(), protocol_.record()}, h, next))
                return cancelled() ? cancel()
                                   : stop("minimization failed: " + toString(next.record.status));
            const bool changed = next.record.network != protocol_.record().network;
            if (s_.adaptive && !changed) {
                const double error = predictionError(next, h);
                // Never halved below what can still change the strain (validate(start, digits)).
                const double floor = std::max(
                    s_.minStep, 2 * halfSpacing(std::abs(q), std::numeric_limits<Real>::digits));
                if (error > s_.predictionTolerance && std::abs(h) > floor) {
                    dq = std::abs(h) / 2; // a hidden change or too much curvature: retry
                    continue;
                }
                if (error < s_.predictionTolerance / 4)
                    dq = std::min(2 * std::abs(h), s_.maxStep);
            }
            if (changed) {
                if (!locate(Side<Real>{protocol_.state(), protocol_.record()}, next))
                    return cancelled() ? cancel()
                                       : stop("minimization failed while refining: " +
                                              toString(report_.status));
                if (s_.adaptive)
                    dq = s_.step;
            }
            reached = last;
            protocol_.accept(next.state, next.record);
            ++result_.steps;
            keep();
            if (cb_.onStep)
                cb_.onStep(protocol_.record(), protocol_.state());
        }
        return std::move(result_);
    }

    // The accepted state, into the result if the caller wants every one.
    void keep() {
        if (!cb_.keepStates)
            return;
        result_.records.push_back(protocol_.record());
        result_.states.push_back(protocol_.state());
    }

    bool cancelled() const { return s_.cancel && s_.cancel->load(std::memory_order_relaxed); }
    RunResult<Real> stop(const std::string& why) {
        result_.stopReason = why;
        return std::move(result_);
    }
    RunResult<Real> cancel() {
        result_.cancelled = true;
        return stop("cancelled");
    }

    // The minimized state at strain(from) + h; false if the minimization did not succeed.
    bool minimized(const Side<Real>& from, double h, Side<Real>& out) {
        out.state = protocol_.stepFrom(from.state, h, &report_, &from.record);
        ++result_.minimizations;
        out.record = protocol_.analyze(out.state, report_);
        return report_.status == MinimizationStatus::Converged ||
               report_.status == MinimizationStatus::PrecisionFloor;
    }

    double predictionError(const Side<Real>& next, double h) const {
        const Packing<Real> guess = protocol_.predict(protocol_.state(), protocol_.record(), h);
        const int n = guess.size();
        Vec2<Real> mean = Vec2<Real>::Zero();
        int used = 0;
        for (int i = 0; i < n; ++i)
            if (!protocol_.record().rattler[i] && !next.record.rattler[i]) {
                mean += next.state.position(i) - guess.position(i);
                ++used;
            }
        if (used == 0)
            return 0;
        mean /= Real(used);
        Real worst = 0, scale = 0;
        const Vector<Real>& v = protocol_.record().motion;
        for (int i = 0; i < n; ++i)
            if (!protocol_.record().rattler[i] && !next.record.rattler[i]) {
                worst = std::max(worst, (next.state.position(i) - guess.position(i) - mean).norm());
                scale = std::max(scale, v.template segment<2>(2 * i).norm());
            }
        // Relative to the predicted motion; the floor keeps a state that hardly moves from
        // dividing by zero.
        const Real predicted =
            std::max(Real(std::abs(h)) * scale, Real(1e-12) * guess.meanDiameter);
        return static_cast<double>(worst / predicted);
    }

    // Bisects every change between a and b (whose networks differ) down to the refinement width.
    // After each change the path goes on from the state just past it, so that the state at the
    // end of the step (returned in b) is the one the quasistatic path reaches: after a jump the
    // disks settle from where the old minimum vanished, not from wherever the step began.
    bool locate(Side<Real> a, Side<Real>& b) {
        const double width = std::min(s_.refine, classificationWidth);
        const double end = b.record.strain;
        while (a.record.network != b.record.network) {
            Side<Real> lo = a, hi = b;
            while (std::abs(hi.record.strain - lo.record.strain) > width) {
                if (cancelled())
                    return false;
                const double mid = lo.record.strain + (hi.record.strain - lo.record.strain) / 2;
                if (mid == lo.record.strain || mid == hi.record.strain)
                    break; // the floating-point floor of the strain
                Side<Real> m;
                if (!minimized(lo, mid - lo.record.strain, m))
                    return false;
                (m.record.network == lo.record.network ? lo : hi) = std::move(m);
            }
            if (hi.record.strain == end) {
                // The change was only ever seen at the end of the step, reached from further
                // back; near a fold that path can cross into the next basin early. Confirm it
                // from the bracket's lower side.
                Side<Real> m;
                if (!minimized(lo, end - lo.record.strain, m))
                    return false;
                if (m.record.network == lo.record.network) {
                    b = std::move(m);
                    return true;
                }
                hi = std::move(m);
            }
            ContactChange c = describeChange(protocol_, lo.state, lo.record, hi.state, hi.record);
            c.stepIndex = static_cast<int>(result_.steps + 1);
            result_.events.push_back(c);
            if (cb_.onEvent)
                cb_.onEvent(c);
            a = std::move(hi);
            if (std::abs(end - a.record.strain) <= width) {
                b = a;
                return true;
            }
            if (!minimized(a, end - a.record.strain, b))
                return false;
        }
        return true;
    }

    QuasistaticProtocol<Real>& protocol_;
    const RunSettings& s_;
    const RunCallbacks<Real>& cb_;
    RunResult<Real> result_;
    MinimizationReport report_;
};

} // namespace

template <class Real>
RunResult<Real> runStrain(QuasistaticProtocol<Real>& protocol, const RunSettings& settings,
                          const RunCallbacks<Real>& callbacks) {
    settings.validate(protocol.strain(), std::numeric_limits<Real>::digits);
    return Runner<Real>(protocol, settings, callbacks).run();
}

template RunResult<double> runStrain(QuasistaticProtocol<double>&, const RunSettings&,
                                     const RunCallbacks<double>&);
template RunResult<long double> runStrain(QuasistaticProtocol<long double>&, const RunSettings&,
                                          const RunCallbacks<long double>&);

} // namespace jamscope
