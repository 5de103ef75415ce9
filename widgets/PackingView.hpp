#pragma once
// The packing view: a QOpenGLWidget that draws the PackingScene of one immutable Frame
// (scene/PackingScene.hpp: the disks to scale in the sheared periodic cell, optional periodic
// images, the contact network with widths following the forces, the motion field dr/dq as
// arrows, the contacts added and removed at the frame's last event, optionally a second frame
// overlaid dashed, the disks picked ringed) with VTK (vtk/VtkSceneDrawer.hpp: a
// vtkGenericOpenGLRenderWindow that renders straight into the widget's framebuffer, DESIGN.md
// section 5; no VTK Qt module is linked), and paints the colour bar and the legend over it with
// QPainter, as the PNG, SVG and PDF exports of the same scene do (render/ScenePainter.hpp). The
// widget keeps the camera (fit, zoom, pan), the mouse and picking.
//
// A change of the frame or of a display option rebuilds only the scene parts it changes, and the
// VTK layers update their arrays in place; each repaint is one VTK render.
//
// Requires the default QSurfaceFormat of setDefaultSurfaceFormat() set before QApplication exists,
// and an X display (run headless under xvfb-run). Use from the GUI thread only (frames come from
// the engine thread as immutable FramePtr).
#include "DiskColors.hpp"
#include "PackingScene.hpp"
#include "SceneView.hpp"
#include "session/Frame.hpp"
#include <QColor>
#include <QImage>
#include <QOpenGLWidget>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <memory>
#include <utility>
#include <vector>

namespace jamscope {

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
    /// What the view draws: its frames and options, to build the same scene elsewhere (the
    /// exports), and the scene itself.
    const scene::SceneInput& sceneInput() const;
    const scene::PackingScene& scene() const;
    /// The view an image of this size shows: a fitted view is refitted to it; otherwise it shows
    /// at least what the widget shows, around the same centre.
    scene::ViewState viewForImage(QSize size) const;
    /// Renders the current scene with VTK offscreen into an image of the given size (pixels),
    /// independent of the widget's size, as viewForImage(size) shows it (the screen's own
    /// rasterization; the exports draw the scene with render/ScenePainter.hpp).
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
    /// The legend's lines (contacts added, removed, the dashed state), empty when none is shown.
    QStringList legendLabels() const;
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
