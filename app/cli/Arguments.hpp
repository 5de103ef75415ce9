#pragma once
// A small command-line parser for jamscope-cli: --name value, --name=value, flags and positional
// arguments. Errors name the command, the option and the valid range (LAMMPS style).
#include "NumberText.hpp"
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace jamscope::cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// An interval of valid values, each end open or closed, written as in mathematics: "(1, 100]".
struct Range {
    double lo, hi;
    bool loOpen = false, hiOpen = false;

    static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
    static Range open(double lo, double hi) { return {lo, hi, true, true}; }
    static Range openBelow(double lo, double hi) { return {lo, hi, true, false}; }
    static Range openAbove(double lo, double hi) { return {lo, hi, false, true}; }

    bool contains(double v) const;
    std::string str() const;
};

/// The message for a value outside its range, the same for an option and for a preset's key:
/// "COMMAND: --NAME must be a number in RANGE, got 'TEXT'".
std::string rangeMessage(const std::string& command, const std::string& name, const Range& range,
                         const std::string& text);

class Arguments {
public:
    Arguments(std::string command, const std::vector<std::string>& args,
              const std::vector<std::string>& flagNames);

    bool flag(const std::string& name);
    std::optional<std::string> text(const std::string& name);
    std::optional<double> real(const std::string& name, const Range& range);
    std::optional<long> integer(const std::string& name, long lo, long hi);
    std::vector<std::string> positional() const { return positional_; }
    /// Throws UsageError for any option that no query asked for.
    void finish() const;
    const std::string& command() const { return command_; }

private:
    std::string command_;
    std::map<std::string, std::string> values_;
    std::map<std::string, bool> used_;
    std::vector<std::string> positional_;
};

} // namespace jamscope::cli
