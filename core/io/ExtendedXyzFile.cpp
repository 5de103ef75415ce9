#include "io/ExtendedXyzFile.hpp"
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/DeclaredPrecision.hpp"
#include "io/FileFormat.hpp"
#include "io/TextFile.hpp"
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string_view>
#include <type_traits>
#include <vector>

namespace jamscope {

namespace {

// Numbers and words: io/TextFile.hpp, shared by every text format.
using text::appendNumber;
using text::excerpt;
using text::kDigits;
using text::lower;
using text::parseWhole;
using text::splitWhitespace;

// ---- the file as lines -----------------------------------------------------------------------

/// The file's text split into lines, with what every error message needs: the file name and a
/// 1-based line number.
class Text {
public:
    explicit Text(const std::string& path)
        : path_(path), text_(text::readFile(path, text::Lines::kMaxLine)) {
        std::string_view all(text_);
        std::size_t start = 0;
        while (start < all.size()) {
            std::size_t end = all.find('\n', start);
            if (end == std::string_view::npos)
                end = all.size();
            std::string_view line = all.substr(start, end - start);
            if (!line.empty() && line.back() == '\r') // files written on Windows
                line.remove_suffix(1);
            lines_.push_back(line);
            start = end + 1;
        }
    }
    /// Lines first, first + 1, ... (count of them at most) of whole, for one frame of a
    /// multi-frame file: numbered from 1 here, reported with their numbers in the file. Refers to
    /// whole's text, which must outlive it.
    Text(const Text& whole, std::size_t first, std::size_t count)
        : path_(whole.path_), offset_(whole.offset_ + first - 1),
          lines_(whole.lines_.begin() + static_cast<std::ptrdiff_t>(first - 1),
                 whole.lines_.begin() +
                     static_cast<std::ptrdiff_t>(std::min(whole.count(), first - 1 + count))) {}
    std::size_t count() const { return lines_.size(); }
    /// Line number n (1-based).
    std::string_view line(std::size_t n) const { return lines_[n - 1]; }
    [[noreturn]] void fail(std::size_t lineNo, const std::string& why) const {
        throw BadInput("'" + path_ + "' line " + std::to_string(lineNo + offset_) + ": " + why);
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::size_t offset_ = 0; ///< of the first line, in the file
    std::string text_;
    std::vector<std::string_view> lines_;
};

// ---- the header ------------------------------------------------------------------------------

struct Column {
    std::string name; // lower case
    char type = 'R';
    int count = 1;
    int first = 0; // index of the first token on an atom line
};

/// Lines 1 and 2: N and the comment line's key=value pairs.
struct Header {
    long long n = 0;
    std::map<std::string, std::string> keys; // lower-case key -> raw value
    std::vector<Column> columns;
    int tokens = 0; // tokens per atom line

    const Column* column(const std::string& name) const {
        for (const auto& c : columns)
            if (c.name == name)
                return &c;
        return nullptr;
    }
    const std::string* key(const std::string& name) const {
        const auto it = keys.find(name);
        return it == keys.end() ? nullptr : &it->second;
    }
};

/// Splits the comment line into key=value pairs as the extxyz grammar has them: values bare,
/// "double quoted" (with backslash escapes) or {braced}/[bracketed]; a bare key means true.
std::map<std::string, std::string> parseKeys(const Text& t) {
    const std::string_view s = t.line(2);
    std::map<std::string, std::string> keys;
    std::size_t i = 0;
    auto space = [&](std::size_t k) { return std::isspace(static_cast<unsigned char>(s[k])); };
    while (true) {
        while (i < s.size() && space(i))
            ++i;
        if (i >= s.size())
            break;
        const std::size_t start = i;
        while (i < s.size() && !space(i) && s[i] != '=')
            ++i;
        const std::string key = lower(std::string(s.substr(start, i - start)));
        if (key.empty())
            t.fail(2, "a '=' without a key in the comment line");
        std::string value = "T";
        if (i < s.size() && s[i] == '=') {
            ++i;
            value.clear();
            if (i < s.size() && s[i] == '"') {
                ++i;
                bool closed = false;
                while (i < s.size()) {
                    if (s[i] == '\\' && i + 1 < s.size()) {
                        value += s[i + 1];
                        i += 2;
                    } else if (s[i] == '"') {
                        ++i;
                        closed = true;
                        break;
                    } else {
                        value += s[i++];
                    }
                }
                if (!closed)
                    t.fail(2, "unterminated quote in the value of '" + excerpt(key) + "'");
            } else if (i < s.size() && (s[i] == '{' || s[i] == '[')) {
                const char close = s[i] == '{' ? '}' : ']';
                const std::size_t end = s.find(close, i);
                if (end == std::string_view::npos)
                    t.fail(2, "unterminated '" + std::string(1, s[i]) + "' in the value of '" +
                                  excerpt(key) + "'");
                value = std::string(s.substr(i + 1, end - i - 1));
                i = end + 1;
            } else {
                const std::size_t vstart = i;
                while (i < s.size() && !space(i))
                    ++i;
                value = std::string(s.substr(vstart, i - vstart));
            }
        }
        // The extxyz grammar has no rule for a repeated key: refuse it rather than guess.
        if (!keys.emplace(key, value).second)
            t.fail(2, "the key '" + excerpt(key) + "' appears twice in the comment line");
    }
    return keys;
}

std::vector<Column> parseProperties(const Text& t, const std::string& spec, int& tokens) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = spec.find(':', start);
        parts.push_back(spec.substr(start, end == std::string::npos ? end : end - start));
        if (end == std::string::npos)
            break;
        start = end + 1;
    }
    if (parts.size() % 3 != 0)
        t.fail(2, "Properties must be name:type:count triples, got '" + excerpt(spec) + "'");
    std::vector<Column> columns;
    tokens = 0;
    for (std::size_t k = 0; k < parts.size(); k += 3) {
        Column c;
        c.name = lower(parts[k]);
        const std::string type = parts[k + 1];
        if (c.name.empty() || type.size() != 1 ||
            std::string("SRILsril").find(type[0]) == std::string::npos)
            t.fail(2, "bad Properties entry '" +
                          excerpt(parts[k] + ":" + parts[k + 1] + ":" + parts[k + 2]) +
                          "' (type must be S, R, I or L)");
        c.type = static_cast<char>(std::toupper(static_cast<unsigned char>(type[0])));
        if (!parseWhole(parts[k + 2], c.count) || c.count < 1 || c.count > 1000)
            t.fail(2, "bad column count '" + excerpt(parts[k + 2]) + "' for property '" +
                          excerpt(parts[k]) + "'");
        c.first = tokens;
        tokens += c.count;
        columns.push_back(c);
    }
    return columns;
}

Header parseHeader(const Text& t) {
    Header h;
    if (t.count() < 1 || splitWhitespace(t.line(1)).empty())
        t.fail(1, "missing the number of disks N");
    const auto first = splitWhitespace(t.line(1));
    if (first.size() != 1 || !parseWhole(first[0], h.n))
        t.fail(1, "the number of disks N must be a positive integer, got '" + excerpt(t.line(1)) +
                      "'");
    if (h.n <= 0)
        t.fail(1, "the number of disks N must be a positive integer, got " + std::to_string(h.n));
    if (h.n > kMaxDisks)
        t.fail(1, "N = " + std::to_string(h.n) + " disks is more than the " +
                      std::to_string(kMaxDisks) + " Jamscope handles");
    if (t.count() < 2)
        t.fail(2, "missing the comment line (Lattice and Properties)");
    h.keys = parseKeys(t);
    if (!h.key("lattice"))
        t.fail(2, "missing Lattice (the periodic cell)");
    const std::string* props = h.key("properties");
    if (!props)
        t.fail(2, "missing Properties (the column layout)");
    h.columns = parseProperties(t, *props, h.tokens);
    return h;
}

std::optional<Precision> declaredPrecision(const Text& t, const Header& h) {
    const std::string* p = h.key("precision");
    if (!p)
        return std::nullopt;
    try {
        return parsePrecision(*p);
    } catch (const BadInput& e) {
        t.fail(2, e.what());
    }
}

// ---- reading ---------------------------------------------------------------------------------

template <class Real>
Real number(const Text& t, std::size_t lineNo, std::string_view token, const std::string& what) {
    Real x;
    if (!parseWhole(token, x))
        t.fail(lineNo, "malformed number '" + excerpt(token) + "' for " + what);
    if (!std::isfinite(x))
        t.fail(lineNo, "the value '" + excerpt(token) + "' for " + what + " is not finite");
    return x;
}

template <class Real>
Real keyNumber(const Text& t, const Header& h, const std::string& key, Real fallback) {
    const std::string* v = h.key(key);
    return v ? number<Real>(t, 2, *v, key) : fallback;
}

template <class Real>
Packing<Real> parse(const Text& t, const Header& h) {
    Packing<Real> p;

    // The cell. The plane of the disks is spanned by a1 and a2; a3 only closes the 3-D cell that
    // OVITO and ASE expect and is ignored.
    const auto lattice = splitWhitespace(*h.key("lattice"));
    if (lattice.size() != 9)
        t.fail(2, "Lattice must have 9 numbers (three cell vectors), got " +
                      std::to_string(lattice.size()));
    Real L[9];
    for (int k = 0; k < 9; ++k)
        L[k] = number<Real>(t, 2, lattice[k], "Lattice");
    if (L[1] != 0 || L[2] != 0 || L[5] != 0)
        t.fail(2, "Lattice must be \"Lx 0 0 gLx Ly 0 ...\" (a1 along x, a2 in the x-y plane): "
                  "rotated or tilted cells are not supported");
    p.box.Lx = L[0];
    p.box.Ly = L[4];
    const Real tilt = L[3];
    p.box.gamma = tilt / p.box.Lx;
    if (const std::string* g = h.key("gamma")) {
        // The key holds gamma to the last bit; it is trusted only while it still reproduces the
        // Lattice's tilt, i.e. while no other tool has changed the cell.
        const Real exact = number<Real>(t, 2, *g, "gamma");
        const Real tol =
            Real(8) * std::numeric_limits<Real>::epsilon() * (std::abs(tilt) + std::abs(p.box.Lx));
        if (std::abs(exact * p.box.Lx - tilt) <= tol)
            p.box.gamma = exact;
    }
    if (const std::string* pbc = h.key("pbc")) {
        const auto flags = splitWhitespace(*pbc);
        auto periodic = [](std::string_view f) {
            const std::string v = lower(std::string(f));
            return v == "t" || v == "true" || v == "1";
        };
        if (flags.size() < 2 || !periodic(flags[0]) || !periodic(flags[1]))
            t.fail(2,
                   "pbc must be periodic in x and y (\"T T ...\"), got \"" + excerpt(*pbc) + "\"");
    }
    p.alpha = keyNumber<Real>(t, h, "alpha", Real(2));
    if (const std::string* s = h.key("seed"); s && !parseWhole(*s, p.seed))
        t.fail(2, "seed must be a non-negative integer, got '" + excerpt(*s) + "'");

    const Column* pos = h.column("pos");
    if (!pos)
        t.fail(2, "Properties has no pos column");
    if (pos->type != 'R' || pos->count < 2)
        t.fail(2, "the pos column must be real with 2 or 3 components");
    const Column* radius = h.column("radius");
    const Column* diameter = h.column("diameter");
    const Column* size = radius ? radius : diameter;
    const Real sizeToDiameter = radius ? Real(2) : Real(1);
    const Column* delta = h.column("delta");
    const bool native = delta && h.key("eta");
    if (!native && !size)
        t.fail(2, "Properties needs a radius or diameter column (or delta with an eta key)");
    for (const Column* c : {size, delta})
        if (c && (c->type != 'R' || c->count != 1))
            t.fail(2, "the " + c->name + " column must be one real number");

    const std::size_t n = static_cast<std::size_t>(h.n);
    if (t.count() < n + 2)
        t.fail(t.count() + 1, "unexpected end of file: N = " + std::to_string(n) + " but only " +
                                  std::to_string(t.count() - 2) + " disk lines");
    p.positions.resize(2 * static_cast<Eigen::Index>(n));
    p.delta.resize(static_cast<Eigen::Index>(n));
    Vector<Real> sigma(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lineNo = i + 3;
        const auto tok = splitWhitespace(t.line(lineNo));
        if (tok.size() != static_cast<std::size_t>(h.tokens))
            t.fail(lineNo, std::to_string(tok.size()) + " columns, but Properties declares " +
                               std::to_string(h.tokens));
        const auto k = static_cast<Eigen::Index>(i);
        p.positions[2 * k] = number<Real>(t, lineNo, tok[pos->first], "the x position");
        p.positions[2 * k + 1] = number<Real>(t, lineNo, tok[pos->first + 1], "the y position");
        if (size)
            sigma[k] = sizeToDiameter * number<Real>(t, lineNo, tok[size->first], size->name);
        if (delta)
            p.delta[k] = number<Real>(t, lineNo, tok[delta->first], "delta");
    }

    if (native) {
        p.eta = keyNumber<Real>(t, h, "eta", Real(0));
        p.meanDiameter = keyNumber<Real>(t, h, "mean_diameter", Real(1));
    } else {
        // A foreign file: keep its diameters exactly as sizes, expressed as eta = 1 around their
        // mean, so that polydispersity strain still has a meaning.
        p.eta = 1;
        p.meanDiameter = sigma.sum() / Real(n);
        if (p.meanDiameter > 0)
            for (Eigen::Index k = 0; k < sigma.size(); ++k)
                p.delta[k] = sigma[k] / p.meanDiameter - Real(1);
    }
    try {
        p.validate();
    } catch (const BadInput& e) {
        throw BadInput("'" + t.path() + "': " + e.what());
    }
    if (native && size)
        for (int i = 0; i < p.size(); ++i)
            // Other tools may rewrite the column with fewer digits (ASE keeps 8 decimals); a
            // larger difference means delta, eta and the sizes contradict each other.
            if (std::abs(sigma[i] - p.diameter(i)) > Real(1e-6) * p.diameter(i))
                t.fail(static_cast<std::size_t>(i) + 3,
                       "the " + size->name + " disagrees with mean_diameter (1 + eta delta)");
    return p;
}

// ---- writing ---------------------------------------------------------------------------------

template <class Real>
std::string format(const Packing<Real>& p, const std::string& extraKeys = "") {
    std::string out;
    out.reserve(static_cast<std::size_t>(p.size()) * (4 * (kDigits<Real> + 8) + 8) + 512);
    out += std::to_string(p.size());
    out += "\nLattice=\"";
    const Real lattice[9] = {p.box.Lx, 0, 0, p.box.gamma * p.box.Lx, p.box.Ly, 0, 0, 0, 1};
    for (int k = 0; k < 9; ++k) {
        if (k)
            out += ' ';
        appendNumber(out, lattice[k]);
    }
    out += "\" Properties=species:S:1:pos:R:3:radius:R:1:delta:R:1 pbc=\"T T F\" gamma=";
    appendNumber(out, p.box.gamma);
    out += " alpha=";
    appendNumber(out, p.alpha);
    out += " eta=";
    appendNumber(out, p.eta);
    out += " mean_diameter=";
    appendNumber(out, p.meanDiameter);
    out += " seed=" + std::to_string(p.seed);
    out += " precision=" + toString(precisionOf<Real>());
    out += extraKeys.empty() ? "\n" : " " + extraKeys + "\n";
    for (int i = 0; i < p.size(); ++i) {
        out += "X ";
        appendNumber(out, p.positions[2 * i]);
        out += ' ';
        appendNumber(out, p.positions[2 * i + 1]);
        out += " 0 ";
        appendNumber(out, p.diameter(i) / Real(2));
        out += ' ';
        appendNumber(out, p.delta[i]);
        out += '\n';
    }
    return out;
}

// ---- multi-frame files -------------------------------------------------------------------

/// The first line of every frame block (N, the comment line, N disk lines), each N checked
/// against the lines left. Blank lines may end the file.
std::vector<std::size_t> frameStarts(const Text& t) {
    std::vector<std::size_t> starts;
    std::size_t line = 1;
    while (line <= t.count()) {
        bool blankToEnd = true;
        for (std::size_t k = line; k <= t.count() && blankToEnd; ++k)
            blankToEnd = splitWhitespace(t.line(k)).empty();
        if (blankToEnd && !starts.empty())
            break;
        const auto first = splitWhitespace(t.line(line));
        long long n = 0;
        if (first.size() != 1 || !parseWhole(first[0], n) || n <= 0)
            t.fail(line,
                   "a frame must start with the number of disks N, a positive integer; got '" +
                       excerpt(t.line(line)) + "'");
        const std::size_t left = t.count() - line + 1;
        if (static_cast<unsigned long long>(n) > left || left - static_cast<std::size_t>(n) < 2)
            t.fail(t.count() + 1, "unexpected end of file: the frame at line " +
                                      std::to_string(line) + " has N = " + std::to_string(n) +
                                      " but only " + std::to_string(left) + " lines follow");
        starts.push_back(line);
        line += static_cast<std::size_t>(n) + 2;
    }
    if (starts.empty())
        t.fail(1, "missing the number of disks N");
    return starts;
}

/// The packing of one frame block (the whole file for a single frame).
template <class Real>
Packing<Real> readBlock(const Text& t) {
    const Header h = parseHeader(t);
    return inDeclaredPrecision<Real>(declaredPrecision(t, h), t.path(),
                                     [&](auto zero) { return parse<decltype(zero)>(t, h); });
}

template <class Real>
Packing<Real> readFrame(const Text& whole, long frame) {
    const std::vector<std::size_t> starts = frameStarts(whole);
    const std::size_t k = frameIndex(whole.path(), frame, starts.size());
    const std::size_t end = k + 1 < starts.size() ? starts[k + 1] : whole.count() + 1;
    return readBlock<Real>(Text(whole, starts[k], end - starts[k]));
}

} // namespace

template <class Real>
std::string extendedXyzFrameText(const Packing<Real>& p, const std::string& extraKeys) {
    try {
        p.validate();
    } catch (const BadInput& e) {
        throw BadInput(std::string("not writing a frame: ") + e.what());
    }
    return format(p, extraKeys);
}

std::size_t extendedXyzFrameCount(const std::string& path) {
    return frameStarts(Text(path)).size();
}

template <class Real>
Packing<Real> readExtendedXyzFrame(const std::string& path, long frame) {
    return readFrame<Real>(Text(path), frame);
}

template <class Real>
void writeExtendedXyz(const std::string& path, const Packing<Real>& p) {
    try {
        p.validate();
    } catch (const BadInput& e) {
        throw BadInput("not writing '" + path + "': " + e.what());
    }
    writeFileAtomically(path, format(p));
}

Precision extendedXyzPrecision(const std::string& path) {
    const Text t(path);
    return declaredPrecision(t, parseHeader(t)).value_or(Precision::Double);
}

template <class Real>
Packing<Real> readExtendedXyz(const std::string& path) {
    // Precision: io/DeclaredPrecision.hpp.
    return readBlock<Real>(Text(path));
}

template void writeExtendedXyz(const std::string&, const Packing<double>&);
template void writeExtendedXyz(const std::string&, const Packing<long double>&);
template Packing<double> readExtendedXyz(const std::string&);
template Packing<long double> readExtendedXyz(const std::string&);
template std::string extendedXyzFrameText(const Packing<double>&, const std::string&);
template std::string extendedXyzFrameText(const Packing<long double>&, const std::string&);
template Packing<double> readExtendedXyzFrame(const std::string&, long);
template Packing<long double> readExtendedXyzFrame(const std::string&, long);

} // namespace jamscope
