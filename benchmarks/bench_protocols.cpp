// jamscope-bench-protocols: run time of adaptive + refined stepping against uniform stepping at
// several step sizes, and the error of the located event strains against the most refined run
// (uniform steps of 1e-5, brackets of 1e-12). A small harness rather than Google Benchmark: each
// configuration is one deterministic run whose accuracy matters as much as its time.
//
// Usage: jamscope-bench-protocols [--quick]   (prints a Markdown table)
#include "generation/JammingGenerator.hpp"
#include "protocols/Preset.hpp"
#include "protocols/StrainRun.hpp"
#include "io/PackingFile.hpp"
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace jamscope;
using Real = long double;

namespace {

struct Case {
    std::string name;
    Packing<Real> packing;
    ProtocolSpec spec;
    double to;
};

struct Outcome {
    double seconds = 0;
    long minimizations = 0;
    std::vector<ContactChange> events;
};

Outcome runOnce(const Case& c, double step, bool adaptive, double refine) {
    QuasistaticProtocol<Real> protocol(c.packing, c.spec);
    RunSettings r;
    r.target = c.to;
    r.step = step;
    r.adaptive = adaptive;
    r.refine = refine;
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult<Real> result = runStrain(protocol, r);
    Outcome o;
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    o.minimizations = result.minimizations;
    o.events = result.events;
    return o;
}

// Events match when they change the same contacts in the same order; the error is the largest
// strain difference over matched events.
void compare(const Outcome& o, const Outcome& ref, int& matched, double& worst) {
    matched = 0;
    worst = 0;
    std::size_t k = 0;
    for (const auto& e : ref.events) {
        while (k < o.events.size() &&
               !(o.events[k].added == e.added && o.events[k].removed == e.removed))
            ++k;
        if (k == o.events.size())
            break;
        worst = std::max(worst, std::abs(o.events[k].strain - e.strain));
        ++matched;
        ++k;
    }
}

Case presetCase(const std::string& name) {
    const Preset p = loadPreset(name);
    Case c{name + " (preset)", readPacking<Real>(p.packingPath), {}, p.to};
    c.spec.protocol = p.protocol;
    c.spec.ensemble = p.ensemble;
    c.spec.targetPressure = p.pressure;
    c.spec.minimizer.tolerance = paperTolerance(p.ensemble);
    return c;
}

Case disorderedCase() {
    JammingSpec s;
    s.n = 64;
    s.pressure = 1e-4;
    s.seed = 1;
    Case c{"N = 64 disordered, shear at fixed phi", generateJammed<Real>(s).packing, {}, 0.01};
    c.spec.protocol = Protocol::Shear;
    return c;
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    std::vector<Case> cases{presetCase("gamma-pressure"), disorderedCase()};
    std::printf("| system | stepping | run time (s) | minimizations | events found / reference | "
                "max error of q* |\n|---|---|---|---|---|---|\n");
    for (const Case& c : cases) {
        const Outcome ref = runOnce(c, 1e-5, false, 1e-12);
        std::printf(
            "| %s | uniform 1e-5, refine 1e-12 (reference) | %.2f | %ld | %zu / %zu | - |\n",
            c.name.c_str(), ref.seconds, ref.minimizations, ref.events.size(), ref.events.size());
        struct Config {
            const char* label;
            double step;
            bool adaptive;
            double refine;
        };
        std::vector<Config> configs{{"uniform 1e-3", 1e-3, false, 1e-9},
                                    {"uniform 1e-4", 1e-4, false, 1e-9},
                                    {"adaptive from 1e-4", 1e-4, true, 1e-9},
                                    {"uniform 1e-3", 1e-3, false, 1e-12},
                                    {"adaptive from 1e-4", 1e-4, true, 1e-12}};
        if (!quick)
            configs.insert(configs.begin() + 2, Config{"uniform 1e-5", 1e-5, false, 1e-9});
        for (const Config& k : configs) {
            const Outcome o = runOnce(c, k.step, k.adaptive, k.refine);
            int matched = 0;
            double worst = 0;
            compare(o, ref, matched, worst);
            std::printf("| %s | %s, refine %.0e | %.2f | %ld | %d / %zu (of %zu found) | %.1e |\n",
                        c.name.c_str(), k.label, k.refine, o.seconds, o.minimizations, matched,
                        ref.events.size(), o.events.size(), worst);
        }
    }
    return 0;
}
