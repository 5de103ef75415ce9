#pragma once
// The exit codes of jamscope-cli (README, "The command-line tool"), in a header-only file that
// depends on nothing, so that the app's headless runs (`jamscope --screenshot`) can include it and
// end the same way for the same error.

namespace jamscope {

enum ExitCode {
    /// Everything asked for was done.
    Ok = 0,
    /// A failure of the system: a file that cannot be written (missing or read-only folder, full
    /// disk), a display that cannot be opened. Nothing is written.
    Failure = 1,
    /// Bad usage or bad input: an unknown option, a value out of range, an output naming a folder
    /// or the input, a malformed packing, trajectory or preset file. Nothing is written.
    BadUsage = 2,
    /// The computation finished without reaching its tolerance; the output is written and the
    /// message says why.
    NotConverged = 3,
    /// Interrupted by SIGINT (Ctrl-C) or SIGTERM: `strain` writes every step computed so far,
    /// the other commands write nothing.
    Interrupted = 130,
};

} // namespace jamscope
