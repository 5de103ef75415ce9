#pragma once
// A small command-line parser for jamscope-cli: --name value, --name=value, flags and positional
// arguments. Errors name the command, the option and the valid range (LAMMPS style).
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

class Arguments {
public:
    Arguments(std::string command, const std::vector<std::string>& args,
              const std::vector<std::string>& flagNames);

    bool flag(const std::string& name);
    std::optional<std::string> text(const std::string& name);
    std::optional<double> real(const std::string& name, double lo, double hi);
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
