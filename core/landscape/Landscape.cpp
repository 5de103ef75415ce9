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
int Landscape<Real>::finishedSeams() const {
    int n = 0;
    for (const auto& s : seams)
        n += s.finished ? 1 : 0;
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

template <class Real>
SeamTask<Real> seamTask(const Landscape<Real>& ls, int index) {
    SeamTask<Real> t;
    t.index = index;
    t.spec = ls.spec;
    const ColumnResult<Real>& a = ls.columns[index];
    const ColumnResult<Real>& b = ls.columns[index + 1];
    for (int k = 0; k < ls.spec.phiAxis.count; ++k) {
        const LandscapeCell<Real>& ca = a.cells[k];
        const LandscapeCell<Real>& cb = b.cells[k];
        if (!ca.computed || !cb.computed || (!ca.jammed && !cb.jammed))
            continue;
        if (ca.jammed == cb.jammed && *ca.network == *cb.network)
            continue;
        t.rows.push_back(k);
        t.left.push_back(ls.cellPacking(index, k));
        t.right.push_back(ls.cellPacking(index + 1, k));
        t.leftJammed.push_back(ca.jammed);
        t.rightJammed.push_back(cb.jammed);
    }
    return t;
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
    ls.seams.resize(spec.strainAxis.count - 1);
    for (int j = 0; j + 1 < spec.strainAxis.count; ++j)
        ls.seams[j].index = j;
    return ls;
}

namespace {

/// Runs run(k) for every index in todo on the pool and stores each finished result under one lock.
template <class Real, class Result, class Run, class Store>
void runTasks(const std::vector<int>& todo, const ComputeSettings<Real>& settings, Run run,
              Store store) {
    std::mutex lock;
    parallelFor(
        static_cast<int>(todo.size()), settings.threads,
        [&](int k) {
            Result result = run(todo[k]);
            if (!result.finished)
                return;
            const std::lock_guard<std::mutex> hold(lock);
            store(std::move(result));
        },
        [&] { return settings.cancel && settings.cancel->load(); });
}

} // namespace

template <class Real>
void computeLandscape(Landscape<Real>& ls, const ComputeSettings<Real>& settings) {
    std::vector<int> columns, seams;
    for (const auto& c : ls.columns)
        if (!c.finished)
            columns.push_back(c.index);
    runTasks<Real, ColumnResult<Real>>(
        columns, settings, [&](int j) { return runColumn(ls.task(j), settings.cancel); },
        [&](ColumnResult<Real> r) {
            const int j = r.index;
            ls.columns[j] = std::move(r);
            if (settings.onColumn)
                settings.onColumn(ls, ls.columns[j]);
        });
    for (const auto& s : ls.seams)
        if (!s.finished && ls.columns[s.index].finished && ls.columns[s.index + 1].finished)
            seams.push_back(s.index);
    // Each seam task is built before the pool starts: the columns do not change any more.
    std::vector<SeamTask<Real>> tasks(ls.seams.size());
    for (int j : seams)
        tasks[j] = seamTask(ls, j);
    runTasks<Real, SeamResult>(
        seams, settings, [&](int j) { return runSeam(tasks[j], settings.cancel); },
        [&](SeamResult r) {
            const int j = r.index;
            ls.seams[j] = std::move(r);
            if (settings.onSeam)
                settings.onSeam(ls, ls.seams[j]);
        });
}

template struct Landscape<double>;
template struct Landscape<long double>;
template Landscape<double> prepareLandscape(const LandscapeSpec&, const Packing<double>&,
                                            const std::atomic<bool>*);
template Landscape<long double> prepareLandscape(const LandscapeSpec&, const Packing<long double>&,
                                                 const std::atomic<bool>*);
template SeamTask<double> seamTask(const Landscape<double>&, int);
template SeamTask<long double> seamTask(const Landscape<long double>&, int);
template void computeLandscape(Landscape<double>&, const ComputeSettings<double>&);
template void computeLandscape(Landscape<long double>&, const ComputeSettings<long double>&);

} // namespace jamscope
