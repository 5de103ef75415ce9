#include "LandscapeGeometry.hpp"
#include <algorithm>
#include <array>
#include <map>

namespace jamscope {

namespace {

/// Where a square's side changes class.
struct Side {
    bool crossed = false;
    QPointF point;     ///< in grid coordinates (cell (j, k) at (j, k))
    int boundary = -1; ///< the typed boundary crossed, -1 if not typed
    bool copy = false; ///< a side on the grid's edge, a copy of the boundary beside it
};

/// A square between four cell centres; corners 0..3 counter-clockwise from the lower left, side i
/// from corner i to corner i + 1.
struct Square {
    std::array<int, 4> cls{};
    std::array<QPointF, 4> corner;
    std::array<Side, 4> side;
    QPointF centre;
    int crossings = 0;
    bool uniform() const { return crossings == 0; }
};

/// A boundary's located crossing in grid coordinates, between its two cells.
QPointF crossingInGrid(const LandscapeMap& m, const Boundary& b) {
    if (b.direction == EdgeDirection::Strain) {
        const double x = (b.position - m.spec.strainAxis.start) / m.spec.strainAxis.step;
        return {std::clamp(x, double(b.column), double(b.column + 1)), double(b.row)};
    }
    const double y = (b.position - m.spec.phiAxis.start) / m.spec.phiAxis.step;
    return {double(b.column), std::clamp(y, double(b.row), double(b.row + 1))};
}

constexpr int dj[4] = {0, 1, 1, 0};
constexpr int dk[4] = {0, 0, 1, 1};

class Squares {
public:
    explicit Squares(const LandscapeMap& m)
        : m_(m), strain_(std::size_t(m.columns) * m.rows, -1),
          phi_(std::size_t(m.columns) * m.rows, -1) {
        const auto& bs = m.analysis.boundaries;
        for (std::size_t i = 0; i < bs.size(); ++i)
            (bs[i].direction == EdgeDirection::Strain ? strain_
                                                      : phi_)[m.cell(bs[i].column, bs[i].row)] =
                static_cast<int>(i);
    }

    /// The square with lower left corner at the cell (cx, cy), cx in [-1, columns - 1] and cy in
    /// [-1, rows - 1], cut to the grid's extent.
    Square square(int cx, int cy) const {
        Square s;
        std::array<std::pair<int, int>, 4> cells;
        for (int i = 0; i < 4; ++i) {
            const int j = cx + dj[i], k = cy + dk[i];
            cells[i] = {std::clamp(j, 0, m_.columns - 1), std::clamp(k, 0, m_.rows - 1)};
            s.cls[i] = m_.cellClass(cells[i].first, cells[i].second);
            s.corner[i] = {std::clamp(double(j), -0.5, m_.columns - 0.5),
                           std::clamp(double(k), -0.5, m_.rows - 0.5)};
        }
        QPointF sum;
        for (int i = 0; i < 4; ++i) {
            const int n = (i + 1) % 4;
            if (s.cls[i] == s.cls[n])
                continue;
            Side& side = s.side[i];
            side.crossed = true;
            const auto [ja, ka] = cells[i];
            const auto [jb, kb] = cells[n];
            side.boundary = ka == kb ? strain_[m_.cell(std::min(ja, jb), ka)]
                                     : phi_[m_.cell(ja, std::min(ka, kb))];
            side.copy = s.corner[i] != QPointF(ja, ka) || s.corner[n] != QPointF(jb, kb);
            // The same point from both squares that share the side (regions are chained by it):
            // the crossing's strain or phi on the side's line, or the side's middle.
            if (side.boundary < 0)
                side.point = (s.corner[i] + s.corner[n]) / 2;
            else if (ka == kb)
                side.point = {crossing(side.boundary).x(), s.corner[i].y()};
            else
                side.point = {s.corner[i].x(), crossing(side.boundary).y()};
            sum += side.point;
            ++s.crossings;
        }
        s.centre = s.crossings > 0 ? sum / s.crossings : (s.corner[0] + s.corner[2]) / 2;
        return s;
    }

    QPointF crossing(int boundary) const {
        return crossingInGrid(m_, m_.analysis.boundaries[boundary]);
    }

    QPointF toData(QPointF g) const {
        return {m_.spec.strainAxis.start + g.x() * m_.spec.strainAxis.step,
                m_.spec.phiAxis.start + g.y() * m_.spec.phiAxis.step};
    }

    const LandscapeMap& map() const { return m_; }

private:
    const LandscapeMap& m_;
    std::vector<int> strain_, phi_; ///< boundary index by its first cell
};

/// The line graph: nodes are the boundaries' crossings (node i: boundary i), the squares' centre
/// points and the edge copies.
struct Graph {
    std::vector<QPointF> nodes;
    struct Arc {
        int a, b;
        LineStyle style;
    };
    std::vector<Arc> arcs;

    int add(QPointF p) {
        nodes.push_back(p);
        return static_cast<int>(nodes.size()) - 1;
    }
    void join(int a, int b, LineStyle style) { arcs.push_back({a, b, style}); }
};

/// The node of a typed side: its boundary's crossing, or a new node for a copy on the grid's edge.
int sideNode(Graph& g, const Side& side) {
    return side.copy ? g.add(side.point) : side.boundary;
}

Graph lineGraph(const Squares& sq) {
    const LandscapeMap& m = sq.map();
    const auto& bs = m.analysis.boundaries;
    Graph g;
    for (std::size_t i = 0; i < bs.size(); ++i)
        g.add(sq.crossing(static_cast<int>(i)));
    for (int cx = -1; cx < m.columns; ++cx)
        for (int cy = -1; cy < m.rows; ++cy) {
            const Square s = sq.square(cx, cy);
            std::vector<int> typed;
            for (int i = 0; i < 4; ++i)
                if (s.side[i].crossed && s.side[i].boundary >= 0)
                    typed.push_back(i);
            if (typed.empty())
                continue;
            if (s.crossings == 2 && typed.size() == 2) {
                const Side &a = s.side[typed[0]], &b = s.side[typed[1]];
                const LineStyle sa = lineStyle(bs[a.boundary]), sb = lineStyle(bs[b.boundary]);
                const int na = sideNode(g, a), nb = sideNode(g, b);
                if (sa == sb) {
                    g.join(na, nb, sa);
                } else {
                    const int mid = g.add(s.centre);
                    g.join(na, mid, sa);
                    g.join(mid, nb, sb);
                }
                continue;
            }
            const int centre = g.add(s.centre);
            for (const int i : typed)
                g.join(sideNode(g, s.side[i]), centre, lineStyle(bs[s.side[i].boundary]));
        }
    return g;
}

/// The arcs of one style chained into polylines: from every node where a chain ends or branches,
/// then around the closed loops that are left.
std::vector<std::vector<int>> chains(const Graph& g, LineStyle style) {
    std::vector<std::vector<int>> arcsAt(g.nodes.size());
    for (std::size_t i = 0; i < g.arcs.size(); ++i)
        if (g.arcs[i].style == style) {
            arcsAt[g.arcs[i].a].push_back(static_cast<int>(i));
            arcsAt[g.arcs[i].b].push_back(static_cast<int>(i));
        }
    std::vector<char> used(g.arcs.size(), 0);
    std::vector<std::vector<int>> out;
    auto walk = [&](int start, int arc) {
        std::vector<int> nodes{start};
        int at = start;
        while (arc >= 0 && !used[arc]) {
            used[arc] = 1;
            at = g.arcs[arc].a == at ? g.arcs[arc].b : g.arcs[arc].a;
            nodes.push_back(at);
            arc = -1;
            if (arcsAt[at].size() == 2)
                for (const int next : arcsAt[at])
                    if (!used[next])
                        arc = next;
        }
        out.push_back(std::move(nodes));
    };
    for (std::size_t n = 0; n < g.nodes.size(); ++n)
        if (arcsAt[n].size() != 2)
            for (const int arc : arcsAt[n])
                if (!used[arc])
                    walk(static_cast<int>(n), arc);
    for (std::size_t i = 0; i < g.arcs.size(); ++i)
        if (g.arcs[i].style == style && !used[i])
            walk(g.arcs[i].a, static_cast<int>(i));
    return out;
}

/// A piece of the edge of one class's region, with the region on its left: in a square, from the
/// crossing after a run of the class's corners to the centre point and on to the crossing before
/// it; or a part of the grid's outer edge.
using Piece = std::vector<QPointF>;

/// The pieces of every class (families first, then unjammed, then not computed).
std::vector<std::vector<Piece>> regionPieces(const Squares& sq) {
    const LandscapeMap& m = sq.map();
    const int families = static_cast<int>(m.analysis.families.size());
    auto slot = [&](int cls) {
        return cls >= 0 ? cls : cls == kUnjammed ? families : families + 1;
    };
    std::vector<std::vector<Piece>> pieces(families + 2);
    const double right = m.columns - 0.5, top = m.rows - 0.5;
    auto onEdge = [&](QPointF a, QPointF b) {
        return (a.x() == b.x() && (a.x() == -0.5 || a.x() == right)) ||
               (a.y() == b.y() && (a.y() == -0.5 || a.y() == top));
    };
    for (int cx = -1; cx < m.columns; ++cx)
        for (int cy = -1; cy < m.rows; ++cy) {
            const Square s = sq.square(cx, cy);
            for (int i = 0; i < 4; ++i) {
                const int n = (i + 1) % 4;
                if (!onEdge(s.corner[i], s.corner[n]))
                    continue;
                if (s.cls[i] == s.cls[n]) {
                    pieces[slot(s.cls[i])].push_back({s.corner[i], s.corner[n]});
                } else {
                    pieces[slot(s.cls[i])].push_back({s.corner[i], s.side[i].point});
                    pieces[slot(s.cls[n])].push_back({s.side[i].point, s.corner[n]});
                }
            }
            if (s.uniform())
                continue;
            // Each run of corners of one class (counter-clockwise, from corner i to corner e):
            // its part of the square ends at the crossings of the sides before and after it.
            for (int i = 0; i < 4; ++i) {
                if (s.cls[(i + 3) % 4] == s.cls[i])
                    continue;
                int e = i;
                while (s.cls[(e + 1) % 4] == s.cls[i])
                    e = (e + 1) % 4;
                pieces[slot(s.cls[i])].push_back(
                    {s.side[e].point, s.centre, s.side[(i + 3) % 4].point});
            }
        }
    return pieces;
}

/// The pieces chained into closed loops, each piece continuing where the last one ended.
QPainterPath loops(const Squares& sq, const std::vector<Piece>& pieces) {
    std::map<std::pair<double, double>, std::vector<int>> starting;
    for (std::size_t i = 0; i < pieces.size(); ++i)
        starting[{pieces[i].front().x(), pieces[i].front().y()}].push_back(static_cast<int>(i));
    std::vector<char> used(pieces.size(), 0);
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    for (std::size_t first = 0; first < pieces.size(); ++first) {
        if (used[first])
            continue;
        path.moveTo(sq.toData(pieces[first].front()));
        for (int at = static_cast<int>(first); at >= 0;) {
            used[at] = 1;
            for (std::size_t k = 1; k < pieces[at].size(); ++k)
                path.lineTo(sq.toData(pieces[at][k]));
            const QPointF end = pieces[at].back();
            at = -1;
            const auto it = starting.find({end.x(), end.y()});
            if (it != starting.end())
                for (const int next : it->second)
                    if (!used[next]) {
                        at = next;
                        break;
                    }
        }
        path.closeSubpath();
    }
    return path;
}

} // namespace

LineStyle lineStyle(const Boundary& b) {
    if (b.type == ChangeType::Jump)
        return LineStyle::Jump;
    return b.familyA == kUnjammed || b.familyB == kUnjammed ? LineStyle::Jamming : LineStyle::Point;
}

QPointF boundaryCrossing(const LandscapeMap& m, const Boundary& b) {
    const QPointF g = crossingInGrid(m, b);
    return {m.spec.strainAxis.start + g.x() * m.spec.strainAxis.step,
            m.spec.phiAxis.start + g.y() * m.spec.phiAxis.step};
}

LandscapeRegions landscapeRegions(const LandscapeMap& m) {
    LandscapeRegions r;
    if (m.columns < 1 || m.rows < 1) {
        r.families.resize(m.analysis.families.size());
        return r;
    }
    const Squares sq(m);
    const std::vector<std::vector<Piece>> pieces = regionPieces(sq);
    const std::size_t families = m.analysis.families.size();
    for (std::size_t f = 0; f < families; ++f)
        r.families.push_back(loops(sq, pieces[f]));
    r.unjammed = loops(sq, pieces[families]);
    r.notComputed = loops(sq, pieces[families + 1]);
    return r;
}

std::vector<BoundaryPolyline> boundaryPolylines(const LandscapeMap& m) {
    std::vector<BoundaryPolyline> out;
    if (m.columns < 1 || m.rows < 1)
        return out;
    const Squares sq(m);
    const Graph g = lineGraph(sq);
    for (const LineStyle style : {LineStyle::Jamming, LineStyle::Point, LineStyle::Jump})
        for (const std::vector<int>& chain : chains(g, style)) {
            BoundaryPolyline line;
            line.style = style;
            for (const int n : chain)
                line.points << sq.toData(g.nodes[n]);
            out.push_back(std::move(line));
        }
    return out;
}

QPainterPath familyOutline(const LandscapeMap& m, int family) {
    QPainterPath o;
    const Family* f = m.family(family);
    if (!f)
        return o;
    const Squares sq(m);
    // The squares that touch the family's cells.
    for (int cx = f->columnMin - 1; cx <= f->columnMax; ++cx)
        for (int cy = f->rowMin - 1; cy <= f->rowMax; ++cy) {
            const Square s = sq.square(cx, cy);
            if (s.uniform())
                continue;
            for (int i = 0; i < 4; ++i)
                if ((s.cls[i] == family) != (s.cls[(i + 1) % 4] == family)) {
                    o.moveTo(sq.toData(s.side[i].point));
                    o.lineTo(sq.toData(s.centre));
                }
        }
    return o;
}

} // namespace jamscope
