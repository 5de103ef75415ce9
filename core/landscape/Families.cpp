#include "landscape/Families.hpp"
#include <algorithm>

namespace jamscope {

int LandscapeAnalysis::networkIndex(const std::vector<PairImage>& pairs) const {
    const auto it = lookup.find(pairs);
    return it == lookup.end() ? -1 : it->second;
}

namespace {

/// A jammed cell not yet in a family, while the families are being labelled.
constexpr int kUnlabelled = kNotComputed - 1;

int addNetwork(LandscapeAnalysis& a, const NetworkPtr& network) {
    const auto [it, added] = a.lookup.emplace(*network, static_cast<int>(a.networks.size()));
    if (added)
        a.networks.push_back(*network);
    return it->second;
}

/// Every network in the order met along each column: a change's networks before its cell's.
template <class Real>
void numberNetworks(const Landscape<Real>& ls, LandscapeAnalysis& a) {
    a.cellNetwork.assign(std::size_t(a.columns) * a.rows, -1);
    for (const ColumnResult<Real>& column : ls.columns) {
        if (!column.finished)
            continue;
        std::size_t e = 0;
        for (int k = 0; k < a.rows; ++k) {
            for (; e < column.events.size() && column.events[e].cell == k; ++e) {
                addNetwork(a, column.events[e].before);
                addNetwork(a, column.events[e].after);
            }
            const LandscapeCell<Real>& c = column.cells[k];
            if (c.computed)
                a.cellNetwork[std::size_t(column.index) * a.rows + k] = addNetwork(a, c.network);
        }
    }
}

/// Flood fill from (j, k) over 4-neighbours with the same network, all jammed.
template <class Real>
void fill(const Landscape<Real>& ls, LandscapeAnalysis& a, int j, int k, int id) {
    const int network = a.network(j, k);
    std::vector<std::pair<int, int>> stack{{j, k}};
    a.cellFamily[std::size_t(j) * a.rows + k] = id;
    Family f;
    f.network = network;
    const LandscapeCell<Real>& first = ls.cell(j, k);
    f.contacts = first.contacts;
    f.contactsIso = first.contactsIso;
    f.z = first.z;
    f.columnMin = f.columnMax = j;
    f.rowMin = f.rowMax = k;
    f.pressureMin = f.pressureMax = static_cast<double>(first.pressure);
    while (!stack.empty()) {
        const auto [cj, ck] = stack.back();
        stack.pop_back();
        ++f.cells;
        f.columnMin = std::min(f.columnMin, cj);
        f.columnMax = std::max(f.columnMax, cj);
        f.rowMin = std::min(f.rowMin, ck);
        f.rowMax = std::max(f.rowMax, ck);
        const double p = static_cast<double>(ls.cell(cj, ck).pressure);
        f.pressureMin = std::min(f.pressureMin, p);
        f.pressureMax = std::max(f.pressureMax, p);
        const int next[4][2] = {{cj - 1, ck}, {cj + 1, ck}, {cj, ck - 1}, {cj, ck + 1}};
        for (const auto& n : next) {
            if (n[0] < 0 || n[0] >= a.columns || n[1] < 0 || n[1] >= a.rows)
                continue;
            int& label = a.cellFamily[std::size_t(n[0]) * a.rows + n[1]];
            if (label == kUnlabelled && a.network(n[0], n[1]) == network) {
                label = id;
                stack.push_back({n[0], n[1]});
            }
        }
    }
    f.area = f.cells * ls.spec.strainAxis.step * ls.spec.phiAxis.step;
    a.families.push_back(std::move(f));
}

} // namespace

template <class Real>
void labelFamilies(const Landscape<Real>& ls, LandscapeAnalysis& a) {
    a.columns = ls.spec.strainAxis.count;
    a.rows = ls.spec.phiAxis.count;
    numberNetworks(ls, a);
    a.cellFamily.assign(a.cellNetwork.size(), kNotComputed);
    for (int j = 0; j < a.columns; ++j)
        for (int k = 0; k < a.rows; ++k)
            if (a.network(j, k) >= 0)
                a.cellFamily[std::size_t(j) * a.rows + k] =
                    ls.cell(j, k).jammed ? kUnlabelled : kUnjammed;
    for (int j = 0; j < a.columns; ++j)
        for (int k = 0; k < a.rows; ++k)
            if (a.family(j, k) == kUnlabelled)
                fill(ls, a, j, k, static_cast<int>(a.families.size()));
}

void collectNeighbors(LandscapeAnalysis& a) {
    std::vector<std::map<int, FamilyNeighbor>> found(a.families.size());
    auto count = [&](int self, int other, ChangeType type) {
        if (self < 0)
            return;
        FamilyNeighbor& n = found[self][other];
        n.family = other;
        (type == ChangeType::Point ? n.pointEdges : n.jumpEdges)++;
    };
    for (const Boundary& b : a.boundaries) {
        count(b.familyA, b.familyB, b.type);
        count(b.familyB, b.familyA, b.type);
    }
    for (std::size_t f = 0; f < a.families.size(); ++f) {
        a.families[f].neighbors.clear();
        for (const auto& [other, n] : found[f])
            a.families[f].neighbors.push_back(n);
    }
}

template void labelFamilies(const Landscape<double>&, LandscapeAnalysis&);
template void labelFamilies(const Landscape<long double>&, LandscapeAnalysis&);

} // namespace jamscope
