#include "landscape/BoundaryLines.hpp"
#include <algorithm>
#include <map>
#include <numeric>
#include <set>

namespace jamscope {

namespace {

/// Union-find over the boundary edges.
class Components {
public:
    explicit Components(std::size_t n) : parent_(n) {
        std::iota(parent_.begin(), parent_.end(), std::size_t(0));
    }
    std::size_t root(std::size_t i) {
        while (parent_[i] != i)
            i = parent_[i] = parent_[parent_[i]];
        return i;
    }
    void join(std::size_t a, std::size_t b) {
        a = root(a);
        b = root(b);
        if (a != b)
            parent_[std::max(a, b)] = std::min(a, b);
    }

private:
    std::vector<std::size_t> parent_;
};

/// The two grid corners of an edge; corner (c, r) lies between columns c - 1, c and rows r - 1, r.
std::array<std::pair<int, int>, 2> corners(const Boundary& b) {
    if (b.direction == EdgeDirection::Strain)
        return {{{b.column + 1, b.row}, {b.column + 1, b.row + 1}}};
    return {{{b.column, b.row + 1}, {b.column + 1, b.row + 1}}};
}

std::tuple<int, int, int> key(const Boundary& b) {
    return {std::min(b.familyA, b.familyB), std::max(b.familyA, b.familyB), int(b.type)};
}

} // namespace

template <class Real>
void traceLines(const Landscape<Real>& ls, LandscapeAnalysis& a) {
    const std::vector<Boundary>& edges = a.boundaries;
    Components parts(edges.size());
    std::map<std::tuple<int, int, int, int, int>, std::size_t> atCorner;
    for (std::size_t e = 0; e < edges.size(); ++e)
        for (const auto& [c, r] : corners(edges[e])) {
            const auto [f1, f2, t] = key(edges[e]);
            const auto [it, fresh] = atCorner.emplace(std::make_tuple(f1, f2, t, c, r), e);
            if (!fresh)
                parts.join(it->second, e);
        }
    a.lines.clear();
    std::map<std::size_t, std::size_t> lineOf;
    const Axis& qs = ls.spec.strainAxis;
    const Axis& phis = ls.spec.phiAxis;
    for (std::size_t e = 0; e < edges.size(); ++e) {
        const Boundary& b = edges[e];
        const auto [it, fresh] = lineOf.emplace(parts.root(e), a.lines.size());
        // Where the edge is crossed in the plane.
        const bool alongStrain = b.direction == EdgeDirection::Strain;
        const double q = alongStrain ? b.position : qs.value(b.column);
        const double phi = alongStrain ? phis.value(b.row) : b.position;
        const int j2 = b.column + (alongStrain ? 1 : 0), k2 = b.row + (alongStrain ? 0 : 1);
        double p = std::numeric_limits<double>::infinity();
        for (const auto& [j, k] : {std::make_pair(b.column, b.row), std::make_pair(j2, k2)})
            if (ls.cell(j, k).jammed)
                p = std::min(p, static_cast<double>(ls.cell(j, k).pressure));
        if (fresh) {
            BoundaryLine l;
            l.familyA = std::min(b.familyA, b.familyB);
            l.familyB = std::max(b.familyA, b.familyB);
            l.type = b.type;
            l.strainMin = l.strainMax = q;
            l.phiMin = l.phiMax = phi;
            l.pressureMin = p;
            a.lines.push_back(l);
        }
        BoundaryLine& l = a.lines[it->second];
        (alongStrain ? l.strainEdges : l.phiEdges)++;
        l.events += b.events;
        l.strainMin = std::min(l.strainMin, q);
        l.strainMax = std::max(l.strainMax, q);
        l.phiMin = std::min(l.phiMin, phi);
        l.phiMax = std::max(l.phiMax, phi);
        l.pressureMin = std::min(l.pressureMin, p);
    }
}

namespace {

/// Least squares w = w0 + w1 p over the (p, w) rows; w1 = 0 for a single row.
void fitWidth(const std::vector<std::pair<double, double>>& rows, MergePoint& m) {
    const double n = static_cast<double>(rows.size());
    double sp = 0, sw = 0, spp = 0, spw = 0;
    for (const auto& [p, w] : rows) {
        sp += p;
        sw += w;
        spp += p * p;
        spw += p * w;
    }
    const double det = n * spp - sp * sp;
    m.widthPerPressure = det > 0 ? (n * spw - sp * sw) / det : 0.0;
    m.widthAtZeroPressure = (sw - m.widthPerPressure * sp) / n;
}

/// The isostatic families with a point line to family f.
std::vector<int> pointNeighbors(const LandscapeAnalysis& a, int f) {
    std::vector<int> out;
    for (const FamilyNeighbor& n : a.families[f].neighbors)
        if (n.family >= 0 && n.pointEdges > 0 && a.families[n.family].excess() == 0)
            out.push_back(n.family);
    return out;
}

/// The width of family f in each phi row where it lies between point lines to two isostatic
/// families: the distance between the located crossings of its left and right boundaries, with the
/// mean p of its cells in the row.
template <class Real>
std::vector<std::pair<double, double>> wedgeRows(const Landscape<Real>& ls,
                                                 const LandscapeAnalysis& a, int f) {
    std::map<int, std::vector<const Boundary*>> byRow;
    for (const Boundary& b : a.boundaries)
        if (b.direction == EdgeDirection::Strain && (b.familyA == f || b.familyB == f))
            byRow[b.row].push_back(&b);
    std::vector<std::pair<double, double>> rows;
    for (const auto& [k, edges] : byRow) {
        if (edges.size() != 2 || edges[0]->familyB != f || edges[1]->familyA != f)
            continue;
        const Boundary &left = *edges[0], &right = *edges[1];
        const bool pointLines = left.type == ChangeType::Point && right.type == ChangeType::Point;
        if (!pointLines || left.familyA < 0 || right.familyB < 0 ||
            a.families[left.familyA].excess() != 0 || a.families[right.familyB].excess() != 0)
            continue;
        double p = 0;
        for (int j = left.column + 1; j <= right.column; ++j)
            p += static_cast<double>(ls.cell(j, k).pressure);
        rows.emplace_back(p / (right.column - left.column), right.position - left.position);
    }
    return rows;
}

} // namespace

template <class Real>
void findMerges(const Landscape<Real>& ls, LandscapeAnalysis& a) {
    a.merges.clear();
    for (int f = 0; f < static_cast<int>(a.families.size()); ++f) {
        const Family& family = a.families[f];
        const std::vector<int> sides = pointNeighbors(a, f);
        if (family.excess() <= 0 || sides.size() < 2)
            continue;
        MergePoint m;
        m.family = f;
        m.familyA = sides[0];
        m.familyB = sides[1];
        m.pressure = std::numeric_limits<double>::infinity();
        for (int j = family.columnMin; j <= family.columnMax; ++j)
            for (int k = family.rowMin; k <= family.rowMax; ++k)
                if (a.family(j, k) == f && ls.cell(j, k).pressure < m.pressure) {
                    m.pressure = static_cast<double>(ls.cell(j, k).pressure);
                    m.strain = ls.spec.strainAxis.value(j);
                    m.phi = ls.spec.phiAxis.value(k);
                }
        std::vector<std::pair<double, double>> rows = wedgeRows(ls, a, f);
        m.rows = static_cast<int>(rows.size());
        std::sort(rows.begin(), rows.end());
        if (!rows.empty()) {
            m.lowestPressure = rows.front().first;
            m.lowestWidth = rows.front().second;
            rows.resize(std::min(rows.size(), std::max<std::size_t>(2, rows.size() / 4)));
            fitWidth(rows, m);
        }
        a.merges.push_back(m);
    }
}

template void traceLines(const Landscape<double>&, LandscapeAnalysis&);
template void traceLines(const Landscape<long double>&, LandscapeAnalysis&);
template void findMerges(const Landscape<double>&, LandscapeAnalysis&);
template void findMerges(const Landscape<long double>&, LandscapeAnalysis&);

} // namespace jamscope
