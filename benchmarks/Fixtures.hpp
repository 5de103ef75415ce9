#pragma once
// Benchmark fixtures: a jammed packing per N (p = 1e-4, eta = 0.2, alpha = 2, fixed seed), made
// once per process and cached, since generation at N = 4096 takes a minute or more. The
// long-double fixture is the double one converted and polished again in long double. From it
// derive a perturbed state (fixed-seed displacements, the same numbers in both types) and FIRE
// states at the Newton hand-over level sum_i |f_i| < 1e-7 N and at 1e-10 N.
#include "minimization/FireMinimizer.hpp"
#include "generation/JammingGenerator.hpp"
#include "minimization/Minimizer.hpp"
#include "io/PackingFile.hpp"
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <type_traits>

namespace jamscope::bench {

constexpr double kPressure = 1e-4;
constexpr double kPerturbation = 1e-3;    ///< amplitude of each displacement component
constexpr double kFireTolerance = 1e-10;  ///< per disk: FIRE alone stops at sum|f| < 1e-10 N
constexpr double kHandOver = 1e-7;        ///< per disk: FIRE state handed to the Newton polish
constexpr double kPaperTolerance = 1e-14; ///< the paper's sum_i |f_i|
constexpr long kMaxFireSteps = 2000000;

inline const char* name(double) {
    return "double";
}
inline const char* name(long double) {
    return "long double";
}

/// Runs make() once per N and keeps the result; logs the set-up time to stderr. Every caller
/// passes its own lambda type, so every caller has its own cache.
template <class Real, class Make>
const Packing<Real>& cached(const char* what, int n, Make make) {
    static std::map<int, Packing<Real>> cache;
    auto it = cache.find(n);
    if (it == cache.end()) {
        const auto t0 = std::chrono::steady_clock::now();
        it = cache.emplace(n, make()).first;
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "[fixture] %s N=%d %s: %.1f s\n", what, n, name(Real()), s);
    }
    return it->second;
}

inline void logReport(const char* what, int n, const MinimizationReport& r) {
    std::fprintf(stderr, "[fixture] %s N=%d: %s, sum|f| = %.3g, %ld FIRE + %d Newton steps\n", what,
                 n, toString(r.status).c_str(), r.forceBalance, r.fireSteps, r.newtonSteps);
}

/// generateJammed at N, or, if the environment variable JAMSCOPE_BENCH_FIXTURES names a
/// directory, the packing kept there by an earlier run (H5MD, bit-exact; delete the files when
/// the generator changes).
inline Packing<double> generated(int n) {
    const char* dir = std::getenv("JAMSCOPE_BENCH_FIXTURES");
    const std::string path =
        dir ? std::string(dir) + "/jammed-p1e-4-eta0.2-alpha2-seed1-N" + std::to_string(n) + ".h5"
            : "";
    if (dir && std::ifstream(path))
        return readPacking<double>(path);
    JammingSpec spec;
    spec.n = n;
    spec.pressure = kPressure;
    spec.eta = 0.2;
    spec.alpha = 2;
    spec.seed = 1;
    // Progress to stderr every 10 s: generation at N = 4096 takes a minute or more.
    auto last = std::chrono::steady_clock::now();
    const JammingResult<double> r = generateJammed<double>(spec, [&](const JammingProgress& g) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::seconds(10))
            return;
        last = now;
        std::fprintf(stderr, "[fixture] generating N=%d: step %d, phi %.6f, p %.3g\n", n, g.step,
                     g.phi, g.pressure);
    });
    logReport("generated (double)", n, r.report);
    if (dir) {
        std::filesystem::create_directories(dir);
        writePacking(path, r.packing);
    }
    return r.packing;
}

template <class Real>
const Packing<Real>& jammed(int n) {
    return cached<Real>("jammed", n, [n] {
        if constexpr (std::is_same_v<Real, double>) {
            return generated(n);
        } else {
            Packing<Real> p = convertPacking<Real>(jammed<double>(n));
            logReport("polished (long double)", n, minimize(p));
            return p;
        }
    });
}

template <class Real>
const Packing<Real>& perturbed(int n) {
    return cached<Real>("perturbed", n, [n] {
        Packing<Real> p = jammed<Real>(n);
        std::mt19937_64 rng(12345);
        for (int k = 0; k < p.positions.size(); ++k) {
            const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
            p.positions[k] += static_cast<Real>(kPerturbation * (2 * u - 1));
        }
        return p;
    });
}

/// The perturbed state relaxed by FIRE to sum_i |f_i| < perDisk N.
template <class Real>
Packing<Real> relaxedByFire(int n, double perDisk, const char* what) {
    Packing<Real> p = perturbed<Real>(n);
    Interaction<Real> interaction;
    logReport(what, n, FireMinimizer<Real>().run(p, interaction, perDisk * n, kMaxFireSteps));
    return p;
}

/// At the Newton hand-over of minimize(), sum_i |f_i| < 1e-7 N.
template <class Real>
const Packing<Real>& fireState(int n) {
    return cached<Real>("fire state", n,
                        [n] { return relaxedByFire<Real>(n, kHandOver, "FIRE to the hand-over"); });
}

/// Where the FIRE benchmark ends, sum_i |f_i| < 1e-10 N.
template <class Real>
const Packing<Real>& fireEnd(int n) {
    return cached<Real>("FIRE end state", n,
                        [n] { return relaxedByFire<Real>(n, kFireTolerance, "FIRE to 1e-10 N"); });
}

} // namespace jamscope::bench
