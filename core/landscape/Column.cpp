#include "landscape/Column.hpp"
#include "landscape/StrainSensitivity.hpp"
#include "protocols/StrainRun.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>

namespace jamscope {

namespace {

bool stopped(const std::atomic<bool>* cancel) {
    return cancel && cancel->load(std::memory_order_relaxed);
}

/// The network after a change: (before - removed) + added, sorted like ContactNetwork::pairs().
std::vector<PairImage> applyChange(const std::vector<PairImage>& before, const ContactChange& c) {
    std::vector<PairImage> kept, out;
    std::set_difference(before.begin(), before.end(), c.removed.begin(), c.removed.end(),
                        std::back_inserter(kept));
    std::set_union(kept.begin(), kept.end(), c.added.begin(), c.added.end(),
                   std::back_inserter(out));
    return out;
}

/// The shared network equal to pairs: `current` when it is the same, a new one otherwise.
NetworkPtr share(const NetworkPtr& current, const std::vector<PairImage>& pairs) {
    if (current && *current == pairs)
        return current;
    return std::make_shared<const std::vector<PairImage>>(pairs);
}

template <class Real>
LandscapeCell<Real> describeCell(const Packing<Real>& p, const StateRecord<Real>& r,
                                 const NetworkPtr& network, const LandscapeSpec& spec) {
    LandscapeCell<Real> c;
    c.computed = true;
    c.network = network;
    c.jammed = r.pressure > Real(spec.jammedPressure);
    c.contacts = r.contacts;
    c.contactsIso = r.contactsIso;
    c.rattlers = r.rattlers;
    c.z = r.z;
    c.energy = r.potentialEnergy;
    c.pressure = r.pressure;
    c.phi = r.phi;
    c.forceBalance = r.gradient;
    c.status = r.status;
    const StrainSensitivity<Real> s = strainSensitivity(p, spec.strain);
    c.stress = s.stress;
    c.modulus = s.modulus;
    c.stressRate = s.stressRate;
    c.pressureRate = s.pressureRate;
    c.box = p.box;
    c.eta = p.eta;
    c.positions = p.positions;
    return c;
}

/// p at a change at phi* below the state r, extrapolated back along the compression path
/// (dp/dphi = B / phi): exact to first order when no other change lies in between, and zero at
/// the jamming onset, where p starts from zero.
template <class Real>
double pressureAt(const StateRecord<Real>& r, double phiStar) {
    const double slope = static_cast<double>(r.modulus / r.phi);
    const double back = static_cast<double>(r.phi) - phiStar;
    return std::max(0.0,
                    static_cast<double>(r.pressure) - (std::isfinite(slope) ? slope * back : 0.0));
}

} // namespace

template <class Real>
ColumnResult<Real> runColumn(const ColumnTask<Real>& task, const std::atomic<bool>* cancel) {
    const auto began = std::chrono::steady_clock::now();
    const LandscapeSpec& spec = task.spec;
    ColumnResult<Real> out;
    out.index = task.index;
    QuasistaticProtocol<Real> compression(task.start, compressionProtocolSpec(spec, cancel));
    out.minimizations = 1;
    RunSettings run;
    run.step = spec.phiAxis.step;
    run.refine = spec.refine;
    run.cancel = cancel;
    NetworkPtr current = share(nullptr, compression.record().contactSet);
    for (int k = 0; k < spec.phiAxis.count; ++k) {
        run.target = spec.phiAxis.value(k);
        const RunResult<Real> r = runStrain(compression, run);
        out.minimizations += r.minimizations;
        if (r.cancelled || stopped(cancel))
            return out;
        const std::size_t firstEvent = out.events.size();
        for (const ContactChange& change : r.events) {
            ColumnEvent e{change, k, current, nullptr, 0};
            e.change.stepIndex = k;
            current = e.after = share(current, applyChange(*current, change));
            out.events.push_back(std::move(e));
        }
        if (!r.stopReason.empty()) {
            out.stopReason = "phi = " + std::to_string(run.target) + ": " + r.stopReason;
            break;
        }
        // The events chain from one bracket to the next, so the last one ends in this network.
        current = share(current, compression.record().contactSet);
        out.cells.push_back(describeCell(compression.state(), compression.record(), current, spec));
        for (std::size_t e = firstEvent; e < out.events.size(); ++e)
            out.events[e].pressure = pressureAt(compression.record(), out.events[e].change.strain);
    }
    out.cells.resize(spec.phiAxis.count); // cells after a failure stay not computed
    out.finished = true;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return out;
}

template ColumnResult<double> runColumn(const ColumnTask<double>&, const std::atomic<bool>*);
template ColumnResult<long double> runColumn(const ColumnTask<long double>&,
                                             const std::atomic<bool>*);

} // namespace jamscope
