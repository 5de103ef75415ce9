#include "landscape/Landscape.hpp"
#include "Error.hpp"
#include "landscape/ParallelFor.hpp"
#include "protocols/StrainRun.hpp"
#include <mutex>

namespace jamscope {

template <class Real>
int Landscape<Real>::finishedColumns() const {
    int n = 0;
    for (const auto& c : columns)
        n += c.finished ? 1 : 0;
    return n;
}

template <class Real>
Packing<Real> Landscape<Real>::cellPacking(int column, int row) const {
    const LandscapeCell<Real>& c = cell(column, row);
    Packing<Real> p = source;
    p.box = c.box;
    p.eta = c.eta;
    p.positions = c.positions;
    return p;
}

namespace {

/// Runs the protocol to target in steps of step; BadInput with `what` if it cannot get there.
template <class Real>
void advance(QuasistaticProtocol<Real>& protocol, double target, double step, double refine,
             const std::atomic<bool>* cancel, const std::string& what) {
    RunSettings run;
    run.target = target;
    run.step = step;
    run.refine = refine;
    run.cancel = cancel;
    const RunResult<Real> r = runStrain(protocol, run);
    if (r.cancelled || (cancel && cancel->load()))
        throw Cancelled("cancelled while " + what);
    if (!r.stopReason.empty())
        throw BadInput("cannot " + what + ": " + r.stopReason);
}

} // namespace

template <class Real>
Landscape<Real> prepareLandscape(const LandscapeSpec& spec, const Packing<Real>& source,
                                 const std::atomic<bool>* cancel) {
    spec.validate();
    source.validate();
    Landscape<Real> ls;
    ls.spec = spec;
    ls.source = source;
    QuasistaticProtocol<Real> compression(source, compressionProtocolSpec(spec, cancel));
    advance(compression, spec.below, spec.approachStep, spec.refine, cancel,
            "bring the source packing to phi = " + std::to_string(spec.below));
    QuasistaticProtocol<Real> strain(compression.state(), strainProtocolSpec(spec, cancel));
    const std::string name = strainName(spec.strain);
    for (int j = 0; j < spec.strainAxis.count; ++j) {
        const double q = spec.strainAxis.value(j);
        advance(strain, q, spec.strainAxis.step, spec.refine, cancel,
                "strain the packing to " + name + " = " + std::to_string(q) +
                    " at phi = " + std::to_string(spec.below));
        ls.starts.push_back(strain.state());
    }
    ls.columns.resize(spec.strainAxis.count);
    for (int j = 0; j < spec.strainAxis.count; ++j)
        ls.columns[j].index = j;
    return ls;
}

template <class Real>
void computeLandscape(Landscape<Real>& landscape, const ComputeSettings<Real>& settings) {
    std::vector<int> todo;
    for (const auto& c : landscape.columns)
        if (!c.finished)
            todo.push_back(c.index);
    std::mutex store;
    auto cancelled = [&] { return settings.cancel && settings.cancel->load(); };
    parallelFor(
        static_cast<int>(todo.size()), settings.threads,
        [&](int k) {
            ColumnResult<Real> result = runColumn(landscape.task(todo[k]), settings.cancel);
            if (!result.finished)
                return;
            const std::lock_guard<std::mutex> lock(store);
            landscape.columns[result.index] = std::move(result);
            if (settings.onColumn)
                settings.onColumn(landscape, landscape.columns[todo[k]]);
        },
        cancelled);
}

template struct Landscape<double>;
template struct Landscape<long double>;
template Landscape<double> prepareLandscape(const LandscapeSpec&, const Packing<double>&,
                                            const std::atomic<bool>*);
template Landscape<long double> prepareLandscape(const LandscapeSpec&, const Packing<long double>&,
                                                 const std::atomic<bool>*);
template void computeLandscape(Landscape<double>&, const ComputeSettings<double>&);
template void computeLandscape(Landscape<long double>&, const ComputeSettings<long double>&);

} // namespace jamscope
