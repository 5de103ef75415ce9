// jamscope-bench-scaling: how the engine's costs grow with N (issue 10, target 6). One process
// measures one N and prints one JSON object; benchmarks/scaling.py runs a fresh process per N
// (so that the peak memory is that N's alone), fits the exponents and writes the table and the
// plot of docs/benchmarks.md ("Scaling").
//
// Every time is CPU time of the whole process (CLOCK_PROCESS_CPUTIME_ID: all threads, so a
// threaded force call is charged in full), since the machine is shared. Each measurement is
// repeated (--repeat batches) and the lowest batch is reported with the median, in long double
// (the precision of the app and of issue 10's runs), on the benchmark's jammed packing
// (Fixtures.hpp: p = 1e-4, eta = 0.2, alpha = 2, seed 1):
//   force   Interaction::forces, neighbour list built (one call)
//   newton  one Newton step's linear algebra: the contacts, the Hessian assembled and factored
//           (sparse LDL^T in double, refined in long double; the fill-reducing ordering taken
//           over, as a run reuses it per pattern), one solve with the forces
//   respond the motion field dr/dq and the moduli of a factored state (LinearResponse::respond:
//           the affine derivatives and one refined solve), what a state's record adds to its
//           minimization; reported with the others, not in the table's fits
//   state   one quasistatic state of a run (runStrain in simple shear at fixed phi, long double,
//           uniform steps of 1e-6: prediction, minimization, the record with the moduli and the
//           motion field): the median over the run's steps that change no contact
//   event   one located change of the same run (every change located to 1e-9): the CPU time of
//           the steps that had changes, less a state each, per change; the run goes on until it
//           has --events changes and 8 steps without any
// Peak memory: VmHWM of /proc/self/status (and getrusage's ru_maxrss) when the process ends.
//
// --tiled: the packing is the 2 x 2 tiling of the N/4 one (for the force call, the Newton step and
// the response at a size whose generation takes too long).
// Usage: jamscope-bench-scaling N [--tiled] [--repeat R] [--events E] [--only
// force,newton,respond,state,event]
//        jamscope-bench-scaling N --generate      (make and keep the packing, measure nothing)
// JAMSCOPE_BENCH_FIXTURES=DIR keeps the generated packings (Fixtures.hpp); without it every
// process generates its own.
#include "Fixtures.hpp"
#include "minimization/LinearResponse.hpp"
#include "protocols/QuasistaticProtocol.hpp"
#include "protocols/StrainRun.hpp"
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <vector>

using namespace jamscope;
using Real = long double;

namespace {

double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Stats {
    double best = 0, median = 0;
    int samples = 0;
};

Stats statsOf(std::vector<double> v) {
    Stats s;
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    s.best = v.front();
    s.median = v[v.size() / 2];
    s.samples = static_cast<int>(v.size());
    return s;
}

/// Seconds per call of f: batches of at least `batch` CPU seconds, `repeat` of them.
template <class F>
Stats perCall(int repeat, double batch, F&& f) {
    std::vector<double> t;
    for (int k = 0; k < repeat; ++k) {
        long calls = 0;
        const double t0 = cpuSeconds();
        double dt = 0;
        do {
            f();
            ++calls;
            dt = cpuSeconds() - t0;
        } while (dt < batch);
        t.push_back(dt / double(calls));
    }
    return statsOf(t);
}

ProtocolSpec shear() {
    ProtocolSpec spec;
    spec.protocol = Protocol::Shear;
    spec.ensemble = Ensemble::FixedPhi;
    spec.minimizer.tolerance = 1e-14;
    return spec;
}

Stats forceCall(const Packing<Real>& p, int repeat) {
    Interaction<Real> interaction;
    Vector<Real> f;
    interaction.forces(p, f); // the neighbour list
    return perCall(repeat, 0.3, [&] { interaction.forces(p, f); });
}

Stats newtonStep(const Packing<Real>& p, int repeat) {
    Interaction<Real> interaction;
    Vector<Real> f;
    interaction.forces(p, f);
    const LinearResponse<Real> first(p, ContactNetwork<Real>(p.size(), interaction.contacts(p)));
    Real checksum = 0;
    const Stats s = perCall(repeat, 0.5, [&] {
        const ContactNetwork<Real> network(p.size(), interaction.contacts(p));
        const LinearResponse<Real> response(p, network, Ensemble::FixedPhi, &first);
        checksum += response.solve(f).norm();
    });
    if (!(checksum >= 0))
        std::fprintf(stderr, "[newton] the solve gave NaN\n");
    return s;
}

Stats respondCall(const Packing<Real>& p, int repeat) {
    Interaction<Real> interaction;
    const LinearResponse<Real> response(p, ContactNetwork<Real>(p.size(), interaction.contacts(p)));
    Real checksum = 0;
    const Stats s =
        perCall(repeat, 0.3, [&] { checksum += response.respond(Strain::Shear).total; });
    if (!(checksum == checksum))
        std::fprintf(stderr, "[respond] NaN modulus\n");
    return s;
}

/// A run (runStrain, uniform steps of 1e-6, every change located to 1e-9), each accepted step
/// timed from the one before: steps without a change give the cost of a state (their median);
/// the steps with changes, less that, give the cost of locating them.
struct RunStats {
    Stats state;
    double perEvent = 0, cpu = 0;
    long steps = 0, minimizations = 0;
    int events = 0;
};

RunStats steppedRun(const Packing<Real>& p, int wantedEvents, int wantedStates) {
    QuasistaticProtocol<Real> protocol(p, shear());
    std::atomic<bool> stop{false};
    RunSettings run;
    run.target = 1; // far: the run is stopped once it has what it measures
    run.step = 1e-6;
    run.refine = 1e-9;
    run.maxSteps = 20000;
    run.cancel = &stop;
    RunCallbacks<Real> cb;
    cb.keepStates = false;
    int events = 0, pending = 0;
    std::vector<double> plain, withEvents;
    std::vector<int> eventsOf;
    double last = cpuSeconds();
    const double t0 = last;
    cb.onEvent = [&](const ContactChange&) { ++pending; };
    cb.onStep = [&](const StateRecord<Real>&, const Packing<Real>&) {
        const double now = cpuSeconds();
        if (pending == 0) {
            plain.push_back(now - last);
        } else {
            withEvents.push_back(now - last);
            eventsOf.push_back(pending);
            events += pending;
        }
        pending = 0;
        last = now;
        // At least this many of each, and 2 s of CPU for the states if they are fast.
        if (events >= wantedEvents && static_cast<int>(plain.size()) >= wantedStates &&
            (now - t0 > 2 || static_cast<int>(plain.size()) >= 50 * wantedStates))
            stop.store(true);
    };
    const RunResult<Real> r = runStrain(protocol, run, cb);
    RunStats out;
    out.cpu = cpuSeconds() - t0;
    out.steps = r.steps;
    out.minimizations = r.minimizations;
    out.state = statsOf(plain);
    out.events = events;
    double extra = 0;
    for (std::size_t k = 0; k < withEvents.size(); ++k)
        extra += withEvents[k] - out.state.median;
    if (events > 0)
        out.perEvent = std::max(0.0, extra) / events;
    return out;
}

/// The 2 x 2 tiling of a packing in an unsheared box: the same contacts and forces four times,
/// in force balance, for a size whose generation takes too long (not for states and events,
/// whose changes it would repeat four times).
Packing<Real> tiled(const Packing<Real>& p) {
    Packing<Real> q = p;
    const int n = p.size();
    q.box.Lx = 2 * p.box.Lx;
    q.box.Ly = 2 * p.box.Ly;
    q.positions.resize(8 * n);
    q.delta.resize(4 * n);
    for (int t = 0; t < 4; ++t)
        for (int i = 0; i < n; ++i) {
            q.positions[2 * (t * n + i)] = p.positions[2 * i] + (t % 2) * p.box.Lx;
            q.positions[2 * (t * n + i) + 1] = p.positions[2 * i + 1] + (t / 2) * p.box.Ly;
            q.delta[t * n + i] = p.delta[i];
        }
    q.validate();
    return q;
}

long statusKb(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key, 0) == 0)
            return std::atol(line.c_str() + std::strlen(key));
    return -1;
}

std::string json(const char* name, const Stats& s) {
    std::ostringstream o;
    o.precision(6);
    o << "\"" << name << "\": {\"best\": " << s.best << ", \"median\": " << s.median
      << ", \"samples\": " << s.samples << "}";
    return o.str();
}

std::set<std::string> parts(const std::string& list) {
    std::set<std::string> out;
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ','))
        out.insert(item);
    return out;
}

int usage() {
    std::fprintf(stderr,
                 "usage: jamscope-bench-scaling N [--generate] [--tiled] [--repeat R] [--events E] "
                 "[--only force,newton,respond,state,event]\n");
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2)
        return usage();
    const int n = std::atoi(argv[1]);
    if (n < 2 || n > 1000000)
        return usage();
    int repeat = 5, wanted = 4;
    bool generateOnly = false, tile = false;
    std::set<std::string> only = parts("force,newton,respond,state,event");
    for (int k = 2; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--generate")
            generateOnly = true;
        else if (a == "--tiled")
            tile = true;
        else if (a == "--repeat" && k + 1 < argc)
            repeat = std::max(1, std::atoi(argv[++k]));
        else if (a == "--events" && k + 1 < argc)
            wanted = std::max(1, std::atoi(argv[++k]));
        else if (a == "--only" && k + 1 < argc)
            only = parts(argv[++k]);
        else
            return usage();
    }
    if (tile && (n % 4 != 0 || bench::jammed<double>(n / 4).box.gamma != 0))
        return usage();
    if (generateOnly) {
        bench::jammed<double>(tile ? n / 4 : n);
        return 0;
    }
    const Packing<Real> p = tile ? tiled(bench::jammed<Real>(n / 4)) : bench::jammed<Real>(n);
    std::ostringstream out;
    out.precision(6);
    out << "{\"n\": " << n << ", \"precision\": \"long double\", \"tiled\": " << tile;
    if (only.count("force"))
        out << ", " << json("force", forceCall(p, repeat));
    if (only.count("newton"))
        out << ", " << json("newton", newtonStep(p, repeat));
    if (only.count("respond"))
        out << ", " << json("respond", respondCall(p, repeat));
    if (only.count("state") || only.count("event")) {
        const RunStats r = steppedRun(p, wanted, 8);
        out << ", " << json("state", r.state);
        out << ", \"event\": {\"per_event\": " << r.perEvent << ", \"run_cpu\": " << r.cpu
            << ", \"steps\": " << r.steps << ", \"events\": " << r.events
            << ", \"minimizations\": " << r.minimizations << "}";
    }
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    out << ", \"vmhwm_kb\": " << statusKb("VmHWM:") << ", \"maxrss_kb\": " << u.ru_maxrss << "}";
    std::printf("%s\n", out.str().c_str());
    return 0;
}
