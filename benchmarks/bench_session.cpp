// jamscope-bench-session: what a Step of the app costs against a step of a Run. The app's Step is
// one Session::advance of one step; a Run is one advance of many. CPU time per accepted step of K
// Steps and of one Run of K steps, from the same packing (shear at fixed phi, long double, every
// change located to 1e-9), with the changes found (docs/benchmarks.md, "Large N in the app").
//
// Usage: jamscope-bench-session PACKING K STEP
// e.g. jamscope-bench-session /tmp/jamscope-scaling/jammed-p1e-4-eta0.2-alpha2-seed1-N1024.h5 10
// 1e-5
#include "io/PackingFile.hpp"
#include "session/Session.hpp"
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>

using namespace jamscope;

namespace {

double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4 || std::atoi(argv[2]) < 1 || !(std::atof(argv[3]) > 0)) {
        std::fprintf(stderr, "usage: jamscope-bench-session PACKING K STEP\n");
        return 2;
    }
    try {
        const Packing<long double> p = readPacking<long double>(argv[1]);
        const int k = std::atoi(argv[2]);
        const double step = std::atof(argv[3]);
        SessionSettings s;
        s.spec.protocol = Protocol::Shear;
        s.spec.ensemble = Ensemble::FixedPhi;
        s.spec.minimizer.tolerance = paperTolerance(Ensemble::FixedPhi);
        s.step = step;
        std::atomic<bool> cancel{false}; // as the app's worker: one flag for every command
        for (const bool steps : {true, false}) {
            auto session = Session::create(p, s);
            int changes = 0;
            const auto count = [&](FramePtr f) { changes += static_cast<int>(f->events.size()); };
            const double t0 = cpuSeconds();
            if (steps)
                for (int j = 0; j < k; ++j)
                    session->advance(session->strain() + step, &cancel, count);
            else
                session->advance(session->strain() + k * step * (1 - 1e-9), &cancel, count);
            std::printf("%s: N = %d, %d steps of %g, %d changes, %.3f s CPU per step\n",
                        steps ? "Step" : "Run ", p.size(), k, step, changes,
                        (cpuSeconds() - t0) / k);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "jamscope-bench-session: %s\n", e.what());
        return 2;
    }
    return 0;
}
