#pragma once
// The drawn shapes of a landscape: the families' regions and the lines of their boundaries, both
// through the located crossings of the boundaries (the strain or phi of the first located change
// between two cells, to the landscape's refinement; core/landscape/LandscapeAnalysis.hpp), so that
// a region ends on its line rather than on a staircase of cell sides.
//
// The plane is cut into the squares between four cell centres (and half squares along the grid's
// edge, whose outer corners take the class of the cell inside). A square whose corners are in one
// class belongs to it. In a square with several classes, each side between two classes is crossed
// at its boundary's located crossing (at its middle if the boundary is not typed yet), the
// square's centre point is the middle of its crossings, and each corner's class fills the part
// from the corner to the crossings (or midpoints) of its two sides and the centre point. The lines
// join the crossings through the centre point: where two boundaries meet in a square they are
// joined directly (half in the style of each where a jump line turns into a point line); where
// three or four meet, at the centre point; at the grid's edge they run on to the edge.
#include "LandscapeMap.hpp"
#include <QPainterPath>
#include <QPolygonF>
#include <vector>

namespace jamscope {

/// How a boundary is drawn: point changes between two families, jump changes, and the point
/// changes between a family and the unjammed region (the jamming onset, where the first contacts
/// carry a load; the paper's figures draw it as the edge of the white region).
enum class LineStyle { Point, Jump, Jamming };

struct BoundaryPolyline {
    LineStyle style = LineStyle::Point;
    QPolygonF points; ///< in (strain, phi)
};

struct LandscapeRegions {
    std::vector<QPainterPath> families; ///< by family index, in (strain, phi)
    QPainterPath unjammed, notComputed;
};

/// The style of a boundary edge.
LineStyle lineStyle(const Boundary& b);
/// The located crossing of a boundary edge, in (strain, phi), kept between its two cells.
QPointF boundaryCrossing(const LandscapeMap& map, const Boundary& b);

/// The region of every class (they tile the grid's extent without overlapping).
LandscapeRegions landscapeRegions(const LandscapeMap& map);
/// The lines of every typed boundary, chained per style.
std::vector<BoundaryPolyline> boundaryPolylines(const LandscapeMap& map);
/// The edge of a family's region, as segments.
QPainterPath familyOutline(const LandscapeMap& map, int family);

} // namespace jamscope
