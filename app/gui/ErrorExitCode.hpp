#pragma once
// What each kind of error ends a headless run with: the exit codes of jamscope-cli (ExitCodes.hpp,
// shared by both programs), so that the same error gives the same code in the app and the CLI.
#include "EngineWorker.hpp"
#include "ExitCodes.hpp"

namespace jamscope {

inline int exitCodeOf(ErrorKind kind) {
    switch (kind) {
    case ErrorKind::BadInput:
        return BadUsage;
    case ErrorKind::NotConverged:
        return NotConverged;
    case ErrorKind::System:
        break;
    }
    return Failure;
}

} // namespace jamscope
