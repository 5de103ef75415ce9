#include "Progress.hpp"
#include <iostream>
#include <unistd.h>

namespace jamscope::cli {

Progress::Progress()
    : terminal_(::isatty(STDERR_FILENO) == 1), last_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
    if (lineOpen_)
        std::cerr << '\n' << std::flush;
}

void Progress::show(const std::string& line) {
    if (terminal_) {
        std::cerr << '\r' << line
                  << std::string(width_ > line.size() ? width_ - line.size() : 0, ' ')
                  << std::flush;
        width_ = line.size();
        lineOpen_ = true;
    } else {
        std::cerr << line << '\n' << std::flush;
    }
    last_ = std::chrono::steady_clock::now();
    pending_.clear();
}

void Progress::status(const std::string& line, bool milestone) {
    const bool due =
        terminal_ && std::chrono::steady_clock::now() - last_ >= std::chrono::milliseconds(100);
    if (milestone || due)
        show(line);
    else
        pending_ = line;
}

void Progress::note(const std::string& line) {
    if (terminal_ && lineOpen_) {
        std::cerr << '\r' << line
                  << std::string(width_ > line.size() ? width_ - line.size() : 0, ' ') << '\n';
        lineOpen_ = false;
        width_ = 0;
    } else {
        std::cerr << line << '\n';
    }
    std::cerr << std::flush;
}

void Progress::finish() {
    if (!pending_.empty())
        show(pending_);
    if (lineOpen_)
        std::cerr << '\n' << std::flush;
    lineOpen_ = false;
    width_ = 0;
}

} // namespace jamscope::cli
