#pragma once
// The app's exit codes, the same numbers as jamscope-cli's (README: 0 ok, 1 system failure, 2 bad
// usage or input, 3 not converged, 130 interrupted), and what each kind of error maps to.
#include "EngineWorker.hpp"

namespace jamscope {

enum AppExitCode { ExitOk = 0, ExitFailure = 1, ExitBadUsage = 2, ExitNotConverged = 3 };

inline int exitCodeOf(ErrorKind kind) {
    switch (kind) {
    case ErrorKind::BadInput:
        return ExitBadUsage;
    case ErrorKind::NotConverged:
        return ExitNotConverged;
    case ErrorKind::System:
        break;
    }
    return ExitFailure;
}

} // namespace jamscope
