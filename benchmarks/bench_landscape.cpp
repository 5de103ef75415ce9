// jamscope-bench-landscape: the cost of the three landscape presets (resources/landscapes) on a
// window of each, the speed-up from 1 to 2 threads, and the error of the located lines against
// the same window computed on a grid twice as fine (half the strain and phi steps).
//
// Errors: a change located along a column (a phi line crossing) is compared with the same change
// (same contacts added and removed) in the fine grid's column at the same strain; a change located
// along a seam (a strain line crossing) with the same change in the fine grid's row at the same
// phi. Both are located by bisection to the refinement (1e-9), so their difference measures how
// much the located lines depend on the grid (the paths differ: steps of D or D/2). The label
// mismatch is the fraction of coarse cells whose network differs from the fine cell at the same
// (strain, phi).
//
// Threads: each count is timed by wall clock and by the CPU time of the process (user + system,
// all threads, from getrusage), with the load average of the machine before each run: on a
// shared machine the wall time of 2 threads says how many cores the process got, the CPU time how
// much work it did. The files that 1 and 2 threads write must be the same byte for byte (the
// "same file" column; "no" is a defect).
//
// Usage: jamscope-bench-landscape [--quick] [--threads-only] [--repeat K]
//   prints Markdown tables; --quick: smaller windows; --threads-only: no fine grid (only the
//   thread table); --repeat K: time each thread count K times (default 1), alternating 1 and 2.
#include "io/LandscapeFile.hpp"
#include "io/PackingFile.hpp"
#include "landscape/LandscapeAnalysis.hpp"
#include "landscape/LandscapePreset.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

using namespace jamscope;
using Real = double;

namespace {

struct Window {
    std::string preset;
    std::string strain, phi; ///< A:B the window; the steps are the preset's
};

struct Timed {
    Landscape<Real> landscape;
    double seconds = 0, cpuSeconds = 0;
    double chainSeconds = 0; ///< wall time of the chain (prepareLandscape), serial
    double load = 0;         ///< the 1-minute load average just before the run
    long minimizations = 0;
};

/// User + system CPU time of this process, all threads.
double cpuTime() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
           1e-6 * u.ru_stime.tv_usec;
}

double loadAverage() {
    double load[1] = {0};
    return getloadavg(load, 1) == 1 ? load[0] : std::nan("");
}

Timed compute(const LandscapeSpec& spec, const Packing<Real>& source, int threads) {
    Timed t;
    t.load = loadAverage();
    const double cpu0 = cpuTime();
    const auto t0 = std::chrono::steady_clock::now();
    t.landscape = prepareLandscape(spec, source);
    t.chainSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ComputeSettings<Real> settings;
    settings.threads = threads;
    computeLandscape(t.landscape, settings);
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.cpuSeconds = cpuTime() - cpu0;
    for (const auto& c : t.landscape.columns)
        t.minimizations += c.minimizations;
    for (const auto& s : t.landscape.seams)
        t.minimizations += s.minimizations;
    return t;
}

Axis window(const std::string& range, double step) {
    char d[32];
    std::snprintf(d, sizeof d, "%.17g", step);
    return parseAxis(range + ":" + d, "window");
}

using Key = std::pair<std::vector<PairImage>, std::vector<PairImage>>;

/// The changes located along a list, by their contacts (in order of occurrence for repeats).
std::multimap<Key, double> byContacts(const std::vector<ContactChange>& changes) {
    std::multimap<Key, double> m;
    for (const ContactChange& c : changes)
        m.emplace(Key{c.added, c.removed}, c.strain);
    return m;
}

struct Errors {
    std::vector<double> phi, strain;
    int unmatched = 0;
    long mismatched = 0, cells = 0;
};

void match(const std::vector<ContactChange>& coarse, const std::vector<ContactChange>& fine,
           std::vector<double>& out, int& unmatched) {
    std::multimap<Key, double> f = byContacts(fine);
    for (const ContactChange& c : coarse) {
        auto range = f.equal_range(Key{c.added, c.removed});
        if (range.first == range.second) {
            ++unmatched;
            continue;
        }
        auto best = range.first;
        for (auto it = range.first; it != range.second; ++it)
            if (std::abs(it->second - c.strain) < std::abs(best->second - c.strain))
                best = it;
        out.push_back(std::abs(best->second - c.strain));
        f.erase(best);
    }
}

Errors compare(const Landscape<Real>& coarse, const Landscape<Real>& fine) {
    Errors e;
    const int C = coarse.spec.strainAxis.count, R = coarse.spec.phiAxis.count;
    for (int j = 0; j < C; ++j) {
        std::vector<ContactChange> a, b;
        for (const auto& ev : coarse.columns[j].events)
            a.push_back(ev.change);
        for (const auto& ev : fine.columns[2 * j].events)
            b.push_back(ev.change);
        match(a, b, e.phi, e.unmatched);
        for (int k = 0; k < R; ++k) {
            ++e.cells;
            if (*coarse.cell(j, k).network != *fine.cell(2 * j, 2 * k).network)
                ++e.mismatched;
        }
    }
    // Seam crossings: coarse seam j, row k against fine seams 2j and 2j + 1, row 2k.
    for (int j = 0; j + 1 < C; ++j)
        for (const SeamCrossing& x : coarse.seams[j].crossings) {
            std::vector<ContactChange> b;
            for (int s : {2 * j, 2 * j + 1})
                for (const SeamCrossing& y : fine.seams[s].crossings)
                    if (y.row == 2 * x.row)
                        b.insert(b.end(), y.changes.begin(), y.changes.end());
            match(x.changes, b, e.strain, e.unmatched);
        }
    return e;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Whether two landscapes write the same file, byte for byte.
bool sameFile(const Landscape<Real>& a, const Landscape<Real>& b) {
    const std::string base = "/tmp/jamscope-bench-landscape-" + std::to_string(getpid());
    writeLandscape(base + "-a.h5", a, analyzeLandscape(a));
    writeLandscape(base + "-b.h5", b, analyzeLandscape(b));
    const bool same = bytesOf(base + "-a.h5") == bytesOf(base + "-b.h5");
    std::remove((base + "-a.h5").c_str());
    std::remove((base + "-b.h5").c_str());
    return same;
}

struct Options {
    bool quick = false, threadsOnly = false;
    int repeat = 1;
};

/// The options, or exit(2) with the usage for anything else (exit(0) for --help).
Options parseOptions(int argc, char** argv) {
    Options o;
    const char* usage = "Usage: jamscope-bench-landscape [--quick] [--threads-only] [--repeat K]\n";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick")
            o.quick = true;
        else if (a == "--threads-only")
            o.threadsOnly = true;
        else if (a == "--repeat" && i + 1 < argc && std::atoi(argv[i + 1]) > 0)
            o.repeat = std::atoi(argv[++i]);
        else {
            std::fputs(usage, a == "--help" ? stdout : stderr);
            std::exit(a == "--help" ? 0 : 2);
        }
    }
    return o;
}

std::vector<Window> windows(bool quick) {
    if (quick)
        return {{"gamma-phi", "0.044:0.048", "0.816:0.824"},
                {"eta-phi", "0.136:0.1375", "0.8120:0.8135"},
                {"crystal-eta-phi", "0:0.004", "0.907:0.912"}};
    return {{"gamma-phi", "0.040:0.048", "0.80:0.83"},
            {"eta-phi", "0.134:0.139", "0.810:0.816"},
            {"crystal-eta-phi", "0:0.01", "0.907:0.92"}};
}

/// A window's spec (the preset's steps on the window's ranges) and the preset's packing.
struct WindowRun {
    LandscapeSpec spec;
    Packing<Real> source;
};

WindowRun windowRun(const Window& w) {
    const LandscapePreset preset = loadLandscapePreset(w.preset);
    WindowRun run{preset.spec, readPacking<Real>(preset.packingPath)};
    run.spec.strainAxis = window(w.strain, preset.spec.strainAxis.step);
    run.spec.phiAxis = window(w.phi, preset.spec.phiAxis.step);
    run.spec.below = std::min(preset.spec.below, run.spec.phiAxis.start);
    return run;
}

/// Each thread count timed `repeat` times (1, 2, 1, 2, ...): one row per run.
void threadTable(const std::vector<Window>& ws, int repeat) {
    std::printf(
        "| preset | window (strain x phi) | cells | run | threads | load before | wall (s) | "
        "CPU (s) | CPU / wall | chain, serial (s) | same file as 1 thread |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Window& w : ws) {
        const auto [spec, source] = windowRun(w);
        for (int r = 0; r < repeat; ++r) {
            const Timed one = compute(spec, source, 1);
            const Timed two = compute(spec, source, 2);
            const bool same = sameFile(one.landscape, two.landscape);
            for (const Timed* t : {&one, &two})
                std::printf(
                    "| %s | %s x %s | %ld | %d | %d | %.1f | %.2f | %.2f | %.2f | %.2f | %s |\n",
                    w.preset.c_str(), w.strain.c_str(), w.phi.c_str(), spec.cellCount(), r + 1,
                    t == &one ? 1 : 2, t->load, t->seconds, t->cpuSeconds,
                    t->cpuSeconds / t->seconds, t->chainSeconds,
                    t == &one ? "" : (same ? "yes" : "NO"));
            std::fflush(stdout);
        }
    }
}

} // namespace

int main(int argc, char** argv) {
    const Options options = parseOptions(argc, argv);
    const std::vector<Window> ws = windows(options.quick);
    if (options.threadsOnly) {
        threadTable(ws, options.repeat);
        return 0;
    }
    std::printf(
        "| preset | window (strain x phi) | cells | 1 thread: wall / CPU (s) | 2 threads: wall / "
        "CPU (s) | load before | speed-up (wall) | ms per cell (1 thread) | minimizations per "
        "cell | fine grid cells | phi lines: median / max error | strain lines: median / max "
        "error | unmatched | label mismatch |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Window& w : ws) {
        const auto [spec, source] = windowRun(w);
        const Timed one = compute(spec, source, 1);
        const Timed two = compute(spec, source, 2);
        LandscapeSpec fineSpec = spec;
        fineSpec.strainAxis = window(w.strain, spec.strainAxis.step / 2);
        fineSpec.phiAxis = window(w.phi, spec.phiAxis.step / 2);
        const Timed fine = compute(fineSpec, source, 2);
        const Errors e = compare(two.landscape, fine.landscape);
        const long cells = spec.cellCount();
        std::printf(
            "| %s | %s x %s | %ld | %.1f / %.1f | %.1f / %.1f | %.1f, %.1f | %.2f | %.3f | %.2f | "
            "%ld | %.1e / %.1e (%zu) | %.1e / %.1e (%zu) | %d | %.2f%% |\n",
            w.preset.c_str(), w.strain.c_str(), w.phi.c_str(), cells, one.seconds, one.cpuSeconds,
            two.seconds, two.cpuSeconds, one.load, two.load, one.seconds / two.seconds,
            1e3 * one.seconds / cells, double(one.minimizations) / cells, fineSpec.cellCount(),
            quantile(e.phi, 0.5), quantile(e.phi, 1), e.phi.size(), quantile(e.strain, 0.5),
            quantile(e.strain, 1), e.strain.size(), e.unmatched, 100.0 * e.mismatched / e.cells);
        std::fflush(stdout);
    }
}
