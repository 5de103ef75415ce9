#pragma once
// The progress of a long command on stderr. On a terminal one status line is rewritten in place, at
// most ten times a second; in a log (stderr not a terminal) a status line is written only at the
// milestones the caller marks (the first state, every tenth of the way). Either way the last status
// is always shown when the work ends, however short it was, and notes (events, warnings) are lines
// of their own.
#include <chrono>
#include <string>

namespace jamscope::cli {

class Progress {
public:
    Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    /// The current status; shown now if it is a milestone or, on a terminal, if 0.1 s has passed
    /// since the last one shown; otherwise kept for finish().
    void status(const std::string& line, bool milestone);
    /// A line that stays, written over the status line.
    void note(const std::string& line);
    /// Shows the last status if it was not shown, and ends its line.
    void finish();
    ~Progress();

private:
    void show(const std::string& line);

    bool terminal_;
    std::chrono::steady_clock::time_point last_;
    std::string pending_;   ///< the latest status, if not shown yet
    std::size_t width_ = 0; ///< of the status line on a terminal, to blank what is left of it
    bool lineOpen_ = false; ///< a status line without its newline is on the terminal
};

} // namespace jamscope::cli
