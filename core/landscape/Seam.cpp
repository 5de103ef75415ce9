#include "landscape/Seam.hpp"
#include "landscape/Boundaries.hpp"
#include "landscape/StrainSensitivity.hpp"
#include "protocols/StrainRun.hpp"

namespace jamscope {

ChangeType SeamCrossing::type() const {
    if (!reaches)
        return ChangeType::Jump;
    for (const ContactChange& c : changes)
        if (c.type == ChangeType::Jump)
            return ChangeType::Jump;
    return ChangeType::Point;
}

namespace {

template <class Real>
double strainOf(Protocol strain, const Packing<Real>& p) {
    return static_cast<double>(strain == Protocol::Shear ? p.box.gamma : p.eta);
}

/// The largest displacement of a disk that carries load in both states, the mean of those removed,
/// in units of <sigma>.
template <class Real>
double backboneDistance(const Packing<Real>& a, const StrainSensitivity<Real>& sa,
                        const Packing<Real>& b, const StrainSensitivity<Real>& sb) {
    std::vector<int> used;
    for (int i = 0; i < a.size(); ++i)
        if (!sa.rattler[i] && !sb.rattler[i])
            used.push_back(i);
    if (used.empty())
        return 0;
    Vec2<Real> mean = Vec2<Real>::Zero();
    for (int i : used)
        mean += b.position(i) - a.position(i);
    mean /= Real(used.size());
    Real worst = 0;
    for (int i : used)
        worst = std::max(worst, (b.position(i) - a.position(i) - mean).norm());
    return static_cast<double>(worst / a.meanDiameter);
}

/// Whether the run's end state is the other cell's: the same class, and for a jammed cell the same
/// network and backbone positions.
template <class Real>
bool sameState(const Packing<Real>& end, const Packing<Real>& other, bool otherJammed,
               const LandscapeSpec& spec) {
    const StrainSensitivity<Real> se = strainSensitivity(end, spec.strain);
    const bool endJammed = se.pressure > Real(spec.jammedPressure);
    if (endJammed != otherJammed)
        return false;
    if (!otherJammed)
        return true;
    const StrainSensitivity<Real> so = strainSensitivity(other, spec.strain);
    return se.network == so.network && backboneDistance(end, se, other, so) <= jumpThreshold;
}

template <class Real>
SeamCrossing cross(const SeamTask<Real>& t, std::size_t r, const std::atomic<bool>* cancel,
                   long& minimizations) {
    SeamCrossing c;
    c.row = t.rows[r];
    const StrainContinuity lin =
        strainContinuity(t.left[r], t.right[r], t.leftJammed[r], t.rightJammed[r], t.spec.strain);
    c.stressResidual = lin.stress;
    c.pressureResidual = lin.pressure;
    c.displacementResidual = lin.displacement;
    c.fromRight = !t.leftJammed[r];
    const Packing<Real>& start = c.fromRight ? t.right[r] : t.left[r];
    const Packing<Real>& other = c.fromRight ? t.left[r] : t.right[r];
    QuasistaticProtocol<Real> protocol(start, strainProtocolSpec(t.spec, cancel));
    ++minimizations;
    RunSettings run;
    run.target = strainOf(t.spec.strain, other);
    run.step = t.spec.strainAxis.step;
    run.refine = t.spec.refine;
    run.cancel = cancel;
    const RunResult<Real> result = runStrain(protocol, run);
    minimizations += result.minimizations;
    c.changes = result.events;
    c.stopReason = result.stopReason;
    c.reaches = result.stopReason.empty() &&
                sameState(protocol.state(), other,
                          c.fromRight ? t.leftJammed[r] != 0 : t.rightJammed[r] != 0, t.spec);
    return c;
}

} // namespace

template <class Real>
SeamResult runSeam(const SeamTask<Real>& t, const std::atomic<bool>* cancel) {
    SeamResult out;
    out.index = t.index;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        out.crossings.push_back(cross(t, r, cancel, out.minimizations));
        if (cancel && cancel->load())
            return out;
    }
    out.finished = true;
    return out;
}

template SeamResult runSeam(const SeamTask<double>&, const std::atomic<bool>*);
template SeamResult runSeam(const SeamTask<long double>&, const std::atomic<bool>*);

} // namespace jamscope
