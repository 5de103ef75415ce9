#include "landscape/ParallelFor.hpp"
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace jamscope {

int hardwareThreads() {
    return std::max(1u, std::thread::hardware_concurrency());
}

void parallelFor(int count, int threads, const std::function<void(int)>& task,
                 const std::function<bool()>& stop) {
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto work = [&] {
        for (;;) {
            if (failed.load() || (stop && stop()))
                return;
            const int k = next.fetch_add(1);
            if (k >= count)
                return;
            try {
                task(k);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(errorMutex);
                if (!error)
                    error = std::current_exception();
                failed.store(true);
            }
        }
    };
    const int n = std::max(1, std::min(threads, count));
    std::vector<std::thread> pool;
    pool.reserve(n - 1);
    for (int t = 1; t < n; ++t) {
        try {
            pool.emplace_back(work);
        } catch (const std::system_error&) {
            break; // no more threads to be had: the ones running share the work
        }
    }
    work();
    for (auto& t : pool)
        t.join();
    if (error)
        std::rethrow_exception(error);
}

} // namespace jamscope
