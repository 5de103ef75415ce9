#pragma once
// The subcommands of jamscope-cli. Each returns the process exit code (ExitCodes.hpp, shared with
// the app).
#include "ExitCodes.hpp"
#include <atomic>
#include <string>
#include <vector>

namespace jamscope::cli {

int generateCommand(const std::vector<std::string>& args);
int measureCommand(const std::vector<std::string>& args);
int minimizeCommand(const std::vector<std::string>& args);
int convertCommand(const std::vector<std::string>& args);
int strainCommand(const std::vector<std::string>& args);
int landscapeCommand(const std::vector<std::string>& args);
int renderCommand(const std::vector<std::string>& args);
int movieCommand(const std::vector<std::string>& args);

/// Set by SIGINT and SIGTERM; long computations poll it and stop cleanly.
struct Interrupt {
    static void install();
    static const std::atomic<bool>* flag();
};

} // namespace jamscope::cli
