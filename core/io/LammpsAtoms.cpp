#include "io/LammpsAtoms.hpp"
#include "Error.hpp"
#include <algorithm>
#include <cmath>
#include <numeric>

namespace jamscope {

std::map<int, double> parseTypeDiameters(const std::string& spec) {
    std::map<int, double> out;
    std::size_t start = 0;
    while (start <= spec.size()) {
        const std::size_t end = std::min(spec.find(',', start), spec.size());
        const std::string item = spec.substr(start, end - start);
        const std::size_t colon = item.find(':');
        int type = 0;
        double d = 0;
        if (colon == std::string::npos || !text::parseWhole(item.substr(0, colon), type) ||
            !text::parseWhole(item.substr(colon + 1), d) || type < 1 || !std::isfinite(d) ||
            !(d > 0))
            throw BadInput("'" + text::excerpt(item) +
                           "' is not TYPE:DIAMETER with an atom type >= 1 and a diameter > 0 "
                           "(e.g. 1:1.0,2:1.4)");
        if (!out.emplace(type, d).second)
            throw BadInput("gives atom type " + std::to_string(type) + " twice");
        start = end + 1;
    }
    return out;
}

namespace lammps {

namespace {

/// The diameters of the atoms in file order: from the file, or from their types.
template <class Real>
std::vector<Real> diametersOf(const text::Lines& t, const Atoms<Real>& atoms,
                              const LammpsOptions& options) {
    if (!atoms.diameter.empty()) {
        if (!options.typeDiameters.empty())
            t.fail("the file gives every atom's size; per-type diameters are for files without "
                   "a diameter or radius column");
        return atoms.diameter;
    }
    if (options.typeDiameters.empty())
        t.fail("the file gives no sizes (no diameter or radius column): give the diameter of "
               "each atom type (jamscope-cli: --type-diameter TYPE:D,...)");
    std::vector<Real> d(atoms.id.size());
    for (std::size_t k = 0; k < d.size(); ++k) {
        const auto it = options.typeDiameters.find(atoms.type[k]);
        if (it == options.typeDiameters.end())
            t.fail(atoms.line[k], "atom type " + std::to_string(atoms.type[k]) +
                                      " has no diameter: give it as --type-diameter " +
                                      std::to_string(atoms.type[k]) + ":D");
        d[k] = static_cast<Real>(it->second);
    }
    return d;
}

/// Atom indices in the order of their IDs; BadInput if an ID repeats.
template <class Real>
std::vector<std::size_t> orderById(const text::Lines& t, const Atoms<Real>& atoms) {
    std::vector<std::size_t> order(atoms.id.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return atoms.id[a] < atoms.id[b]; });
    for (std::size_t k = 1; k < order.size(); ++k)
        if (atoms.id[order[k]] == atoms.id[order[k - 1]])
            t.fail(std::max(atoms.line[order[k]], atoms.line[order[k - 1]]),
                   "atom ID " + std::to_string(atoms.id[order[k]]) + " appears twice (also line " +
                       std::to_string(std::min(atoms.line[order[k]], atoms.line[order[k - 1]])) +
                       ")");
    return order;
}

} // namespace

template <class Real>
Packing<Real> packingOf(const text::Lines& t, const Cell<Real>& cell, const Atoms<Real>& atoms,
                        const LammpsOptions& options, const std::optional<Native<Real>>& native) {
    const std::size_t n = atoms.id.size();
    if (n == 0)
        t.fail("the file has no atoms");
    Packing<Real> p;
    p.box.Lx = cell.xhi - cell.xlo;
    p.box.Ly = cell.yhi - cell.ylo;
    if (!(p.box.Lx > 0) || !(p.box.Ly > 0) || !(cell.zhi > cell.zlo))
        t.fail("the box must have xhi > xlo, yhi > ylo and zhi > zlo");
    if (cell.xz != 0 || cell.yz != 0)
        t.fail("the box is tilted in z (xz or yz is not 0): only 2D packings are read");
    p.box.gamma = cell.xy / p.box.Lx;
    const Real scale = p.box.Lx + p.box.Ly;
    for (std::size_t k = 0; k < n; ++k)
        if (std::abs(atoms.z[k]) > Real(1e-6) * scale)
            t.fail(atoms.line[k], "atom " + std::to_string(atoms.id[k]) +
                                      " has z = " + text::number(atoms.z[k]) +
                                      ": only 2D packings (every z = 0) are read");
    const std::vector<Real> sigma = diametersOf(t, atoms, options);
    const std::vector<std::size_t> order = orderById(t, atoms);

    p.positions.resize(2 * static_cast<Eigen::Index>(n));
    p.delta.resize(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
        p.positions[2 * k] = atoms.x[order[k]];
        p.positions[2 * k + 1] = atoms.y[order[k]];
    }
    if (native) {
        // The key holds gamma to the last bit; it is trusted while it reproduces the tilt.
        const Real tol = Real(8) * std::numeric_limits<Real>::epsilon() *
                         (std::abs(cell.xy) + std::abs(p.box.Lx));
        if (std::abs(native->gamma * p.box.Lx - cell.xy) <= tol)
            p.box.gamma = native->gamma;
        p.alpha = native->alpha;
        p.eta = native->eta;
        p.meanDiameter = native->meanDiameter;
        p.seed = native->seed;
        for (std::size_t k = 0; k < n; ++k)
            p.delta[k] = native->delta[order[k]];
    } else {
        p.eta = 1;
        Real sum = 0;
        for (Real s : sigma)
            sum += s;
        p.meanDiameter = sum / Real(n);
        for (std::size_t k = 0; k < n; ++k)
            p.delta[k] = sigma[order[k]] / p.meanDiameter - Real(1);
    }
    try {
        p.validate();
    } catch (const BadInput& e) {
        t.fail(e.what());
    }
    if (native)
        for (std::size_t k = 0; k < n; ++k)
            if (std::abs(sigma[order[k]] - p.diameter(static_cast<int>(k))) >
                Real(1e-9) * p.diameter(static_cast<int>(k)))
                t.fail(atoms.line[order[k]], "the diameter disagrees with mean_diameter (1 + eta "
                                             "delta) of the file's Jamscope keys");
    return p;
}

template Packing<double> packingOf(const text::Lines&, const Cell<double>&, const Atoms<double>&,
                                   const LammpsOptions&, const std::optional<Native<double>>&);
template Packing<long double> packingOf(const text::Lines&, const Cell<long double>&,
                                        const Atoms<long double>&, const LammpsOptions&,
                                        const std::optional<Native<long double>>&);

} // namespace lammps

} // namespace jamscope
