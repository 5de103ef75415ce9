#include "io/LammpsDataFile.hpp"
#include "io/AtomicFile.hpp"
#include "io/DeclaredPrecision.hpp"
#include "io/LammpsAtoms.hpp"
#include "packing/ContactNetwork.hpp"
#include "packing/Interaction.hpp"
#include <algorithm>
#include <cctype>
#include <limits>
#include <map>
#include <set>

namespace jamscope {

namespace {

using text::Lines;
using text::splitWhitespace;

// ---- writing ---------------------------------------------------------------------------------

template <class Real>
std::string format(const Packing<Real>& p) {
    using text::appendNumber;
    const ContactNetwork<Real> network(p.size(),
                                       contactsAmong(p, findPairs(p, Real(0.05) * p.meanDiameter)));
    std::string out = "LAMMPS data file written by Jamscope (atom_style hybrid sphere bond; "
                      "docs/formats.md)\n\n";
    auto key = [&](const char* name, auto value) {
        out += std::string("# jamscope ") + name + "=";
        if constexpr (std::is_floating_point_v<decltype(value)>)
            appendNumber(out, value);
        else
            out += value;
        out += '\n';
    };
    key("alpha", p.alpha);
    key("eta", p.eta);
    key("mean_diameter", p.meanDiameter);
    key("gamma", p.box.gamma);
    key("seed", std::to_string(p.seed));
    key("precision", toString(precisionOf<Real>()));
    out += "\n" + std::to_string(p.size()) + " atoms\n1 atom types\n" +
           std::to_string(network.contacts().size()) + " bonds\n2 bond types\n\n0 ";
    appendNumber(out, p.box.Lx);
    out += " xlo xhi\n0 ";
    appendNumber(out, p.box.Ly);
    out += " ylo yhi\n-0.5 0.5 zlo zhi\n";
    appendNumber(out, p.box.gamma * p.box.Lx);
    out += " 0 0 xy xz yz\n\nAtoms # hybrid sphere bond\n\n";
    for (int i = 0; i < p.size(); ++i) {
        out += std::to_string(i + 1) + " 1 ";
        appendNumber(out, p.positions[2 * i]);
        out += ' ';
        appendNumber(out, p.positions[2 * i + 1]);
        out += " 0 ";
        appendNumber(out, p.diameter(i));
        out += " 1 0 # delta=";
        appendNumber(out, p.delta[i]);
        out += '\n';
    }
    if (!network.contacts().empty()) {
        out += "\nBonds\n\n";
        std::size_t k = 0;
        for (const Contact<Real>& c : network.contacts()) {
            const bool backbone = !network.isRattler(c.pair.i) && !network.isRattler(c.pair.j);
            out += std::to_string(++k) + (backbone ? " 1 " : " 2 ") + std::to_string(c.pair.i + 1) +
                   " " + std::to_string(c.pair.j + 1) + "\n";
        }
    }
    return out;
}

// ---- reading: the header ---------------------------------------------------------------------

/// The text of a line before its comment, and the comment after the '#'.
std::pair<std::string_view, std::string_view> splitComment(std::string_view line) {
    const std::size_t hash = line.find('#');
    if (hash == std::string_view::npos)
        return {line, {}};
    return {line.substr(0, hash), line.substr(hash + 1)};
}

using Counts = std::map<std::string, long long>; ///< "atoms", "atom types", ...

long long countOf(const Counts& counts, const std::string& name) {
    const auto it = counts.find(name);
    return it == counts.end() ? 0 : it->second;
}

/// The `# jamscope key=value` comments: key -> (value, line).
using Keys = std::map<std::string, std::pair<std::string, std::size_t>>;

template <class Real>
struct Header {
    Counts counts;
    lammps::Cell<Real> cell;
    Keys jamscope;
    std::set<std::string> seen; ///< the keywords given
    std::size_t body = 0;       ///< the first line of the body
};

/// One Jamscope key from a header comment (" jamscope key=value").
void readJamscopeKey(const Lines& t, std::size_t lineNo, std::string_view comment, Keys& keys) {
    const auto words = splitWhitespace(comment);
    if (words.size() != 2 || words[0] != "jamscope")
        return;
    const std::size_t eq = words[1].find('=');
    if (eq == std::string_view::npos || eq == 0)
        t.fail(lineNo,
               "a '# jamscope' comment must be key=value, got '" + text::excerpt(words[1]) + "'");
    const std::string name(words[1].substr(0, eq));
    if (!keys.emplace(name, std::make_pair(std::string(words[1].substr(eq + 1)), lineNo)).second)
        t.fail(lineNo, "the Jamscope key '" + text::excerpt(name) + "' is given twice");
}

struct HeaderLine {
    std::string keyword;      ///< "atoms", "xlo xhi", ...; "" for a line of the body
    std::size_t expected = 0; ///< the values the keyword takes
    std::size_t given = 0;    ///< the words before it
};

/// The header keyword a line ends with (read_data's list), or none: the line starts the body.
HeaderLine headerLine(const std::vector<std::string_view>& words) {
    static const std::vector<std::pair<std::string, std::size_t>> keywords = {
        {"extra bond per atom", 1},
        {"extra angle per atom", 1},
        {"extra dihedral per atom", 1},
        {"extra improper per atom", 1},
        {"extra special per atom", 1},
        {"atom types", 1},
        {"bond types", 1},
        {"angle types", 1},
        {"dihedral types", 1},
        {"improper types", 1},
        {"xlo xhi", 2},
        {"ylo yhi", 2},
        {"zlo zhi", 2},
        {"xy xz yz", 3},
        {"abc origin", 3},
        {"atoms", 1},
        {"bonds", 1},
        {"angles", 1},
        {"dihedrals", 1},
        {"impropers", 1},
        {"ellipsoids", 1},
        {"lines", 1},
        {"triangles", 1},
        {"bodies", 1},
        {"avec", 3},
        {"bvec", 3},
        {"cvec", 3}};
    for (const auto& [keyword, values] : keywords) {
        const auto kw = splitWhitespace(keyword);
        if (words.size() > kw.size() &&
            std::equal(kw.begin(), kw.end(), words.end() - static_cast<std::ptrdiff_t>(kw.size())))
            return {keyword, values, words.size() - kw.size()};
    }
    return {};
}

template <class Real>
Header<Real> parseHeader(const Lines& t) {
    Header<Real> h;
    if (t.count() < 1)
        t.fail(1, "empty file (a LAMMPS data file starts with a title line)");
    std::size_t n = 2; // the title line is always skipped
    for (; n <= t.count(); ++n) {
        const auto [content, comment] = splitComment(t.line(n));
        readJamscopeKey(t, n, comment, h.jamscope);
        const auto words = splitWhitespace(content);
        if (words.empty())
            continue;
        const HeaderLine l = headerLine(words);
        const std::string& keyword = l.keyword;
        if (keyword.empty())
            break; // the first line that is not a header keyword starts the body
        if (l.given != l.expected)
            t.fail(n, "'" + keyword + "' needs " + std::to_string(l.expected) + " value" +
                          (l.expected > 1 ? "s" : "") + " before it, got " +
                          std::to_string(l.given));
        auto real = [&](std::size_t k) { return t.parse<Real>(n, words[k], keyword); };
        if (keyword == "avec" || keyword == "bvec" || keyword == "cvec" || keyword == "abc origin")
            t.fail(n, "general triclinic boxes (avec, bvec, cvec) are not supported; write the "
                      "box with xlo xhi, ylo yhi and xy xz yz (LAMMPS write_data does)");
        if (keyword == "xlo xhi" || keyword == "ylo yhi" || keyword == "zlo zhi") {
            Real& lo = keyword[0] == 'x' ? h.cell.xlo : keyword[0] == 'y' ? h.cell.ylo : h.cell.zlo;
            Real& hi = keyword[0] == 'x' ? h.cell.xhi : keyword[0] == 'y' ? h.cell.yhi : h.cell.zhi;
            lo = real(0);
            hi = real(1);
        } else if (keyword == "xy xz yz") {
            h.cell.xy = real(0);
            h.cell.xz = real(1);
            h.cell.yz = real(2);
        } else {
            const long long c = t.parse<long long>(n, words[0], "the number of " + keyword);
            if (c < 0)
                t.fail(n, "the number of " + keyword + " is negative");
            h.counts[keyword] = c;
        }
        if (!h.seen.insert(keyword).second)
            t.fail(n, "'" + keyword + "' is given twice");
    }
    for (const char* bound : {"xlo xhi", "ylo yhi"})
        if (!h.seen.count(bound))
            t.fail(n, std::string("the header has no '") + bound + "' line (the box)");
    if (!h.seen.count("zlo zhi")) { // LAMMPS's default, which straddles 0 as 2D needs
        h.cell.zlo = Real(-0.5);
        h.cell.zhi = Real(0.5);
    }
    h.body = n;
    return h;
}

// ---- reading: the Atoms section --------------------------------------------------------------

/// Where a style's values sit on an atom line.
struct Layout {
    std::size_t columns = 0;
    std::size_t id = 0, type = 1, x = 2, diameter = 0;
    bool hasDiameter = false;
};

const std::map<std::string, std::vector<std::string>>& styleColumns() {
    // read_data's table: every style's columns; for hybrid, id type x y z and then each
    // sub-style's other columns, a column two sub-styles share only once.
    static const std::map<std::string, std::vector<std::string>> styles = {
        {"atomic", {"id", "type", "x", "y", "z"}},
        {"sphere", {"id", "type", "diameter", "density", "x", "y", "z"}},
        {"bond", {"id", "molecule", "type", "x", "y", "z"}},
        {"angle", {"id", "molecule", "type", "x", "y", "z"}},
        {"molecular", {"id", "molecule", "type", "x", "y", "z"}},
        {"charge", {"id", "type", "q", "x", "y", "z"}},
        {"full", {"id", "molecule", "type", "q", "x", "y", "z"}},
    };
    return styles;
}

std::string supportedStyles() {
    std::string out;
    for (const auto& [name, columns] : styleColumns())
        out += name + ", ";
    return out + "and hybrid of these";
}

Layout layoutOf(const Lines& t, std::size_t lineNo, std::string_view hint, std::size_t tokens) {
    const auto words = splitWhitespace(hint);
    std::vector<std::string> columns;
    if (words.empty()) {
        if (tokens != 5 && tokens != 8)
            t.fail(lineNo, "the Atoms section does not name its atom style (e.g. 'Atoms # "
                           "sphere'), and its " +
                               std::to_string(tokens) +
                               " columns are not those of atom_style atomic (5)");
        columns = styleColumns().at("atomic");
    } else if (words[0] == "hybrid") {
        if (words.size() < 2)
            t.fail(lineNo - 2, "'Atoms # hybrid' must list its sub-styles, e.g. 'Atoms # hybrid "
                               "sphere bond' (jamscope-cli: --atom-style \"hybrid sphere bond\")");
        columns = {"id", "type", "x", "y", "z"};
        for (std::size_t k = 1; k < words.size(); ++k) {
            const auto it = styleColumns().find(std::string(words[k]));
            if (it == styleColumns().end())
                t.fail(lineNo - 2, "unsupported atom sub-style '" + text::excerpt(words[k]) +
                                       "'; supported: " + supportedStyles());
            for (const std::string& c : it->second)
                if (std::find(columns.begin(), columns.end(), c) == columns.end())
                    columns.push_back(c);
        }
    } else {
        const auto it = styleColumns().find(std::string(words[0]));
        if (it == styleColumns().end())
            t.fail(lineNo - 2, "unsupported atom style '" + text::excerpt(words[0]) +
                                   "'; supported: " + supportedStyles());
        columns = it->second;
    }
    Layout l;
    l.columns = columns.size();
    for (std::size_t k = 0; k < columns.size(); ++k) {
        if (columns[k] == "id")
            l.id = k;
        else if (columns[k] == "type")
            l.type = k;
        else if (columns[k] == "x")
            l.x = k;
        else if (columns[k] == "diameter") {
            l.diameter = k;
            l.hasDiameter = true;
        }
    }
    return l;
}

/// The Atoms section: count lines from first; the delta comments of a Jamscope file into delta.
template <class Real>
lammps::Atoms<Real> parseAtoms(const Lines& t, const Header<Real>& h, std::size_t first,
                               std::size_t count, std::string_view hint, std::vector<Real>* delta) {
    lammps::Atoms<Real> a;
    const Real Lx = h.cell.xhi - h.cell.xlo, Ly = h.cell.yhi - h.cell.ylo;
    Layout layout;
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t n = first + k;
        const auto [content, comment] = splitComment(t.line(n));
        const auto tok = splitWhitespace(content);
        if (k == 0) {
            layout = layoutOf(t, n, hint, tok.size());
            a.id.reserve(count);
        }
        const bool images = tok.size() == layout.columns + 3;
        if (tok.size() != layout.columns && !images)
            t.fail(n, std::to_string(tok.size()) + " columns, but the atom style has " +
                          std::to_string(layout.columns) + " (or " +
                          std::to_string(layout.columns + 3) + " with image flags)");
        a.line.push_back(n);
        a.id.push_back(t.parse<long long>(n, tok[layout.id], "the atom ID"));
        a.type.push_back(t.parse<int>(n, tok[layout.type], "the atom type"));
        if (a.type.back() < 1)
            t.fail(n, "atom type " + std::to_string(a.type.back()) + " is not positive");
        Real x = t.parse<Real>(n, tok[layout.x], "x");
        Real y = t.parse<Real>(n, tok[layout.x + 1], "y");
        if (images) {
            const int ix = t.parse<int>(n, tok[layout.columns], "the image flag nx");
            const int iy = t.parse<int>(n, tok[layout.columns + 1], "the image flag ny");
            x += Real(ix) * Lx + Real(iy) * h.cell.xy;
            y += Real(iy) * Ly;
        }
        a.x.push_back(x);
        a.y.push_back(y);
        a.z.push_back(t.parse<Real>(n, tok[layout.x + 2], "z"));
        if (layout.hasDiameter)
            a.diameter.push_back(t.parse<Real>(n, tok[layout.diameter], "the diameter"));
        if (delta) {
            const auto words = splitWhitespace(comment);
            if (words.size() != 1 || words[0].substr(0, 6) != "delta=")
                t.fail(n, "the file has Jamscope keys, so each atom line ends with '# delta=D'");
            delta->push_back(t.parse<Real>(n, words[0].substr(6), "delta"));
        }
    }
    return a;
}

// ---- reading: the body -----------------------------------------------------------------------

/// How many lines each section has, from the header's counts (read_data's rules).
long long sectionLines(const Lines& t, std::size_t lineNo, const std::string& name,
                       const Counts& counts) {
    static const std::map<std::string, std::string> byCount = {
        {"Atoms", "atoms"},
        {"Velocities", "atoms"},
        {"Masses", "atom types"},
        {"Pair Coeffs", "atom types"},
        {"Atom Type Labels", "atom types"},
        {"Bonds", "bonds"},
        {"Bond Coeffs", "bond types"},
        {"Bond Type Labels", "bond types"},
        {"Angles", "angles"},
        {"Angle Coeffs", "angle types"},
        {"BondBond Coeffs", "angle types"},
        {"BondAngle Coeffs", "angle types"},
        {"Angle Type Labels", "angle types"},
        {"Dihedrals", "dihedrals"},
        {"Dihedral Coeffs", "dihedral types"},
        {"MiddleBondTorsion Coeffs", "dihedral types"},
        {"EndBondTorsion Coeffs", "dihedral types"},
        {"AngleTorsion Coeffs", "dihedral types"},
        {"AngleAngleTorsion Coeffs", "dihedral types"},
        {"BondBond13 Coeffs", "dihedral types"},
        {"Dihedral Type Labels", "dihedral types"},
        {"Impropers", "impropers"},
        {"Improper Coeffs", "improper types"},
        {"AngleAngle Coeffs", "improper types"},
        {"Improper Type Labels", "improper types"},
        {"Ellipsoids", "ellipsoids"},
        {"Lines", "lines"},
        {"Triangles", "triangles"},
    };
    if (name == "PairIJ Coeffs") {
        const long long nt = std::min<long long>(countOf(counts, "atom types"), 1LL << 30);
        return nt * (nt + 1) / 2;
    }
    const auto it = byCount.find(name);
    if (it == byCount.end())
        t.fail(lineNo, "unknown section '" + text::excerpt(name) + "'" +
                           (name == "Bodies" ? " (Bodies sections are not supported)" : ""));
    return countOf(counts, it->second);
}

template <class Real>
Packing<Real> parse(const Lines& t, const LammpsOptions& options) {
    const Header<Real> h = parseHeader<Real>(t);
    const long long atomCount = countOf(h.counts, "atoms");
    if (atomCount > std::numeric_limits<int>::max() / 2)
        t.fail("N = " + std::to_string(atomCount) + " atoms is too large");
    const bool native = !h.jamscope.empty();
    std::optional<lammps::Native<Real>> jamscope;
    if (native) {
        jamscope.emplace();
        auto key = [&](const char* name) -> const std::pair<std::string, std::size_t>& {
            const auto it = h.jamscope.find(name);
            if (it == h.jamscope.end())
                t.fail(std::string("the '# jamscope' keys lack '") + name + "'");
            return it->second;
        };
        auto real = [&](const char* name) {
            return t.parse<Real>(key(name).second, key(name).first, name);
        };
        jamscope->alpha = real("alpha");
        jamscope->eta = real("eta");
        jamscope->meanDiameter = real("mean_diameter");
        jamscope->gamma = real("gamma");
        if (!text::parseWhole(key("seed").first, jamscope->seed))
            t.fail(key("seed").second, "the Jamscope key seed must be a non-negative integer");
    }
    std::optional<lammps::Atoms<Real>> atoms;
    std::size_t n = h.body;
    while (n <= t.count()) {
        const auto [content, comment] = splitComment(t.line(n));
        std::string name;
        for (std::string_view w : splitWhitespace(content))
            name += (name.empty() ? "" : " ") + std::string(w);
        if (name.empty()) {
            ++n;
            continue;
        }
        const long long lines = sectionLines(t, n, name, h.counts);
        // The line after the keyword is always skipped; then the section's lines.
        if (lines < 0 ||
            static_cast<unsigned long long>(lines) > t.count() - std::min(t.count(), n + 1))
            t.fail(t.count() + 1, "unexpected end of file: the " + name + " section at line " +
                                      std::to_string(n) + " needs " + std::to_string(lines) +
                                      " lines");
        if (name == "Atoms") {
            if (atoms)
                t.fail(n, "a second Atoms section");
            const std::string_view style =
                options.atomStyle.empty() ? comment : std::string_view(options.atomStyle);
            atoms = parseAtoms(t, h, n + 2, static_cast<std::size_t>(lines), style,
                               native ? &jamscope->delta : nullptr);
        }
        n += 2 + static_cast<std::size_t>(lines);
    }
    if (!atoms)
        t.fail("no Atoms section");
    return lammps::packingOf(t, h.cell, *atoms, options, jamscope);
}

std::optional<Precision> declaredPrecision(const Lines& t) {
    for (std::size_t n = 2; n <= t.count(); ++n) {
        const auto [content, comment] = splitComment(t.line(n));
        if (!splitWhitespace(content).empty())
            break;
        const auto words = splitWhitespace(comment);
        if (words.size() == 2 && words[0] == "jamscope" && words[1].substr(0, 10) == "precision=") {
            try {
                return parsePrecision(std::string(words[1].substr(10)));
            } catch (const BadInput& e) {
                t.fail(n, e.what());
            }
        }
    }
    return std::nullopt;
}

template <class Real>
Packing<Real> read(const Lines& t, const LammpsOptions& options) {
    return inDeclaredPrecision<Real>(declaredPrecision(t), t.name(),
                                     [&](auto zero) { return parse<decltype(zero)>(t, options); });
}

} // namespace

template <class Real>
std::string lammpsDataText(const Packing<Real>& p) {
    p.validate();
    return format(p);
}

template <class Real>
void writeLammpsData(const std::string& path, const Packing<Real>& p) {
    try {
        p.validate();
    } catch (const BadInput& e) {
        throw BadInput("not writing '" + path + "': " + e.what());
    }
    writeFileAtomically(path, format(p));
}

Precision lammpsDataPrecision(const std::string& path) {
    return declaredPrecision(Lines::read(path)).value_or(Precision::Double);
}

template <class Real>
Packing<Real> readLammpsData(const std::string& path, const LammpsOptions& options) {
    return read<Real>(Lines::read(path), options);
}

std::optional<Packing<double>> tryReadLammpsData(const std::string& bytes,
                                                 const LammpsOptions& options) {
    try {
        return read<double>(Lines("bytes", bytes), options);
    } catch (const BadInput&) {
        return std::nullopt;
    }
}

template std::string lammpsDataText(const Packing<double>&);
template std::string lammpsDataText(const Packing<long double>&);
template void writeLammpsData(const std::string&, const Packing<double>&);
template void writeLammpsData(const std::string&, const Packing<long double>&);
template Packing<double> readLammpsData(const std::string&, const LammpsOptions&);
template Packing<long double> readLammpsData(const std::string&, const LammpsOptions&);

} // namespace jamscope
