#include "io/LandscapeFileCells.hpp"
#include <algorithm>
#include <memory>

namespace jamscope::landscapefile {

namespace {

// ---- the per-cell scalars --------------------------------------------------------------------
// One table for writing and reading, so that the two cannot drift apart.

template <class Real>
std::vector<std::pair<const char*, Real LandscapeCell<Real>::*>> realFields() {
    using C = LandscapeCell<Real>;
    return {{"energy", &C::energy},
            {"pressure", &C::pressure},
            {"stress", &C::stress},
            {"modulus", &C::modulus},
            {"stress_rate", &C::stressRate},
            {"pressure_rate", &C::pressureRate},
            {"phi", &C::phi},
            {"force_balance", &C::forceBalance},
            {"eta", &C::eta}};
}

template <class Real>
std::vector<std::pair<const char*, int LandscapeCell<Real>::*>> intFields() {
    using C = LandscapeCell<Real>;
    return {
        {"contacts", &C::contacts}, {"contacts_iso", &C::contactsIso}, {"rattlers", &C::rattlers}};
}

template <class Real>
std::vector<std::pair<const char*, Real Box<Real>::*>> boxFields() {
    using B = Box<Real>;
    return {{"Lx", &B::Lx}, {"Ly", &B::Ly}, {"gamma", &B::gamma}};
}

} // namespace

template <class Real>
void writeCells(hid_t root, const Landscape<Real>& ls, const LandscapeAnalysis& a) {
    const Group cells = hdf5::createGroup(root, "cells");
    const std::size_t C = a.columns, R = a.rows, n = ls.source.size();
    const std::vector<hsize_t> dims{C, R};
    const LandscapeCell<Real> none;
    auto cellAt = [&](std::size_t j, std::size_t k) -> const LandscapeCell<Real>& {
        const auto& column = ls.columns[j];
        return column.finished && column.cells[k].computed ? column.cells[k] : none;
    };
    auto field = [&](auto get) {
        using T = std::decay_t<decltype(get(none))>;
        std::vector<T> v(C * R);
        for (std::size_t j = 0; j < C; ++j)
            for (std::size_t k = 0; k < R; ++k)
                v[j * R + k] = get(cellAt(j, k));
        return v;
    };
    put(cells, "network", a.cellNetwork, dims);
    put(cells, "family", a.cellFamily, dims);
    put(cells, "jammed", field([](const LandscapeCell<Real>& c) { return c.jammed ? 1 : 0; }),
        dims);
    for (const auto& [name, member] : intFields<Real>())
        put(cells, name, field([m = member](const LandscapeCell<Real>& c) { return c.*m; }), dims);
    put(cells, "status",
        field([](const LandscapeCell<Real>& c) { return static_cast<int>(c.status); }), dims);
    put(cells, "z", field([](const LandscapeCell<Real>& c) { return c.z; }), dims);
    for (const auto& [name, member] : realFields<Real>())
        put(cells, name, field([m = member](const LandscapeCell<Real>& c) { return c.*m; }), dims);
    for (const auto& [name, member] : boxFields<Real>())
        put(cells, name, field([m = member](const LandscapeCell<Real>& c) { return c.box.*m; }),
            dims);
    std::vector<Real> position(C * R * 2 * n, Real(0));
    for (std::size_t j = 0; j < C; ++j)
        for (std::size_t k = 0; k < R; ++k)
            if (const auto& c = cellAt(j, k); c.computed)
                std::copy_n(c.positions.data(), 2 * n, position.begin() + 2 * n * (j * R + k));
    put(cells, "position", position, {C, R, n, 2});
}

void writeNetworks(hid_t root, const LandscapeAnalysis& a) {
    const Group networks = hdf5::createGroup(root, "networks");
    std::vector<std::string> identity;
    std::vector<int> count;
    std::vector<const std::vector<PairImage>*> lists;
    for (const auto& n : a.networks) {
        identity.push_back(networkIdentity(n));
        count.push_back(static_cast<int>(n.size()));
        lists.push_back(&n);
    }
    putStrings(networks, "identity", identity);
    put(networks, "contact_count", count);
    putPairLists(networks, "offset", "contacts", lists);
}

std::vector<NetworkPtr> sharedNetworks(const LandscapeAnalysis& a) {
    std::vector<NetworkPtr> shared;
    for (const auto& net : a.networks)
        shared.push_back(std::make_shared<const std::vector<PairImage>>(net));
    return shared;
}

void readNetworks(const Source& s, LandscapeAnalysis& a, int n) {
    const std::string g = std::string(kRoot) + "/networks/";
    const hsize_t M = tableLength(s, g + "identity");
    const auto identity = getStrings(s, g + "identity", M);
    a.networks = getPairLists(s, g + "offset", g + "contacts", M, n);
    for (hsize_t m = 0; m < M; ++m) {
        if (networkIdentity(a.networks[m]) != identity[m])
            bad(s.path,
                "network " + std::to_string(m) + ": its identity does not match its contacts");
        if (!a.lookup.emplace(a.networks[m], static_cast<int>(m)).second)
            bad(s.path, "network " + std::to_string(m) + " appears twice");
    }
}

template <class Real>
void readCells(const Source& s, Landscape<Real>& ls, LandscapeAnalysis& a) {
    const std::string g = std::string(kRoot) + "/cells/";
    const hsize_t C = a.columns, R = a.rows, n = ls.source.size();
    const std::vector<hsize_t> dims{C, R};
    a.cellNetwork = get<int>(s, g + "network", dims);
    a.cellFamily = get<int>(s, g + "family", dims);
    const auto jammed = get<int>(s, g + "jammed", dims);
    const auto status = get<int>(s, g + "status", dims);
    const auto z = get<double>(s, g + "z", dims);
    std::vector<std::vector<int>> ints;
    for (const auto& field : intFields<Real>())
        ints.push_back(get<int>(s, g + field.first, dims));
    std::vector<std::vector<Real>> reals, box;
    for (const auto& field : realFields<Real>())
        reals.push_back(get<Real>(s, g + field.first, dims));
    for (const auto& field : boxFields<Real>())
        box.push_back(get<Real>(s, g + field.first, dims));
    const auto position = get<Real>(s, g + "position", {C, R, n, 2});
    const int networks = static_cast<int>(a.networks.size());
    const std::vector<NetworkPtr> shared = sharedNetworks(a);
    for (hsize_t j = 0; j < C; ++j) {
        ColumnResult<Real>& column = ls.columns[j];
        if (column.finished)
            column.cells.resize(R);
        for (hsize_t k = 0; k < R; ++k) {
            const hsize_t at = j * R + k;
            const int net = a.cellNetwork[at];
            if (net < -1 || net >= networks || (net >= 0 && !column.finished))
                bad(s.path, "landscape/cells/network of cell (" + std::to_string(j) + ", " +
                                std::to_string(k) + ") is not a network of a finished column");
            if (net < 0)
                continue;
            if (status[at] < 0 || status[at] > static_cast<int>(MinimizationStatus::Unstable))
                bad(s.path, "landscape/cells/status has an unknown value");
            LandscapeCell<Real>& c = column.cells[k];
            c.computed = true;
            c.network = shared[net];
            c.jammed = jammed[at] != 0;
            c.status = static_cast<MinimizationStatus>(status[at]);
            c.z = z[at];
            for (std::size_t f = 0; f < ints.size(); ++f)
                c.*(intFields<Real>()[f].second) = ints[f][at];
            for (std::size_t f = 0; f < reals.size(); ++f)
                c.*(realFields<Real>()[f].second) = reals[f][at];
            for (std::size_t f = 0; f < box.size(); ++f)
                c.box.*(boxFields<Real>()[f].second) = box[f][at];
            c.positions =
                Eigen::Map<const Vector<Real>>(position.data() + 2 * n * at, Eigen::Index(2 * n));
        }
    }
}

template void writeCells(hid_t, const Landscape<double>&, const LandscapeAnalysis&);
template void readCells(const Source&, Landscape<double>&, LandscapeAnalysis&);
template void writeCells(hid_t, const Landscape<long double>&, const LandscapeAnalysis&);
template void readCells(const Source&, Landscape<long double>&, LandscapeAnalysis&);

} // namespace jamscope::landscapefile
