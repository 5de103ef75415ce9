#pragma once
// The landscape view: a QWidget that draws a LandscapePicture
// (widgets/landscape/LandscapePicture.hpp) of one immutable LandscapeMap and lets the user explore
// it: the wheel zooms about the cursor, a drag pans, a double click fits the grid; hovering reads
// out the cell under the cursor (strain, phi, family, z, N_c - N_c^iso, Sigma, p); a click on a
// computed cell reports it (cellClicked), which the app answers by loading that cell's exact
// packing. What the picture shows is set here and drawn by paint(), which exporters call with their
// own painter (widgets/landscape/LandscapeExport.hpp). On screen the picture's base is kept in a
// pixmap until it changes, and only the overlays are drawn again when the state shown moves.
//
// Use from the GUI thread only (maps come from the landscape's own thread as immutable pointers).
#include "LandscapePicture.hpp"
#include <QPixmap>
#include <QWidget>

namespace jamscope {

class LandscapeView : public QWidget {
    Q_OBJECT
public:
    explicit LandscapeView(QWidget* parent = nullptr);

    /// Shows the map (see LandscapePicture::setScene for what is kept); null clears the view.
    void setMap(LandscapeMapPtr map);
    /// The same with its scene built elsewhere (the landscape's thread).
    void setScene(LandscapeScenePtr scene);
    LandscapeMapPtr map() const { return picture_.map(); }
    const LandscapePicture& picture() const { return picture_; }

    void setColoring(LandscapeColoring coloring);
    /// The distance between contour levels, 0 for the default one.
    void setContourSpacing(double spacing);
    void setShowContours(bool show);
    void setShowLines(bool show);
    void setShowLegend(bool show);
    void setHighlight(int family);
    void setSecondary(int family);
    void setState(std::optional<QPointF> strainPhi);
    void setPath(QPolygonF strainPhi);

    // ---- view ---------------------------------------------------------------------------------
    /// Shows the whole grid; also on double click. A fitted view stays fitted when a new map of
    /// another grid comes.
    void fitView();
    bool isFitted() const;
    /// Zooms by `factor` (> 1 zooms in) keeping the point under `anchor` (widget pixels).
    void zoomBy(double factor, QPointF anchor);
    /// Moves the content by `delta` widget pixels.
    void panBy(QPointF delta);
    /// Widget pixels <-> (strain, phi).
    QPointF mapToData(QPointF widgetPos) const;
    QPointF mapFromData(QPointF strainPhi) const;
    LandscapePicture::Layout layout() const { return picture_.layout(rect()); }

    /// What hovering at this widget position reads out (empty outside the plot).
    QString readoutAt(QPointF widgetPos) const;
    /// The read-out of the last hover.
    QString readout() const { return readout_; }
    /// The cell (column, row) under a widget position, or false (outside the grid or the plot).
    bool cellAtPosition(QPointF widgetPos, int& column, int& row) const;
    /// The widget position of a cell's centre.
    QPointF cellPosition(int column, int row) const;

    /// Paints the picture of the current view into target (any QPainter).
    void paint(QPainter& painter, const QRectF& target) const { picture_.paint(painter, target); }

    QSize sizeHint() const override { return {560, 420}; }
    QSize minimumSizeHint() const override { return {320, 240}; }

signals:
    void cellClicked(int column, int row);
    void readoutChanged(const QString& text);
    /// The range shown changed (zoom, pan, fit).
    void viewChanged();

protected:
    void paintEvent(QPaintEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void leaveEvent(QEvent* e) override;

private:
    void setReadout(const QString& text);

    LandscapePicture picture_;
    /// The picture's base as last drawn, and the picture version and size it was drawn for: the
    /// overlays (the state moving at each frame) are drawn over it.
    QPixmap base_;
    unsigned long baseVersion_ = 0;
    bool fitted_ = true;
    bool dragging_ = false;
    QPointF pressAt_, lastAt_;
    QString readout_;
};

} // namespace jamscope
