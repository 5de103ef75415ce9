#pragma once
// The subcommands of jamscope-cli. Each returns the process exit code:
//   0 success; 1 a system failure (unwritable file, full disk); 2 bad usage or bad input;
//   3 finished but the minimization did not reach the tolerance (the output is written, and the
//   status says why); 130 interrupted (no output written).
#include <atomic>
#include <string>
#include <vector>

namespace jamscope::cli {

enum ExitCode { Ok = 0, Failure = 1, BadUsage = 2, NotConverged = 3, Interrupted = 130 };

int generateCommand(const std::vector<std::string>& args);
int measureCommand(const std::vector<std::string>& args);
int minimizeCommand(const std::vector<std::string>& args);
int convertCommand(const std::vector<std::string>& args);
int strainCommand(const std::vector<std::string>& args);
int landscapeCommand(const std::vector<std::string>& args);

/// Set by SIGINT; long computations poll it and stop cleanly.
struct Interrupt {
    static void install();
    static const std::atomic<bool>* flag();
};

} // namespace jamscope::cli
