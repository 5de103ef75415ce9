#include "Arguments.hpp"
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace jamscope::cli {

bool Range::contains(double v) const {
    return std::isfinite(v) && (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
}

std::string Range::str() const {
    return (loOpen ? "(" : "[") + numberText(lo) + ", " + numberText(hi) + (hiOpen ? ")" : "]");
}

std::string rangeMessage(const std::string& command, const std::string& name, const Range& range,
                         const std::string& text) {
    return command + ": --" + name + " must be a number in " + range.str() + ", got '" + text + "'";
}

Arguments::Arguments(std::string command, const std::vector<std::string>& args,
                     const std::vector<std::string>& flagNames)
    : command_(std::move(command)) {
    for (std::size_t k = 0; k < args.size(); ++k) {
        const std::string& a = args[k];
        if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(a[1]) || a[1] == '.'))) {
            std::string name = a.substr(a[1] == '-' ? 2 : 1);
            std::string value;
            const auto eq = name.find('=');
            const bool isFlag =
                std::find(flagNames.begin(), flagNames.end(), name) != flagNames.end();
            if (eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
            } else if (!isFlag) {
                if (k + 1 >= args.size())
                    throw UsageError(command_ + ": option --" + name + " needs a value");
                value = args[++k];
            }
            if (values_.count(name))
                throw UsageError(command_ + ": option --" + name + " given twice");
            values_[name] = isFlag && value.empty() ? "1" : value;
            used_[name] = false;
        } else {
            positional_.push_back(a);
        }
    }
}

bool Arguments::flag(const std::string& name) {
    const auto it = values_.find(name);
    if (it == values_.end())
        return false;
    used_[name] = true;
    return true;
}

std::optional<std::string> Arguments::text(const std::string& name) {
    const auto it = values_.find(name);
    if (it == values_.end())
        return std::nullopt;
    used_[name] = true;
    return it->second;
}

std::optional<double> Arguments::real(const std::string& name, const Range& range) {
    const auto t = text(name);
    if (!t)
        return std::nullopt;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(t->c_str(), &end);
    if (t->empty() || *end != '\0' || errno == ERANGE || !range.contains(v))
        throw UsageError(rangeMessage(command_, name, range, *t));
    return v;
}

std::optional<long> Arguments::integer(const std::string& name, long lo, long hi) {
    const auto t = text(name);
    if (!t)
        return std::nullopt;
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(t->c_str(), &end, 10);
    if (t->empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
        throw UsageError(command_ + ": --" + name + " must be an integer in [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + *t + "'");
    return v;
}

void Arguments::finish() const {
    for (const auto& [name, used] : used_)
        if (!used)
            throw UsageError(command_ + ": unknown option --" + name + " (see --help)");
}

} // namespace jamscope::cli
