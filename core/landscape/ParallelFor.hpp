#pragma once
// A small pool of standard-library threads for independent tasks (landscape columns, later
// ensemble members): the tasks are handed out in increasing index order, one at a time, to
// whichever thread is free. Results must not depend on which thread ran a task; each task writes
// only its own output.
#include <functional>

namespace jamscope {

/// The number of threads to use by default: std::thread::hardware_concurrency(), at least 1.
int hardwareThreads();

/// Runs task(0), ..., task(count - 1) on `threads` threads (at most count; 1 runs them on the
/// calling thread). No new task starts once stop() returns true (if given). If a task throws, no
/// new task starts and the first exception is rethrown after every thread has finished.
void parallelFor(int count, int threads, const std::function<void(int)>& task,
                 const std::function<bool()>& stop = {});

} // namespace jamscope
