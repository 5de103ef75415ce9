#pragma once
// What every text format (LAMMPS data and dump files, multi-frame extended XYZ, CSV, VTK XML)
// shares: numbers written with every digit and read back exactly whatever the C locale, and a
// file split into lines with the name and the 1-based line number that every error message
// carries. Readers hold at most one copy of the file and check every size they read against it
// before allocating anything.
#include "Error.hpp"
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

namespace jamscope::text {

/// Significant digits that make every value of Real round-trip through decimal exactly
/// (max_digits10: 17 for IEEE double, 21 for the x87 64-bit mantissa).
template <class Real>
constexpr int kDigits = std::numeric_limits<Real>::max_digits10;

/// Appends x with kDigits significant digits. std::to_chars is printf("%.*g") in the "C" locale,
/// immune to the process locale (Qt sets LC_ALL from the environment; German would write "0,5").
template <class Real>
void appendNumber(std::string& out, Real x) {
    char buf[64];
    const auto r =
        std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, kDigits<Real>);
    out.append(buf, r.ptr);
}

template <class Real>
std::string number(Real x) {
    std::string out;
    appendNumber(out, x);
    return out;
}

/// Parses the whole token with std::from_chars (locale-independent, correctly rounded). Accepts
/// a leading '+', which from_chars alone does not.
template <class T>
bool parseWhole(std::string_view s, T& out) {
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+')
        s.remove_prefix(1);
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string lower(std::string s);

/// text for an error message: at most 40 characters, non-printable bytes as '?', so that a binary
/// file given by mistake does not spill garbage into the terminal.
std::string excerpt(std::string_view text);

std::vector<std::string_view> splitWhitespace(std::string_view s);

/// The largest text file read: above any file of kMaxDisks disks, below what a device or a pipe
/// given by mistake (/dev/zero) could make a reader allocate.
inline constexpr std::size_t kMaxFile = std::size_t(1) << 30;

/// The whole file at path, read in blocks: BadInput if it cannot be opened or read, is a folder, is
/// larger than kMaxFile or has a line longer than maxLine (checked while reading, so that an
/// endless stream without line breaks stops after maxLine bytes).
std::string readFile(const std::string& path, std::size_t maxLine);

/// A file's text as lines (a final '\r' of each removed), for line-numbered errors.
class Lines {
public:
    /// The longest line accepted: far above any line of the formats read here, far below what
    /// would make splitting a binary file given by mistake expensive.
    static constexpr std::size_t kMaxLine = std::size_t(1) << 20;

    /// bytes as read from the file called name (BadInput if a line is longer than kMaxLine).
    Lines(std::string name, std::string bytes);
    /// The file at path; BadInput if it cannot be opened or read.
    static Lines read(const std::string& path);

    std::size_t count() const { return lines_.size(); }
    /// Line number n (1-based, 1 <= n <= count()).
    std::string_view line(std::size_t n) const { return lines_[n - 1]; }
    const std::string& name() const { return name_; }
    [[noreturn]] void fail(std::size_t lineNo, const std::string& why) const;
    [[noreturn]] void fail(const std::string& why) const;

    /// The number on line lineNo for `what`: BadInput naming both if it is malformed or, for a
    /// floating-point T, not finite.
    template <class T>
    T parse(std::size_t lineNo, std::string_view token, const std::string& what) const {
        T x{};
        if (!parseWhole(token, x))
            fail(lineNo, "malformed number '" + excerpt(token) + "' for " + what);
        if constexpr (std::is_floating_point_v<T>)
            if (!std::isfinite(x))
                fail(lineNo, "the value '" + excerpt(token) + "' for " + what + " is not finite");
        return x;
    }

private:
    std::string name_;
    std::string text_;
    std::vector<std::string_view> lines_;
};

} // namespace jamscope::text
