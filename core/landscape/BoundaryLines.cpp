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
        // The edge's midpoint in the plane.
        const bool alongStrain = b.direction == EdgeDirection::Strain;
        const double q = qs.value(b.column) + (alongStrain ? qs.step / 2 : 0.0);
        const double phi = phis.value(b.row) + (alongStrain ? 0.0 : phis.step / 2);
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
        std::vector<std::pair<double, double>> rows;
        for (int k = family.rowMin; k <= family.rowMax; ++k) {
            int width = 0;
            double p = 0;
            for (int j = family.columnMin; j <= family.columnMax; ++j) {
                if (a.family(j, k) != f)
                    continue;
                ++width;
                const double pc = static_cast<double>(ls.cell(j, k).pressure);
                p += pc;
                if (pc < m.pressure) {
                    m.pressure = pc;
                    m.strain = ls.spec.strainAxis.value(j);
                    m.phi = ls.spec.phiAxis.value(k);
                }
            }
            if (width > 0)
                rows.emplace_back(p / width, width * ls.spec.strainAxis.step);
        }
        m.rows = static_cast<int>(rows.size());
        fitWidth(rows, m);
        a.merges.push_back(m);
    }
}

template void traceLines(const Landscape<double>&, LandscapeAnalysis&);
template void traceLines(const Landscape<long double>&, LandscapeAnalysis&);
template void findMerges(const Landscape<double>&, LandscapeAnalysis&);
template void findMerges(const Landscape<long double>&, LandscapeAnalysis&);

} // namespace jamscope
