// jamscope-bench: run time against the force balance reached (docs/benchmarks.md). Each
// benchmark times one operation of the engine and reports as counters the sum_i |f_i| it reached,
// the rounding floor N L eps / 2, the FIRE and Newton steps and whether it converged; the label
// is the MinimizationStatus. Fixture set-up (Fixtures.hpp) happens outside the timed loops.
#include "Fixtures.hpp"
#include <benchmark/benchmark.h>

using namespace jamscope;
using namespace jamscope::bench;

namespace {

template <class Real>
void count(benchmark::State& state, const Packing<Real>& p, double sumF, long fireSteps = 0,
           int newtonSteps = 0) {
    state.counters["sum_f"] = sumF;
    state.counters["floor"] = forceBalanceFloor(p);
    state.counters["fire"] = static_cast<double>(fireSteps);
    state.counters["newton"] = newtonSteps;
}

template <class Real>
void count(benchmark::State& state, const Packing<Real>& p, const MinimizationReport& r) {
    count(state, p, r.forceBalance, r.fireSteps, r.newtonSteps);
    state.counters["converged"] = r.converged();
    state.SetLabel(toString(r.status));
}

/// One force call on the jammed packing, neighbour list already built (rebuild = false) or
/// rebuilt by findPairs in every call (rebuild = true).
template <class Real, bool rebuild>
void BM_Forces(benchmark::State& state) {
    const Packing<Real>& p = jammed<Real>(static_cast<int>(state.range(0)));
    Interaction<Real> interaction;
    Vector<Real> f;
    interaction.forces(p, f);
    for (auto _ : state) {
        if constexpr (rebuild)
            interaction.neighbors().invalidate();
        benchmark::DoNotOptimize(interaction.forces(p, f));
    }
    count(state, p, static_cast<double>(forceBalance(f)));
}

/// Runs `run` on a fresh copy of `start` (copy not timed) with a fresh Interaction (timed: the
/// first neighbour-list build is part of a minimization).
template <class Real, class Run>
void minimization(benchmark::State& state, const Packing<Real>& start, Run run) {
    Packing<Real> p;
    MinimizationReport r;
    for (auto _ : state) {
        state.PauseTiming();
        p = start;
        state.ResumeTiming();
        Interaction<Real> interaction;
        r = run(p, interaction);
    }
    count(state, p, r);
}

/// FIRE alone from the perturbed jammed state to sum_i |f_i| < 1e-10 N.
template <class Real>
void BM_Fire(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    minimization(state, perturbed<Real>(n), [n](Packing<Real>& p, Interaction<Real>& i) {
        return FireMinimizer<Real>().run(p, i, kFireTolerance * n, kMaxFireSteps);
    });
}

/// The Newton polish alone from a FIRE state at sum_i |f_i| < 1e-7 N (the hand-over of
/// minimize(), or, with fromFireEnd, 1e-10 N) to 1e-14 or the floor.
template <class Real, bool fromFireEnd>
void BM_Newton(benchmark::State& state) {
    const MinimizerSettings s;
    const int n = static_cast<int>(state.range(0));
    minimization(state, fromFireEnd ? fireEnd<Real>(n) : fireState<Real>(n),
                 [&s](Packing<Real>& p, Interaction<Real>& i) {
                     return NewtonPolish<Real>().run(p, i, kPaperTolerance, s.maxNewtonSteps);
                 });
}

/// minimize() (FIRE, then Newton) from the perturbed state to the paper's 1e-14.
template <class Real>
void BM_Minimize(benchmark::State& state) {
    MinimizerSettings s;
    s.tolerance = kPaperTolerance;
    minimization(state, perturbed<Real>(static_cast<int>(state.range(0))),
                 [&s](Packing<Real>& p, Interaction<Real>& i) { return minimize(p, i, s); });
}

/// The precision floor (DESIGN.md section 2): minimize() with tolerance 0 from the FIRE state
/// runs until sum_i |f_i| stops improving.
template <class Real>
void BM_Floor(benchmark::State& state) {
    MinimizerSettings s;
    s.tolerance = 0;
    minimization(state, fireState<Real>(static_cast<int>(state.range(0))),
                 [&s](Packing<Real>& p, Interaction<Real>& i) { return minimize(p, i, s); });
}

template <class Bench>
void sizes(Bench* b, benchmark::TimeUnit unit) {
    b->ArgName("N")->Arg(64)->Arg(256)->Arg(1024)->Arg(4096)->Unit(unit);
}

} // namespace

int main(int argc, char** argv) {
    using benchmark::RegisterBenchmark;
    const auto us = benchmark::kMicrosecond, ms = benchmark::kMillisecond;
    sizes(RegisterBenchmark("forces/double", BM_Forces<double, false>), us);
    sizes(RegisterBenchmark("forces/long_double", BM_Forces<long double, false>), us);
    sizes(RegisterBenchmark("forces+findPairs/double", BM_Forces<double, true>), us);
    sizes(RegisterBenchmark("forces+findPairs/long_double", BM_Forces<long double, true>), us);
    sizes(RegisterBenchmark("fire/double", BM_Fire<double>), ms);
    sizes(RegisterBenchmark("fire/long_double", BM_Fire<long double>), ms);
    sizes(RegisterBenchmark("newton/double", BM_Newton<double, false>), ms);
    sizes(RegisterBenchmark("newton/long_double", BM_Newton<long double, false>), ms);
    sizes(RegisterBenchmark("newton_from_1e-10N/double", BM_Newton<double, true>), ms);
    sizes(RegisterBenchmark("newton_from_1e-10N/long_double", BM_Newton<long double, true>), ms);
    sizes(RegisterBenchmark("minimize/double", BM_Minimize<double>), ms);
    sizes(RegisterBenchmark("minimize/long_double", BM_Minimize<long double>), ms);
    sizes(RegisterBenchmark("floor/double", BM_Floor<double>), ms);
    sizes(RegisterBenchmark("floor/long_double", BM_Floor<long double>), ms);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
