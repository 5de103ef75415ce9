#pragma once
// The picture of a landscape, drawn with QPainter into any paint device (the landscape view on
// screen, a PNG of any size, SVG, PDF: widgets/landscape/LandscapeExport.hpp): the families as
// regions (widgets/landscape/LandscapeColors.hpp), contours of constant Sigma
// (widgets/landscape/LandscapeContours.hpp), the lines of point changes (solid black) and of jump
// changes (dashed red on a white casing, widgets/landscape/LandscapeGeometry.hpp), the merge points
// of two point lines, a highlighted family and a neighbour of it, the state shown in the packing
// view and the path of its session, axes with round ticks (widgets/AxisTicks.hpp) and their labels,
// and a legend (or a colour bar of z).
//
// The picture draws one LandscapeScene (the geometry of one map, built by the landscape's thread
// or by setMap) with the colouring, contour spacing and range of the plane chosen here. It is
// drawn in two layers: the base (everything but the overlays) and the overlays (the highlight,
// the state and the path), so that a widget can keep the base and redraw only the overlays when
// the state moves (version() tells when the base changed). Sizes scale with the target:
// one unit is a pixel up to 760 x 520 and grows with larger targets, so an export at twice the
// size is the same picture at twice the resolution.
#include "AxisTicks.hpp"
#include "LandscapeColors.hpp"
#include "LandscapeContours.hpp"
#include "LandscapeScene.hpp"
#include <QPainterPath>
#include <QRectF>
#include <QStringList>
#include <QTransform>
#include <optional>

class QPainter;

namespace jamscope {

class LandscapePicture {
public:
    /// Where the parts go in a target rectangle.
    struct Layout {
        QRectF plot;   ///< the plane
        QRectF legend; ///< the legend column (empty when hidden)
        double scale = 1;
    };

    /// Shows a scene. A scene of the same grid (a landscape filling in) keeps the range and the
    /// highlights; another grid fits the range and clears the highlights. A contour spacing set
    /// stays (the contours are recomputed if the scene has another spacing); the default one
    /// follows the map's range of Sigma.
    void setScene(LandscapeScenePtr scene);
    /// The same for a map whose scene is built here.
    void setMap(LandscapeMapPtr map);
    const LandscapeMapPtr& map() const { return map_; }
    /// The spacing asked for (0: the default).
    double contourSpacingRequest() const { return spacingRequest_; }

    void setColoring(LandscapeColoring coloring);
    LandscapeColoring coloring() const { return coloring_; }
    /// The distance between contour levels (> 0), or 0 for the default spacing
    /// (defaultContourSpacing).
    void setContourSpacing(double spacing);
    double contourSpacing() const { return contours_.spacing; }
    const StressContours& contours() const { return contours_; }
    const std::vector<BoundaryPolyline>& lines() const;
    void setShowContours(bool show);
    bool showContours() const { return showContours_; }
    void setShowLines(bool show);
    bool showLines() const { return showLines_; }
    void setShowLegend(bool show);
    bool showLegend() const { return showLegend_; }

    /// The family whose region is highlighted (the others dimmed), and one neighbour outlined;
    /// -1 for none.
    void setHighlight(int family);
    int highlight() const { return highlight_; }
    void setSecondary(int family);
    int secondary() const { return secondary_; }
    /// The state shown in the packing view, in (strain, phi); none to hide it.
    void setState(std::optional<QPointF> state);
    std::optional<QPointF> state() const { return state_; }
    /// The path of the session, in (strain, phi).
    void setPath(QPolygonF path);
    const QPolygonF& path() const { return path_; }

    /// The part of the plane shown: x the strain, y phi (both increasing).
    void setRange(const QRectF& range);
    QRectF range() const { return range_; }
    /// The grid's extent (cell edges), the range of a fitted view.
    QRectF extent() const;

    Layout layout(const QRectF& target) const;
    /// (strain, phi) -> target coordinates, for a layout.
    QTransform dataToTarget(const Layout& layout) const;
    AxisTicks strainTicks(const Layout& layout) const;
    AxisTicks phiTicks(const Layout& layout) const;
    /// The legend's lines, in order (what it says).
    QStringList legendEntries() const;
    /// The colour of a family's region.
    QColor familyColor(int family) const;

    /// The whole picture: the base, then the overlays.
    void paint(QPainter& painter, const QRectF& target) const;
    void paintBase(QPainter& painter, const QRectF& target) const;
    void paintOverlays(QPainter& painter, const QRectF& target) const;
    /// Changes whenever the base would be drawn differently.
    unsigned long version() const { return version_; }

    /// Colours of the overlays (for image checks).
    static QColor highlightColor();
    static QColor secondaryColor();
    static QColor stateColor();
    static QColor backgroundColor();

private:
    void changed() { ++version_; }
    void paintRegions(QPainter& p, const Layout& l, const QTransform& t) const;
    void paintContours(QPainter& p, const Layout& l, const QTransform& t) const;
    void paintLines(QPainter& p, const Layout& l, const QTransform& t) const;
    void paintHighlights(QPainter& p, const Layout& l, const QTransform& t) const;
    void paintSession(QPainter& p, const Layout& l, const QTransform& t) const;
    void paintAxes(QPainter& p, const Layout& l) const;
    void paintLegend(QPainter& p, const Layout& l) const;
    void paintColorBar(QPainter& p, const Layout& l, double top) const;
    QString strainSymbol() const;

    LandscapeScenePtr scene_;
    LandscapeMapPtr map_;
    LandscapeColoring coloring_ = LandscapeColoring::Network;
    LandscapePalette palette_;
    StressContours contours_; ///< the scene's, or recomputed at the spacing asked for
    double spacingRequest_ = 0;
    unsigned long version_ = 0;
    bool showContours_ = true, showLines_ = true, showLegend_ = true;
    int highlight_ = -1, secondary_ = -1;
    QPainterPath highlightOutline_, secondaryOutline_;
    std::optional<QPointF> state_;
    QPolygonF path_;
    QRectF range_;
};

/// "7·10⁻⁵": a value in scientific notation with superscript digits (3 significant digits).
QString scientificText(double value);

} // namespace jamscope
