#include "protocols/StrainRun.hpp"
#include "Error.hpp"
#include "NumberText.hpp"
#include <cmath>
#include <limits>
#include <optional>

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
    double from = std::numeric_limits<double>::quiet_NaN(); ///< strain it was minimized from
    /// The factorization its minimization ended with (held while the side is in use: the
    /// protocol's cache keeps only the last few).
    std::shared_ptr<const LinearResponse<Real>> response;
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
            if (!minimized(current(), h, next))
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
                if (!locate(current(), next))
                    return cancelled() ? cancel()
                                       : stop("minimization failed while refining: " +
                                              toString(report_.status));
                if (s_.adaptive)
                    dq = s_.step;
            }
            reached = last;
            protocol_.accept(next.state, next.record, next.response);
            ++result_.steps;
            keep();
            if (cb_.onStep)
                cb_.onStep(protocol_.record(), protocol_.state());
        }
        return std::move(result_);
    }

    // The protocol's current state as the start of a step.
    Side<Real> current() const {
        return {protocol_.state(), protocol_.record(), std::numeric_limits<double>::quiet_NaN(),
                protocol_.knownResponse(protocol_.state())};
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

    // The minimized state at strain(from) + h; false if the minimization did not succeed. The
    // chord steps use the factorization of `expected` if given (the state whose branch the
    // step is expected to end on).
    bool minimized(const Side<Real>& from, double h, Side<Real>& out,
                   const Side<Real>* expected = nullptr) {
        out.state = protocol_.stepFrom(from.state, h, &report_, &from.record,
                                       expected ? expected->response : from.response);
        out.from = from.record.strain;
        ++result_.minimizations;
        out.record = protocol_.analyze(out.state, report_);
        out.response = protocol_.knownResponse(out.state); // computed by analyze at the latest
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
            Safeguard guard;
            for (;;) {
                if (!bracket(lo, hi, width, guard))
                    return false;
                // The state past the change was reached from further back than the bracket
                // (always so at the end of the step); near a fold that path can cross into the
                // next basin early. Confirm it from the bracket's lower side; if that stays in
                // lo's network, the change lies further on.
                if (std::abs(hi.record.strain - hi.from) <= 2 * width)
                    break;
                Side<Real> m;
                if (!minimized(lo, hi.record.strain - lo.record.strain, m))
                    return false;
                if (m.record.network != lo.record.network) {
                    hi = std::move(m);
                    break;
                }
                if (hi.record.strain == end) {
                    b = std::move(m);
                    return true;
                }
                lo = std::move(m);
                hi = b;
                guard = Safeguard();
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
            // Across a point change the minimum moves continuously, so the end of the step
            // reached from before it is the state the path reaches from just past it: no new
            // minimization (if more changes lie between, b is the bracket's far side, as for
            // the first one). After a jump the disks settle from where the old minimum
            // vanished, which a state reached from further back need not reflect.
            if (c.type != ChangeType::Point && !minimized(a, end - a.record.strain, b))
                return false;
        }
        return true;
    }

    // Where lo's network first changes on the way to hi, as a fraction of the way (NaN if no
    // estimate falls between them), from the pairs that differ: a contact that opens (in lo, not
    // in hi) or a gap that closes (in hi, not in lo). Each pair's overlap g is taken to go to
    // zero as a power, g ~ (q* - q)^beta; then g / (dg/dq) = -(q* - q) / beta, with dg/dq from
    // the linear response. beta = 1 for a closing gap and, for an opening contact, where the
    // force g^(alpha-1) is linear, 1/(alpha-1); for alpha != 2, with the same pair at an
    // earlier state of the same side (`before`), beta of an opening is measured instead (the
    // Hertzian exponent is not 2/3 all the way).
    // The earliest crossing from lo counts; for a change of a contact or two, when none is seen
    // from lo, the one from hi backwards (the path is continuous across a point change). Pairs with
    // a rattler are left out: a rattler moves by its own relaxation, not by the linear response
    // (which carries it affinely), and touches at zero overlap (*rattlersOnly says whether only
    // such pairs differ: a rattler caged by a third contact, left to bisection).
    double contactEstimate(const Side<Real>& lo, const Side<Real>& hi, const Side<Real>* loBefore,
                           const Side<Real>* hiBefore, bool* rattlersOnly = nullptr) const {
        std::vector<PairImage> added, removed;
        networkDifference(lo.record.contactSet, hi.record.contactSet, added, removed);
        const double span = hi.record.strain - lo.record.strain;
        const double alpha1 = static_cast<double>(lo.state.alpha) - 1;
        // The crossing strain seen from one side, or NaN.
        auto crossing = [&](const Side<Real>& side, const Side<Real>* before, const PairImage& q,
                            double sign) {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            if (side.record.rattler[q.i] || side.record.rattler[q.j])
                return nan;
            const auto [g, rate] = protocol_.overlapRate(side.state, side.record, q);
            if (!(sign * g > 0))
                return nan;
            const double r = static_cast<double>(g / rate), q2 = side.record.strain;
            const bool smooth = g < 0 || alpha1 == 1; // a gap, or the force of a linear spring
            double beta = smooth ? 1 : 1 / alpha1;
            if (!before || before->record.rattler[q.i] || before->record.rattler[q.j])
                return q2 - beta * r;
            const auto [g1, rate1] = protocol_.overlapRate(before->state, before->record, q);
            if (!(sign * g1 > 0))
                return q2 - beta * r;
            const double q1 = before->record.strain;
            if (smooth) {
                // The curvature from the two rates: the root of g + g' h + g'' h^2 / 2 nearest
                // to the Newton step (error O(h^3) instead of O(h^2)).
                const double a = static_cast<double>(rate - rate1) / (q2 - q1) / 2;
                const double b = static_cast<double>(rate), c = static_cast<double>(g);
                const double disc = b * b - 4 * a * c;
                if (!(disc >= 0) || a == 0)
                    return q2 - r;
                return q2 + 2 * (-c) / (b + (b > 0 ? 1 : -1) * std::sqrt(disc));
            }
            // Hertzian openings: beta as far as the two states show.
            const double measured = (q1 - q2) / (static_cast<double>(g1 / rate1) - r);
            if (measured > 0.1 && measured < 10)
                beta = measured;
            return q2 - beta * r;
        };
        double fromLo = 2, fromHi = -1;
        bool rattlers = true;
        for (const auto* set : {&added, &removed})
            for (const PairImage& q : *set) {
                const double sign = set == &removed ? 1 : -1; // the overlap's sign in lo
                if (!lo.record.rattler[q.i] && !lo.record.rattler[q.j])
                    rattlers = false;
                const double tl = (crossing(lo, loBefore, q, sign) - lo.record.strain) / span;
                if (tl > 0)
                    fromLo = std::min(fromLo, tl);
                const double th = (crossing(hi, hiBefore, q, -sign) - lo.record.strain) / span;
                if (th < 1)
                    fromHi = std::max(fromHi, th);
            }
        if (rattlersOnly)
            *rattlersOnly = rattlers;
        if (fromLo < 1)
            return fromLo;
        if (added.size() + removed.size() <= 2 && fromHi > 0)
            return fromHi;
        // Past hi (the caller brackets a change predicted just past hi with hi), or none.
        return fromLo < 2 ? fromLo : std::numeric_limits<double>::quiet_NaN();
    }

    // The softest eigenvalue of a state's Hessian (with the box row at fixed pressure), from the
    // factorization its minimization ended with.
    double softestEigenvalue(const Side<Real>& s) const {
        return static_cast<double>(protocol_.observe(s.state).response().softestEigenvalue());
    }

    // Chooses the trial strains of one change: by default around its predicted strain, so that
    // two or three minimizations bracket it (just before it, within half a width, then just
    // after). The prediction is contactEstimate; after a trial that landed on the other side
    // than expected, or when that has no estimate (unless only rattlers change), it is also
    // the fold of lo's branch (a jump
    // that starts without a contact change): the strain where the softest eigenvalue reaches
    // zero, extrapolated linearly in lambda^2 (at a saddle-node lambda^2 is linear in q* - q)
    // from two states of the branch at least four widths apart; the earlier of the two counts.
    // Bisection is the safeguard: when no estimate falls inside the bracket, after two surprises
    // in a row, and after eight predicted trials. RunSettings::locator = Bisection bisects
    // throughout.
    struct Safeguard {
        int surprises = 0, predictions = 0;
        bool predicted = false, expectLo = false;
        std::vector<std::pair<double, double>> branch; // (q, lambda^2) of states of lo's branch
        std::optional<Side<Real>> loBefore, hiBefore;  // the previous lo and hi of this change

        double foldEstimate(const Runner& run, const Side<Real>& lo, double span, double width) {
            if (branch.empty() || branch.back().first != lo.record.strain) {
                const double lambda = run.softestEigenvalue(lo);
                branch.emplace_back(lo.record.strain, lambda * lambda);
            }
            // The nearest earlier state at least four widths back: the line through the two
            // nearest points errs least (lambda^2 is linear only to first order).
            const auto [q2, l2] = branch.back();
            for (auto it = branch.rbegin(); it != branch.rend(); ++it)
                if (std::abs(q2 - it->first) > 4 * width && l2 < it->second)
                    return (q2 + l2 * (q2 - it->first) / (it->second - l2) - lo.record.strain) /
                           span;
            return std::numeric_limits<double>::quiet_NaN();
        }

        double next(const Runner& run, const Side<Real>& lo, const Side<Real>& hi, double width,
                    double mid) {
            predicted = false;
            if (run.s_.locator == EventLocator::Bisection || surprises >= 2 || predictions >= 8) {
                surprises = 0;
                return mid;
            }
            const double span = hi.record.strain - lo.record.strain;
            bool rattlersOnly = false;
            double t = run.contactEstimate(lo, hi, loBefore ? &*loBefore : nullptr,
                                           hiBefore ? &*hiBefore : nullptr, &rattlersOnly);
            // After a surprise the fold comes first: the branch may end before the contact.
            if (!rattlersOnly && (surprises > 0 || !(t > 0 && t < 1))) {
                const double fold = foldEstimate(run, lo, span, width);
                if (fold > 0 && fold < 1 && (surprises > 0 || !(t < fold)))
                    t = fold;
            }
            // A change predicted at or just past hi is bracketed with hi: just before it, or,
            // from a lo far back, a hundred widths before it, since a long step to just short
            // of a fold can cross into the next basin early (which a surprising hi may be).
            const double reach = width / std::abs(span); // a width, as a fraction of the way
            if (t >= 1 - reach / 2 && t < 1 + 2 * reach)
                t = std::abs(span) > 200 * width ? 1 - 100 * reach : 1 - reach / 2;
            if (!(t > 0 && t < 1))
                return mid;
            const double q = lo.record.strain + t * span, dir = span > 0 ? 1 : -1;
            // Just before the change while lo is more than half a width from it, else just
            // after it: a bracket of 0.9 widths around the prediction.
            expectLo = std::abs(q - lo.record.strain) > width / 2;
            const double trial = q + (expectLo ? -dir : dir) * 0.45 * width;
            const double f = (trial - lo.record.strain) / span;
            if (!(f > 0 && f < 1) || trial == lo.record.strain || trial == hi.record.strain)
                return mid;
            predicted = true;
            ++predictions;
            return trial;
        }
        // The side whose branch the trial is expected to end on, if it is hi and the change is
        // a point change of a few contacts: its factorization then takes the trial's chord
        // steps (lo's Hessian lacks the contact that forms or still has the one that opens,
        // and its chord steps would not converge). Null for lo (the default) or a jump, where
        // hi's branch is not reached by a short path.
        const Side<Real>* expected(const Side<Real>& lo, const Side<Real>& hi) const {
            if (!predicted || expectLo)
                return nullptr;
            std::vector<PairImage> added, removed;
            networkDifference(lo.record.contactSet, hi.record.contactSet, added, removed);
            return added.size() + removed.size() <= 4 ? &hi : nullptr;
        }
        // What the trial's network turned out to be; lo or hi is about to be replaced by it.
        void outcome(bool isLo, const Side<Real>& lo, const Side<Real>& hi) {
            if (predicted)
                surprises = isLo == expectLo ? 0 : surprises + 1;
            (isLo ? loBefore : hiBefore) = isLo ? lo : hi;
        }
    };

    // Narrows [lo, hi] (their networks differ) to the width, or to the floating-point floor of
    // the strain; false if a minimization failed or the run was cancelled.
    bool bracket(Side<Real>& lo, Side<Real>& hi, double width, Safeguard& guard) {
        while (std::abs(hi.record.strain - lo.record.strain) > width) {
            if (cancelled())
                return false;
            const double mid = lo.record.strain + (hi.record.strain - lo.record.strain) / 2;
            if (mid == lo.record.strain || mid == hi.record.strain)
                break; // the floating-point floor of the strain
            const double trial = guard.next(*this, lo, hi, width, mid);
            Side<Real> m;
            if (!minimized(lo, trial - lo.record.strain, m, guard.expected(lo, hi)))
                return false;
            const bool same = m.record.network == lo.record.network;
            guard.outcome(same, lo, hi);
            (same ? lo : hi) = std::move(m);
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
