#include "LandscapeContours.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges2D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStripper.h>

namespace jamscope {

namespace {

bool continuousEdge(EdgeKind e) {
    return e == EdgeKind::Same || e == EdgeKind::Point;
}

bool jammed(const LandscapeMap& m, int j, int k) {
    return m.cellClass(j, k) >= 0;
}

/// Sigma is continuous over the square with corners at the cells (j, k) and (j + 1, k + 1).
bool continuousSquare(const LandscapeMap& m, int j, int k) {
    return jammed(m, j, k) && jammed(m, j + 1, k) && jammed(m, j, k + 1) &&
           jammed(m, j + 1, k + 1) && continuousEdge(m.strainEdge(j, k)) &&
           continuousEdge(m.strainEdge(j, k + 1)) && continuousEdge(m.phiEdge(j, k)) &&
           continuousEdge(m.phiEdge(j + 1, k));
}

/// The range of Sigma over the jammed cells; false if there is none.
bool stressRange(const LandscapeMap& m, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (int j = 0; j < m.columns; ++j)
        for (int k = 0; k < m.rows; ++k)
            if (jammed(m, j, k)) {
                lo = std::min(lo, m.stress[m.cell(j, k)]);
                hi = std::max(hi, m.stress[m.cell(j, k)]);
            }
    return lo <= hi;
}

/// The grid as image data: one point per cell, at (column, row), with Sigma (0 where unjammed or
/// not computed; those squares are dropped afterwards).
vtkSmartPointer<vtkImageData> stressImage(const LandscapeMap& m) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(m.columns, m.rows, 1);
    image->SetOrigin(0, 0, 0);
    image->SetSpacing(1, 1, 1);
    vtkNew<vtkDoubleArray> sigma;
    sigma->SetName("stress");
    sigma->SetNumberOfValues(vtkIdType(m.columns) * m.rows);
    // VTK's point order: x (the column) fastest.
    for (int k = 0; k < m.rows; ++k)
        for (int j = 0; j < m.columns; ++j) {
            const double s = m.stress[m.cell(j, k)];
            sigma->SetValue(vtkIdType(k) * m.columns + j, std::isfinite(s) ? s : 0.0);
        }
    image->GetPointData()->SetScalars(sigma);
    return image;
}

/// A contour vertex in grid coordinates, on the grid edge it lies on, recomputed in double: VTK
/// returns float points (7 digits), and its level is where the linear interpolation of Sigma
/// between the edge's two cells crosses it.
QPointF exactVertex(const LandscapeMap& m, double u, double v, double level) {
    const double ru = std::round(u), rv = std::round(v);
    const bool onColumn = std::abs(u - ru) < 1e-3, onRow = std::abs(v - rv) < 1e-3;
    auto cross = [&](int j0, int k0, int j1, int k1, double fallback) {
        const double a = m.stress[m.cell(j0, k0)], b = m.stress[m.cell(j1, k1)];
        return b != a ? std::clamp((level - a) / (b - a), 0.0, 1.0) : fallback;
    };
    if (onColumn && !onRow) {
        const int j = static_cast<int>(ru);
        const int k = std::clamp(static_cast<int>(std::floor(v)), 0, m.rows - 2);
        return {ru, k + cross(j, k, j, k + 1, v - k)};
    }
    if (onRow && !onColumn) {
        const int k = static_cast<int>(rv);
        const int j = std::clamp(static_cast<int>(std::floor(u)), 0, m.columns - 2);
        return {j + cross(j, k, j + 1, k, u - j), rv};
    }
    return {onColumn ? ru : u, onRow ? rv : v};
}

} // namespace

double defaultContourSpacing(const LandscapeMap& map, int levels) {
    double lo = 0, hi = 0;
    if (!stressRange(map, lo, hi) || !(hi > lo) || levels < 1)
        return 0;
    const double raw = (hi - lo) / levels;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / decade;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * decade;
}

StressContours stressContours(const LandscapeMap& m, double spacing, int maxLevels) {
    StressContours out;
    out.spacing = spacing;
    double lo = 0, hi = 0;
    if (!(spacing > 0) || m.columns < 2 || m.rows < 2 || !stressRange(m, lo, hi))
        return out;
    const double first = std::ceil(lo / spacing), last = std::floor(hi / spacing);
    if (last - first + 1 > maxLevels) {
        out.tooMany = true;
        out.levels = static_cast<int>(std::min(last - first + 1, 1e9));
        return out;
    }
    vtkNew<vtkFlyingEdges2D> contour;
    const vtkSmartPointer<vtkImageData> image = stressImage(m);
    contour->SetInputData(image);
    contour->ComputeScalarsOn();
    for (double n = first; n <= last; ++n)
        contour->SetValue(out.levels++, n * spacing + 0.0); // + 0.0: no -0
    contour->Update();
    vtkPolyData* segments = contour->GetOutput();

    // Keep the segments that lie in a square over which Sigma is continuous: each lies in one
    // square, which its midpoint names.
    vtkNew<vtkCellArray> kept;
    vtkNew<vtkIdList> ids;
    vtkCellArray* lines = segments->GetLines();
    lines->InitTraversal();
    while (lines->GetNextCell(ids)) {
        if (ids->GetNumberOfIds() != 2)
            continue;
        double a[3], b[3];
        segments->GetPoint(ids->GetId(0), a);
        segments->GetPoint(ids->GetId(1), b);
        const int j = std::clamp(static_cast<int>(std::floor((a[0] + b[0]) / 2)), 0, m.columns - 2);
        const int k = std::clamp(static_cast<int>(std::floor((a[1] + b[1]) / 2)), 0, m.rows - 2);
        if (continuousSquare(m, j, k))
            kept->InsertNextCell(ids);
    }
    vtkNew<vtkPolyData> masked;
    masked->SetPoints(segments->GetPoints());
    masked->GetPointData()->ShallowCopy(segments->GetPointData());
    masked->SetLines(kept);

    // Joined into polylines, in (strain, phi).
    vtkNew<vtkStripper> stripper;
    stripper->SetInputData(masked);
    stripper->JoinContiguousSegmentsOn();
    stripper->Update();
    vtkPolyData* joined = stripper->GetOutput();
    vtkDataArray* levels = joined->GetPointData()->GetScalars();
    const Axis& qs = m.spec.strainAxis;
    const Axis& phis = m.spec.phiAxis;
    vtkCellArray* polylines = joined->GetLines();
    polylines->InitTraversal();
    while (polylines->GetNextCell(ids)) {
        if (ids->GetNumberOfIds() < 2 || !levels)
            continue;
        // The level of the line, as a multiple of the spacing exactly.
        const double level = std::round(levels->GetTuple1(ids->GetId(0)) / spacing) * spacing;
        QPolygonF line;
        line.reserve(ids->GetNumberOfIds());
        for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
            double p[3];
            joined->GetPoint(ids->GetId(i), p);
            const QPointF g = exactVertex(m, p[0], p[1], level);
            line << QPointF(qs.start + g.x() * qs.step, phis.start + g.y() * phis.step);
        }
        out.lineLevels.push_back(level);
        out.lines.push_back(std::move(line));
    }
    return out;
}

} // namespace jamscope
