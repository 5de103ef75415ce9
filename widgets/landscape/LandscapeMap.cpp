#include "LandscapeMap.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace jamscope {

const Family* LandscapeMap::family(int index) const {
    return index >= 0 && index < static_cast<int>(analysis.families.size())
               ? &analysis.families[index]
               : nullptr;
}

bool LandscapeMap::cellAt(double strain, double phi, int& column, int& row) const {
    const double j = std::round((strain - spec.strainAxis.start) / spec.strainAxis.step);
    const double k = std::round((phi - spec.phiAxis.start) / spec.phiAxis.step);
    if (!(j >= 0 && j < columns && k >= 0 && k < rows))
        return false;
    column = static_cast<int>(j);
    row = static_cast<int>(k);
    return true;
}

namespace {

/// Every edge between two classes starts untyped; the typed boundaries then say what it is.
void typeEdges(LandscapeMap& m) {
    const int C = m.columns, R = m.rows;
    m.strainEdges.assign(std::size_t(C) * R, EdgeKind::Same); // the last column's stay Same
    m.phiEdges.assign(std::size_t(C) * std::max(R - 1, 0), EdgeKind::Same);
    for (int j = 0; j < C; ++j)
        for (int k = 0; k < R; ++k) {
            if (j + 1 < C && m.cellClass(j, k) != m.cellClass(j + 1, k))
                m.strainEdges[m.cell(j, k)] = EdgeKind::Untyped;
            if (k + 1 < R && m.cellClass(j, k) != m.cellClass(j, k + 1))
                m.phiEdges[std::size_t(j) * (R - 1) + k] = EdgeKind::Untyped;
        }
    for (const Boundary& b : m.analysis.boundaries) {
        const EdgeKind kind = b.type == ChangeType::Point ? EdgeKind::Point : EdgeKind::Jump;
        if (b.direction == EdgeDirection::Strain)
            m.strainEdges[m.cell(b.column, b.row)] = kind;
        else
            m.phiEdges[std::size_t(b.column) * (R - 1) + b.row] = kind;
    }
}

} // namespace

template <class Real>
LandscapeMap makeLandscapeMap(const Landscape<Real>& ls, LandscapeAnalysis analysis) {
    LandscapeMap m;
    m.spec = ls.spec;
    m.precision = toString(precisionOf<Real>());
    m.columns = ls.spec.strainAxis.count;
    m.rows = ls.spec.phiAxis.count;
    m.finishedColumns = ls.finishedColumns();
    m.finishedSeams = ls.finishedSeams();
    m.seams = static_cast<int>(ls.seams.size());
    m.analysis = std::move(analysis);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.stress.assign(std::size_t(m.columns) * m.rows, nan);
    m.pressure.assign(m.stress.size(), nan);
    for (const ColumnResult<Real>& column : ls.columns) {
        if (!column.finished)
            continue;
        for (int k = 0; k < m.rows; ++k) {
            const LandscapeCell<Real>& c = column.cells[k];
            if (!c.computed)
                continue;
            m.stress[m.cell(column.index, k)] = static_cast<double>(c.stress);
            m.pressure[m.cell(column.index, k)] = static_cast<double>(c.pressure);
        }
    }
    typeEdges(m);
    m.sourceDelta.resize(ls.source.delta.size());
    for (int i = 0; i < ls.source.size(); ++i)
        m.sourceDelta[i] = static_cast<double>(ls.source.delta[i]);
    return m;
}

template LandscapeMap makeLandscapeMap(const Landscape<double>&, LandscapeAnalysis);
template LandscapeMap makeLandscapeMap(const Landscape<long double>&, LandscapeAnalysis);

} // namespace jamscope
