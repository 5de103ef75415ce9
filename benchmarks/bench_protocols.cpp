// jamscope-bench-protocols: run time of adaptive + refined stepping against uniform stepping at
// several step sizes, and the error of the located event strains against the most refined run
// (uniform steps of 1e-5, brackets of 1e-12). A small harness rather than Google Benchmark: each
// configuration is one deterministic run whose accuracy matters as much as its time.
//
// Usage: jamscope-bench-protocols [--quick]   (prints a Markdown table)
//        jamscope-bench-protocols --state-cost FILE [STEPS]
// The second form prices one quasistatic state of the packing in FILE (shear steps of 1e-5 at
// fixed phi and at fixed p, long double, no event expected) in units of one sparse factorization
// of its backbone Hessian as the linear response does it (AMD ordering, double LDL^T), with the
// parts of that factorization (ordering, symbolic analysis, numeric factorization) timed apart.
// CPU time (std::clock), so that other jobs on the machine do not count.
#include "generation/JammingGenerator.hpp"
#include "io/PackingFile.hpp"
#include "protocols/Preset.hpp"
#include "protocols/StrainRun.hpp"
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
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

double cpuSeconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// CPU seconds per call of f, over enough calls to take a tenth of a second.
template <class F>
double perCall(F&& f) {
    int calls = 0;
    const double t0 = cpuSeconds();
    double t = t0;
    do {
        f();
        ++calls;
        t = cpuSeconds();
    } while (t - t0 < 0.1);
    return (t - t0) / calls;
}

// The backbone Hessian of a state as the linear response factors it: rattlers and the first
// backbone disk (the two translations) left out, upper triangle in double.
SparseMatrix<double> backboneHessian(const Packing<Real>& p) {
    const ContactNetwork<Real> network(p.size(), Interaction<Real>().contacts(p));
    const SparseMatrix<Real> h = hessianOf(network.backbone(), p.alpha, p.size());
    std::vector<int> index(2 * p.size(), -1);
    int m = 0;
    bool held = false;
    for (int i = 0; i < p.size(); ++i) {
        if (network.isRattler(i))
            continue;
        if (held) {
            index[2 * i] = m++;
            index[2 * i + 1] = m++;
        }
        held = true;
    }
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < h.outerSize(); ++k)
        for (SparseMatrix<Real>::InnerIterator it(h, k); it; ++it)
            if (index[it.row()] >= 0 && index[it.col()] >= 0 && it.row() <= it.col())
                t.emplace_back(index[it.row()], index[it.col()], static_cast<double>(it.value()));
    SparseMatrix<double> upper(m, m);
    upper.setFromTriplets(t.begin(), t.end());
    return upper;
}

int stateCost(const std::string& file, int steps) {
    const Packing<Real> packing = readPacking<Real>(file);
    // One factorization and its parts, on the initial state's Hessian.
    const SparseMatrix<double> h = backboneHessian(packing);
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
    const double amd = perCall([&] { Eigen::AMDOrdering<int>()(h, pinv); });
    SparseMatrix<double> permuted(h.rows(), h.cols());
    permuted.selfadjointView<Eigen::Upper>() = h.selfadjointView<Eigen::Upper>().twistedBy(
        Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>(pinv.inverse()));
    permuted = SparseMatrix<double>(SparseMatrix<double>(permuted.transpose()).transpose());
    Eigen::SimplicialLDLT<SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt;
    const double symbolic = perCall([&] { ldlt.analyzePattern(permuted); });
    const double numeric = perCall([&] { ldlt.factorize(permuted); });
    // The same in long double (x87), as the baseline factored every Hessian.
    const SparseMatrix<Real> permutedLong = permuted.cast<Real>();
    Eigen::SimplicialLDLT<SparseMatrix<Real>, Eigen::Upper, Eigen::NaturalOrdering<int>> ldltLong;
    ldltLong.analyzePattern(permutedLong);
    const double numericLong = perCall([&] { ldltLong.factorize(permutedLong); });
    std::printf("backbone Hessian: %ld x %ld, %ld nonzeros in the upper triangle, %ld in L\n\n",
                static_cast<long>(h.rows()), static_cast<long>(h.cols()),
                static_cast<long>(h.nonZeros()),
                static_cast<long>(ldlt.matrixL().nestedExpression().nonZeros()));
    std::printf("| part | CPU ms | in numeric factorizations |\n|---|---|---|\n");
    std::printf("| AMD ordering | %.3f | %.2f |\n", 1e3 * amd, amd / numeric);
    std::printf("| symbolic analysis | %.3f | %.2f |\n", 1e3 * symbolic, symbolic / numeric);
    std::printf("| numeric factorization (double LDL^T) | %.3f | 1 |\n", 1e3 * numeric);
    std::printf("| numeric factorization (long double LDL^T) | %.3f | %.2f |\n\n",
                1e3 * numericLong, numericLong / numeric);
    std::printf("| ensemble | states | CPU ms per state | in numeric factorizations |\n"
                "|---|---|---|---|\n");
    for (const Ensemble e : {Ensemble::FixedPhi, Ensemble::FixedPressure}) {
        ProtocolSpec spec;
        spec.protocol = Protocol::Shear;
        spec.ensemble = e;
        if (e == Ensemble::FixedPressure) {
            const auto contacts = Interaction<Real>().contacts(packing);
            spec.targetPressure =
                static_cast<double>(virialPressure(contacts, packing.alpha, packing.box.area()));
        }
        spec.minimizer.tolerance = paperTolerance(e);
        QuasistaticProtocol<Real> protocol(packing, spec);
        const std::string network = protocol.record().network;
        const double t0 = cpuSeconds();
        for (int k = 0; k < steps; ++k)
            protocol.step(1e-5);
        const double perState = (cpuSeconds() - t0) / steps;
        std::printf("| %s | %d%s | %.2f | %.1f |\n", toString(e).c_str(), steps,
                    protocol.record().network == network ? "" : " (the network changed)",
                    1e3 * perState, perState / numeric);
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc > 2 && std::strcmp(argv[1], "--state-cost") == 0)
        return stateCost(argv[2], argc > 3 ? std::atoi(argv[3]) : 10);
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
