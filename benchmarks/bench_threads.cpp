// jamscope-bench-threads FILE THREADS CALLS (docs/benchmarks.md, "Threads"): the force call of a
// packing three ways, CPU and wall time per call: forcesAmong over a skin-0.1 list (the loop before
// the resolved table), forcesResolved over a skin-0.3 table (the product's), and a deterministic
// split over THREADS threads that the product does not use, because it does not pay: per-pair
// forces split by pair, then each disk's force gathered from its pairs in pair order, split by
// disk (the additions into f_i are the serial scatter's, in its order: the same bits for any
// thread count, which this program checks).
#include "io/PackingFile.hpp"
#include "packing/Interaction.hpp"
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <thread>
#include <vector>

using namespace jamscope;
using Real = double;

namespace {

// Persistent workers that run one job per generation; the caller runs part 0 and waits.
class Pool {
public:
    explicit Pool(int threads) : threads_(threads) {
        for (int k = 1; k < threads_; ++k)
            workers_.emplace_back([this, k] { work(k); });
    }
    ~Pool() {
        quit_ = true;
        for (auto& t : workers_)
            t.join();
    }
    void run(const std::function<void(int, int)>& job) {
        job_ = &job;
        done_ = 0;
        generation_.fetch_add(1, std::memory_order_acq_rel);
        job(0, threads_);
        while (done_.load(std::memory_order_acquire) < threads_ - 1)
            std::this_thread::yield();
    }

private:
    void work(int k) {
        int seen = 0;
        for (;;) {
            int g;
            while ((g = generation_.load(std::memory_order_acquire)) == seen) {
                if (quit_)
                    return;
                std::this_thread::yield();
            }
            seen = g;
            (*job_)(k, threads_);
            done_.fetch_add(1, std::memory_order_acq_rel);
        }
    }

    int threads_;
    std::vector<std::thread> workers_;
    std::atomic<int> generation_{0}, done_{0};
    std::atomic<bool> quit_{false};
    const std::function<void(int, int)>* job_ = nullptr;
};

// The pairs of each disk in increasing pair order, with the sign of its share (+ for i, - for j).
struct Incidence {
    std::vector<int> start, pair;
    std::vector<signed char> sign;
    Incidence(int n, const std::vector<ResolvedPair<Real>>& pairs) : start(n + 1, 0) {
        for (const auto& q : pairs) {
            ++start[q.i + 1];
            ++start[q.j + 1];
        }
        for (int d = 0; d < n; ++d)
            start[d + 1] += start[d];
        pair.resize(start[n]);
        sign.resize(start[n]);
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (int k = 0; k < int(pairs.size()); ++k) {
            pair[fill[pairs[k].i]] = k;
            sign[fill[pairs[k].i]++] = 1;
            pair[fill[pairs[k].j]] = k;
            sign[fill[pairs[k].j]++] = -1;
        }
    }
};

template <class F>
void timed(const char* what, int calls, F&& f) {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (int k = 0; k < calls; ++k)
        f();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf("%-44s %9.1f us CPU %9.1f us wall per call\n", what, 1e6 * cpu / calls,
                1e6 * wall / calls);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: jamscope-bench-threads FILE THREADS CALLS\n");
        return 2;
    }
    const Packing<Real> p = readPacking<Real>(argv[1]);
    const int threads = std::stoi(argv[2]), calls = std::stoi(argv[3]);
    NeighborList<Real> list(0.3), oldList(0.1);
    list.update(p);
    oldList.update(p);
    PairTable<Real> table;
    const auto& pairs = table.resolve(p, list);
    const int n = p.size();
    const int m = static_cast<int>(pairs.size());
    const Incidence incidence(n, pairs);
    std::vector<Real> gx(m), gy(m), e(m);
    Vector<Real> f(2 * n), serial;
    const Real u0 = forcesResolved(p, pairs, serial);
    const PowerLawRepulsion<Real> v(p.alpha);
    const std::function<void(int, int)> perPair = [&](int t, int T) {
        const Real* x = p.positions.data();
        for (int k = m * t / T; k < m * (t + 1) / T; ++k) {
            const auto& q = pairs[k];
            const Real dx = (x[2 * q.j] - x[2 * q.i]) + q.shiftX;
            const Real dy = (x[2 * q.j + 1] - x[2 * q.i + 1]) + q.shiftY;
            const Real r2 = dx * dx + dy * dy;
            gx[k] = gy[k] = e[k] = 0;
            if (!(r2 < q.sigma2))
                continue;
            const Real r = std::sqrt(r2);
            Real ur = 0;
            v.forceTerms(r, q.sigma, e[k], ur);
            const Real s = ur / r;
            gx[k] = s * dx;
            gy[k] = s * dy;
        }
    };
    const std::function<void(int, int)> perDisk = [&](int t, int T) {
        for (int d = n * t / T; d < n * (t + 1) / T; ++d) {
            Real fx = 0, fy = 0;
            for (int c = incidence.start[d]; c < incidence.start[d + 1]; ++c) {
                const int k = incidence.pair[c];
                if (incidence.sign[c] > 0) {
                    fx += gx[k];
                    fy += gy[k];
                } else {
                    fx -= gx[k];
                    fy -= gy[k];
                }
            }
            f[2 * d] = fx;
            f[2 * d + 1] = fy;
        }
    };
    Pool pool(threads);
    Real u = 0;
    auto split = [&] {
        pool.run(perPair);
        pool.run(perDisk);
        u = 0;
        for (int k = 0; k < m; ++k)
            u += e[k];
    };
    split();
    std::printf("N = %d, %zu candidates at skin 0.1, %d at skin 0.3; split over %d threads equals "
                "the serial call bit for bit: %s\n",
                n, oldList.pairs().size(), m, threads, f == serial && u == u0 ? "yes" : "NO");
    Vector<Real> g;
    timed("forcesAmong, skin 0.1 (the loop before)", calls,
          [&] { forcesAmong(p, oldList.pairs(), g); });
    timed("forcesResolved, skin 0.3 (the product's)", calls, [&] { forcesResolved(p, pairs, g); });
    timed(("two-phase split, " + std::to_string(threads) + " threads").c_str(), calls, split);
    return f == serial && u == u0 ? 0 : 1;
}
