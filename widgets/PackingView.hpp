#pragma once
// The packing view: a QOpenGLWidget that owns a VTK scene (a vtkGenericOpenGLRenderWindow that
// renders straight into the widget's framebuffer, DESIGN.md section 5; no VTK Qt module is
// linked) and draws one immutable Frame: the disks to scale in the sheared periodic cell,
// optional periodic images, the contact network with widths following the forces, the motion
// field dr/dq as arrows, the contacts added and removed at the frame's last event, and optionally
// a second frame overlaid (the states on either side of an event, as in the paper's figures Jump
// and Point, panel (b)).
//
// Geometry is updated in place: one polydata for all disks, two per contact class (contacts as
// quads, and as lines where they are drawn under a pixel and a half wide), one for the arrows,
// each reusing its points, cells and colour arrays from frame to frame; an array is marked
// modified only when it changed, and actors are never rebuilt. What is hidden is not computed.
// Each repaint is one VTK render.
//
// Requires the default QSurfaceFormat of setDefaultSurfaceFormat() set before QApplication exists,
// and an X display (run headless under xvfb-run). Use from the GUI thread only (frames come from
// the engine thread as immutable FramePtr).
#include "session/Frame.hpp"
#include <QColor>
#include <QImage>
#include <QOpenGLWidget>
#include <QPointF>
#include <QString>
#include <memory>
#include <utility>
#include <vector>

namespace jamscope {

enum class DiskColoring { Uniform, Size, Pressure, ContactNumber };

/// "uniform", "size", "pressure", "contacts".
QString toString(DiskColoring c);

class PackingView : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit PackingView(QWidget* parent = nullptr);
    ~PackingView() override;

    /// Sets the OpenGL 3.2 core default surface format VTK needs. Call before QApplication.
    static void setDefaultSurfaceFormat();

    // ---- content ----------------------------------------------------------------------------
    /// Draws the frame (nullptr clears the view). The previous frame is kept to draw the
    /// contacts removed at this frame's last event where they were.
    void setFrame(FramePtr frame);
    FramePtr frame() const;
    /// A second state drawn as dashed disk outlines and dashed contacts (nullptr: none).
    void setOverlay(FramePtr other);
    FramePtr overlay() const;

    /// Rings these disks (the ones picked), in this and every later frame; empty: none.
    void setHighlight(std::vector<int> disks);

    void setColoring(DiskColoring coloring);
    DiskColoring coloring() const;
    void setShowContacts(bool show);
    bool showContacts() const;
    void setShowMotion(bool show);
    bool showMotion() const;
    void setShowImages(bool show);
    bool showImages() const;
    /// The contacts added (green) and removed (red, dashed) at the frame's last event.
    void setShowChanges(bool show);
    bool showChanges() const;

    // ---- view -------------------------------------------------------------------------------
    /// Fits the cell (and the disks sticking out of it) into the view; also on double click.
    /// The view stays fitted across frames and resizes until the user zooms or pans.
    void fitView();
    bool isFitted() const;
    /// Zooms by `factor` (> 1 zooms in) keeping the world point under `anchor` (widget pixels).
    void zoomBy(double factor, QPointF anchor);
    /// Moves the view content by `delta` widget pixels.
    void panBy(QPointF delta);
    /// Widget pixel coordinates <-> world coordinates of the current view.
    QPointF mapToWorld(QPointF widgetPos) const;
    QPointF mapFromWorld(QPointF world) const;

    // ---- picking (world coordinates, no VTK picker) ------------------------------------------
    /// The disk whose drawn circle contains the point (images count when shown), else -1.
    int diskAt(QPointF world) const;
    /// The contact (index in frame()->contacts) whose drawn segment passes within `tolerance`
    /// world units (or within its drawn half width) of the point, else -1.
    int contactAt(QPointF world, double tolerance) const;
    /// What a click at the widget position picks: a contact if contacts are shown and one passes
    /// within a few pixels, unless the click is near a disk centre (where all of a disk's
    /// contacts meet); else the disk containing the point. Returns {disk, contact}, -1 for none.
    std::pair<int, int> pickAt(QPointF widgetPos) const;
    QString describeDisk(int index) const;
    QString describeContact(int contactIndex) const;

    // ---- export and introspection ------------------------------------------------------------
    /// Renders the current scene offscreen into an image of the given size (pixels), independent
    /// of the widget's size. A fitted view is refitted to the image; otherwise the image shows at
    /// least what the widget shows, around the same centre.
    QImage renderImage(QSize size);

    int drawnDisks() const;    ///< disks in the disk geometry (images excluded)
    int drawnContacts() const; ///< contact segments (images and event highlights excluded)
    int drawnArrows() const;
    int drawnAddedContacts() const;
    int drawnRemovedContacts() const;
    int drawnOverlayDisks() const;
    int drawnOverlayContacts() const;
    int drawnImageCopies() const; ///< 8 when periodic images are drawn, else 0
    int drawnHighlights() const;  ///< disks ringed
    bool colorBarVisible() const;
    QString colorBarTitle() const;
    /// Numbered ticks on the colour bar (0 for a uniform field, or contact-number categories).
    int colorBarTickLabels() const;
    /// Colours of the disks under Uniform colouring, of rattlers, of the disk outlines, and of
    /// the background (for image checks).
    static QColor uniformDiskColor();
    static QColor rattlerColor();
    static QColor outlineColor();
    static QColor backgroundColor();
    static QColor highlightColor();

    // ---- timing (for benchmarks) ---------------------------------------------------------------
    // To time a frame end to end: setFrame(), update(), then wait for frameSwapped() (repaint()
    // on a QOpenGLWidget may be coalesced by Qt and is no reliable clock).
    double lastGeometryMilliseconds() const; ///< of the last setFrame / setter rebuild
    double lastPaintMilliseconds() const;    ///< of the last paintGL (VTK render)
    long paintCount() const;

signals:
    void diskPicked(int index);
    void contactPicked(int contactIndex);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace jamscope
