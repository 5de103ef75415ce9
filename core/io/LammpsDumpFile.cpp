#include "io/LammpsDumpFile.hpp"
#include "io/FileFormat.hpp"
#include "io/LammpsAtoms.hpp"
#include <algorithm>
#include <vector>

namespace jamscope {

namespace {

using text::Lines;
using text::splitWhitespace;

/// One snapshot's items: where its box and atoms are.
struct Snapshot {
    std::size_t boxLine = 0;   ///< the "ITEM: BOX BOUNDS" line
    std::size_t atomsLine = 0; ///< the "ITEM: ATOMS" line
    std::size_t atoms = 0;     ///< N
};

std::string_view itemOf(std::string_view line) {
    const std::string_view prefix = "ITEM:";
    if (line.substr(0, prefix.size()) != prefix)
        return {};
    line.remove_prefix(prefix.size());
    while (!line.empty() && line.front() == ' ')
        line.remove_prefix(1);
    return line;
}

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}

/// Every snapshot of the file, each item's size checked against the lines left.
std::vector<Snapshot> scan(const Lines& t) {
    std::vector<Snapshot> snapshots;
    Snapshot current;
    long long atoms = -1; // from the current snapshot's NUMBER OF ATOMS
    std::size_t n = 1;
    auto need = [&](std::size_t lines, const std::string& item) {
        if (t.count() - n < lines)
            t.fail(t.count() + 1, "unexpected end of file: ITEM: " + item + " at line " +
                                      std::to_string(n) + " needs " + std::to_string(lines) +
                                      " more lines");
    };
    while (n <= t.count()) {
        if (splitWhitespace(t.line(n)).empty()) {
            ++n;
            continue;
        }
        const std::string_view item = itemOf(t.line(n));
        if (item.empty())
            t.fail(n, "expected an 'ITEM:' line, got '" + text::excerpt(t.line(n)) + "'");
        if (item == "TIMESTEP" || item == "TIME" || item == "UNITS") {
            need(1, std::string(item));
            n += 2;
        } else if (item == "NUMBER OF ATOMS") {
            need(1, "NUMBER OF ATOMS");
            const auto tok = splitWhitespace(t.line(n + 1));
            if (tok.size() != 1)
                t.fail(n + 1, "the number of atoms must be one integer");
            atoms = t.parse<long long>(n + 1, tok[0], "the number of atoms");
            if (atoms <= 0)
                t.fail(n + 1, "the number of atoms must be positive");
            n += 2;
        } else if (startsWith(item, "BOX BOUNDS")) {
            need(3, "BOX BOUNDS");
            current.boxLine = n;
            n += 4;
        } else if (startsWith(item, "ATOMS")) {
            if (atoms < 0 || current.boxLine == 0)
                t.fail(n, "ITEM: ATOMS before the snapshot's NUMBER OF ATOMS and BOX BOUNDS");
            if (static_cast<unsigned long long>(atoms) > t.count() - n)
                t.fail(t.count() + 1, "unexpected end of file: the snapshot at line " +
                                          std::to_string(n) + " has " + std::to_string(atoms) +
                                          " atoms but only " + std::to_string(t.count() - n) +
                                          " lines follow");
            current.atomsLine = n;
            current.atoms = static_cast<std::size_t>(atoms);
            snapshots.push_back(current);
            n += 1 + current.atoms;
            current = Snapshot{};
            atoms = -1;
        } else {
            t.fail(n, "unknown item 'ITEM: " + text::excerpt(item) + "'");
        }
    }
    if (snapshots.empty())
        t.fail(t.count() + 1, "no snapshot (no 'ITEM: ATOMS')");
    return snapshots;
}

template <class Real>
lammps::Cell<Real> cellOf(const Lines& t, std::size_t line) {
    const auto words = splitWhitespace(itemOf(t.line(line)));
    // "BOX BOUNDS" [xy xz yz] bx by bz
    const bool tilted = words.size() >= 5 && words[2] == "xy";
    const std::size_t flags = tilted ? 5 : 2;
    if (words.size() != flags + 3)
        t.fail(line, "expected 'ITEM: BOX BOUNDS [xy xz yz] xx yy zz' with three boundary flags");
    for (std::size_t k = 0; k < 2; ++k)
        if (words[flags + k] != "pp")
            t.fail(line, std::string("the box must be periodic in ") + (k ? "y" : "x") +
                             " ('pp'), got '" + text::excerpt(words[flags + k]) + "'");
    Real lo[3], hi[3], tilt[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
        const std::size_t n = line + 1 + static_cast<std::size_t>(k);
        const auto tok = splitWhitespace(t.line(n));
        if (tok.size() != (tilted ? 3u : 2u))
            t.fail(n, std::string("expected ") + (tilted ? "three" : "two") + " numbers (bounds" +
                          (tilted ? " and a tilt" : "") + ")");
        lo[k] = t.parse<Real>(n, tok[0], "a lower bound");
        hi[k] = t.parse<Real>(n, tok[1], "an upper bound");
        if (tilted)
            tilt[k] = t.parse<Real>(n, tok[2], "a tilt factor");
    }
    lammps::Cell<Real> c;
    c.xy = tilt[0];
    c.xz = tilt[1];
    c.yz = tilt[2];
    // dump.html: the bounds enclose the tilted box.
    c.xlo = lo[0] - std::min({Real(0), c.xy, c.xz, c.xy + c.xz});
    c.xhi = hi[0] - std::max({Real(0), c.xy, c.xz, c.xy + c.xz});
    c.ylo = lo[1] - std::min(Real(0), c.yz);
    c.yhi = hi[1] - std::max(Real(0), c.yz);
    c.zlo = lo[2];
    c.zhi = hi[2];
    return c;
}

/// The column of one of names, or -1.
long columnOf(const std::vector<std::string_view>& columns,
              std::initializer_list<std::string_view> names) {
    for (std::string_view name : names) {
        const auto it = std::find(columns.begin(), columns.end(), name);
        if (it != columns.end())
            return it - columns.begin();
    }
    return -1;
}

template <class Real>
lammps::Atoms<Real> atomsOf(const Lines& t, const Snapshot& s, const lammps::Cell<Real>& c) {
    auto words = splitWhitespace(itemOf(t.line(s.atomsLine)));
    const std::vector<std::string_view> columns(words.begin() + 1, words.end());
    const long id = columnOf(columns, {"id"}), type = columnOf(columns, {"type"});
    const long ix = columnOf(columns, {"ix"}), iy = columnOf(columns, {"iy"});
    const long diameter = columnOf(columns, {"diameter"}), radius = columnOf(columns, {"radius"});
    // The coordinates: unwrapped, wrapped (with image flags), scaled unwrapped, scaled.
    long x = -1, y = -1, z = -1;
    bool scaled = false, wrapped = false;
    for (const auto& [cx, cy, cz, sc, wr] : {std::make_tuple("xu", "yu", "zu", false, false),
                                             std::make_tuple("x", "y", "z", false, true),
                                             std::make_tuple("xsu", "ysu", "zsu", true, false),
                                             std::make_tuple("xs", "ys", "zs", true, true)}) {
        x = columnOf(columns, {cx});
        y = columnOf(columns, {cy});
        if (x >= 0 && y >= 0) {
            z = columnOf(columns, {cz});
            scaled = sc;
            wrapped = wr;
            break;
        }
    }
    if (x < 0 || y < 0)
        t.fail(s.atomsLine, "the ATOMS columns have no positions (x y, xu yu, xs ys or xsu ysu)");
    if (diameter >= 0 && radius >= 0)
        t.fail(s.atomsLine, "the ATOMS columns give both diameter and radius; give one");
    const Real Lx = c.xhi - c.xlo, Ly = c.yhi - c.ylo, Lz = c.zhi - c.zlo;
    lammps::Atoms<Real> a;
    a.id.reserve(s.atoms);
    for (std::size_t k = 0; k < s.atoms; ++k) {
        const std::size_t n = s.atomsLine + 1 + k;
        const auto tok = splitWhitespace(t.line(n));
        if (tok.size() != columns.size())
            t.fail(n, std::to_string(tok.size()) + " columns, but ITEM: ATOMS names " +
                          std::to_string(columns.size()));
        a.line.push_back(n);
        a.id.push_back(id >= 0 ? t.parse<long long>(n, tok[id], "the atom id")
                               : static_cast<long long>(k + 1));
        a.type.push_back(type >= 0 ? t.parse<int>(n, tok[type], "the atom type") : 1);
        Real px = t.parse<Real>(n, tok[x], std::string(columns[x]));
        Real py = t.parse<Real>(n, tok[y], std::string(columns[y]));
        Real pz = z >= 0 ? t.parse<Real>(n, tok[z], std::string(columns[z])) : Real(0);
        if (scaled) {
            px = c.xlo + px * Lx + py * c.xy;
            py = c.ylo + py * Ly;
            pz = c.zlo + pz * Lz;
        }
        if (wrapped && ix >= 0 && iy >= 0) {
            const int nx = t.parse<int>(n, tok[ix], "ix"), ny = t.parse<int>(n, tok[iy], "iy");
            px += Real(nx) * Lx + Real(ny) * c.xy;
            py += Real(ny) * Ly;
        }
        a.x.push_back(px);
        a.y.push_back(py);
        a.z.push_back(pz);
        if (diameter >= 0)
            a.diameter.push_back(t.parse<Real>(n, tok[diameter], "the diameter"));
        else if (radius >= 0)
            a.diameter.push_back(Real(2) * t.parse<Real>(n, tok[radius], "the radius"));
    }
    return a;
}

template <class Real>
Packing<Real> read(const Lines& t, long frame, const LammpsOptions& options) {
    const std::vector<Snapshot> snapshots = scan(t);
    const Snapshot& s = snapshots[frameIndex(t.name(), frame, snapshots.size())];
    const lammps::Cell<Real> cell = cellOf<Real>(t, s.boxLine);
    return lammps::packingOf<Real>(t, cell, atomsOf(t, s, cell), options, std::nullopt);
}

} // namespace

std::size_t lammpsDumpFrameCount(const std::string& path) {
    return scan(Lines::read(path)).size();
}

template <class Real>
Packing<Real> readLammpsDump(const std::string& path, long frame, const LammpsOptions& options) {
    return read<Real>(Lines::read(path), frame, options);
}

std::optional<Packing<double>> tryReadLammpsDump(const std::string& bytes, long frame,
                                                 const LammpsOptions& options) {
    try {
        return read<double>(Lines("bytes", bytes), frame, options);
    } catch (const BadInput&) {
        return std::nullopt;
    }
}

template Packing<double> readLammpsDump(const std::string&, long, const LammpsOptions&);
template Packing<long double> readLammpsDump(const std::string&, long, const LammpsOptions&);

} // namespace jamscope
