#include "PackingView.hpp"
#include "ColorBarPainter.hpp"
#include "LegendPainter.hpp"
#include "ScenePainter.hpp"
#include "ScenePicking.hpp"
#include "SceneStyle.hpp"
#include "VtkSceneDrawer.hpp"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QOpenGLTexture>
#include <QOpenGLTextureBlitter>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkGenericOpenGLRenderWindow.h>

#include <algorithm>
#include <cmath>

namespace jamscope {

using namespace scene;

QString toString(DiskColoring c) {
    return QString::fromStdString(coloringName(c));
}

namespace {

constexpr double kPickPixels = 4;

double aspectOf(const QWidget* w) {
    return double(std::max(1, w->width())) / std::max(1, w->height());
}

} // namespace

struct PackingView::Impl {
    PackingView* q;
    vtkview::VtkSceneDrawer drawer;
    SceneInput input;
    PackingScene scene;
    ViewState view;
    bool fitted = true;
    bool initialized = false;
    QMetaObject::Connection contextConnection;

    QPointF pressPos, lastPos;
    bool pressed = false, dragging = false;

    double geometryMs = 0, paintMs = 0;
    long paints = 0;
    double exportWorldPerPixel = 0; ///< set while rendering an image of another size

    // The colour bar and the legend, painted by QPainter into an image (as the exports paint
    // them) and blitted over VTK's render: redrawn only when what they show or the size changes.
    struct Decorations {
        ColorScale scale;
        std::vector<LegendEntry> legend;
        QSize pixels;
        bool operator==(const Decorations& o) const {
            return scale == o.scale && legend == o.legend && pixels == o.pixels;
        }
    };
    Decorations decorated;
    std::unique_ptr<QOpenGLTexture> decorationTexture;
    QOpenGLTextureBlitter blitter;

    explicit Impl(PackingView* owner) : q(owner) {}

    double worldPerPixel() const {
        return exportWorldPerPixel > 0 ? exportWorldPerPixel
                                       : 2 * view.halfHeight / std::max(1, q->height());
    }
    /// Rebuilds these parts of the scene and their layers. A fitted view is refitted first (the
    /// colour bar takes room), so that what depends on the pixel size has the new one.
    void rebuild(unsigned parts) {
        buildScene(input, scene, parts);
        refit();
        drawer.update(scene, parts, worldPerPixel());
    }
    /// Refits a fitted view (after the frame, the colour bar or the widget size changed).
    void refit() {
        if (fitted)
            view = scene::fitView(scene, aspectOf(q));
    }
    /// After a zoom: contacts are at least a pixel wide, so their geometry follows the scale.
    void scaleChanged() { drawer.setWorldPerPixel(scene, worldPerPixel()); }
    bool hasDecorations() const { return scene.hasColorBar() || !scene.legend().empty(); }
    void drawDecorations(QSize pixels, double dpr);
    void releaseGl() {
        decorationTexture.reset();
        if (blitter.isCreated())
            blitter.destroy();
        decorated = {};
    }
};

void PackingView::Impl::drawDecorations(QSize pixels, double dpr) {
    const Decorations now{scene.colorScale, scene.legend(), pixels};
    if (!decorationTexture || !(now == decorated)) {
        QImage image(pixels, QImage::Format_RGBA8888_Premultiplied);
        image.fill(Qt::transparent);
        {
            QPainter p(&image);
            p.scale(dpr, dpr);
            render::paintDecorations(p, scene, QSizeF(pixels) / dpr);
        }
        decorationTexture =
            std::make_unique<QOpenGLTexture>(image, QOpenGLTexture::DontGenerateMipMaps);
        decorated = now;
    }
    if (!blitter.isCreated() && !blitter.create())
        return;
    QOpenGLFunctions* gl = QOpenGLContext::currentContext()->functions();
    const GLboolean blend = gl->glIsEnabled(GL_BLEND);
    gl->glViewport(0, 0, pixels.width(), pixels.height());
    gl->glEnable(GL_BLEND);
    gl->glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // premultiplied
    blitter.bind();
    const QRect target(QPoint(0, 0), pixels);
    blitter.blit(decorationTexture->textureId(),
                 QOpenGLTextureBlitter::targetTransform(target, target),
                 QOpenGLTextureBlitter::OriginTopLeft);
    blitter.release();
    if (!blend)
        gl->glDisable(GL_BLEND);
}

PackingView::PackingView(QWidget* parent) : QOpenGLWidget(parent), d(new Impl(this)) {
    setMinimumSize(120, 120);
    setFocusPolicy(Qt::StrongFocus);
    d->input.options = SceneOptions{}; // uniform colouring, contacts and changes shown
}

PackingView::~PackingView() {
    QObject::disconnect(d->contextConnection); // it would fire in ~QOpenGLWidget, after d
    if (d->initialized) {
        makeCurrent();
        d->releaseGl();
        d->drawer.window()->Finalize();
        doneCurrent();
    }
}

void PackingView::setDefaultSurfaceFormat() {
    QSurfaceFormat f = QSurfaceFormat::defaultFormat();
    f.setRenderableType(QSurfaceFormat::OpenGL);
    f.setVersion(3, 2);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setRedBufferSize(8);
    f.setGreenBufferSize(8);
    f.setBlueBufferSize(8);
    f.setAlphaBufferSize(8);
    f.setDepthBufferSize(24);
    f.setStencilBufferSize(8);
    // No multisampling: VTK draws straight into the widget's framebuffer, and under llvmpipe a
    // multisampled one (and Qt's resolve of it every frame) costs more than drawing the packing.
    f.setSamples(0);
    QSurfaceFormat::setDefaultFormat(f);
}

void PackingView::setFrame(FramePtr frame) {
    QElapsedTimer t;
    t.start();
    if (frame != d->input.frame) {
        d->input.previous = d->input.frame;
        d->input.frame = std::move(frame);
    }
    d->rebuild(AllParts);
    d->geometryMs = t.nsecsElapsed() * 1e-6;
    update();
}

FramePtr PackingView::frame() const {
    return d->input.frame;
}

void PackingView::setOverlay(FramePtr other) {
    d->input.overlay = std::move(other);
    if (d->input.frame)
        d->rebuild(OverlayPart);
    update();
}

FramePtr PackingView::overlay() const {
    return d->input.overlay;
}

void PackingView::setHighlight(std::vector<int> disks) {
    d->input.highlighted = std::move(disks);
    if (d->input.frame)
        d->rebuild(HighlightPart);
    update();
}

int PackingView::drawnHighlights() const {
    return static_cast<int>(d->scene.highlights.size());
}

QColor PackingView::highlightColor() {
    return render::toQColor(kHighlight);
}

void PackingView::setColoring(DiskColoring coloring) {
    if (coloring == d->input.options.coloring)
        return;
    d->input.options.coloring = coloring;
    d->rebuild(ColorsPart);
    d->scaleChanged(); // the colour bar takes room: the fit, and the pixel size, change
    update();
}

DiskColoring PackingView::coloring() const {
    return d->input.options.coloring;
}

void PackingView::setShowContacts(bool show) {
    if (show == d->input.options.contacts)
        return;
    d->input.options.contacts = show;
    d->rebuild(ContactsPart | OverlayPart);
    update();
}

bool PackingView::showContacts() const {
    return d->input.options.contacts;
}

void PackingView::setShowMotion(bool show) {
    if (show == d->input.options.motion)
        return;
    d->input.options.motion = show;
    d->rebuild(ArrowsPart);
    update();
}

bool PackingView::showMotion() const {
    return d->input.options.motion;
}

void PackingView::setShowImages(bool show) {
    if (show == d->input.options.images)
        return;
    d->input.options.images = show;
    d->rebuild(0);
    update();
}

bool PackingView::showImages() const {
    return d->input.options.images;
}

void PackingView::setShowChanges(bool show) {
    if (show == d->input.options.changes)
        return;
    d->input.options.changes = show;
    d->rebuild(ChangesPart);
    update();
}

bool PackingView::showChanges() const {
    return d->input.options.changes;
}

void PackingView::fitView() {
    d->fitted = true;
    d->refit();
    d->scaleChanged();
    update();
}

bool PackingView::isFitted() const {
    return d->fitted;
}

void PackingView::zoomBy(double factor, QPointF anchor) {
    if (!(factor > 0))
        return;
    const QPointF p = mapToWorld(anchor);
    const double size = d->scene.empty ? 1.0 : std::max(d->scene.cell.Lx, d->scene.cell.Ly);
    ViewState& v = d->view;
    const double h = std::clamp(v.halfHeight / factor, 1e-4 * size, 1e3 * size);
    const double s = h / v.halfHeight;
    v.cx = p.x() - (p.x() - v.cx) * s;
    v.cy = p.y() - (p.y() - v.cy) * s;
    v.halfHeight = h;
    d->fitted = false;
    d->scaleChanged();
    update();
}

void PackingView::panBy(QPointF delta) {
    const double s = d->worldPerPixel();
    d->view.cx -= delta.x() * s;
    d->view.cy += delta.y() * s;
    d->fitted = false;
    update();
}

QPointF PackingView::mapToWorld(QPointF p) const {
    const Point w = ViewTransform(d->view, width(), height()).toWorld(p.x(), p.y());
    return {w.x, w.y};
}

QPointF PackingView::mapFromWorld(QPointF w) const {
    const Point p = ViewTransform(d->view, width(), height()).toPixel(w.x(), w.y());
    return {p.x, p.y};
}

int PackingView::diskAt(QPointF world) const {
    return scene::diskAt(d->scene, world.x(), world.y());
}

int PackingView::contactAt(QPointF world, double tolerance) const {
    return scene::contactAt(d->scene, world.x(), world.y(), tolerance);
}

std::pair<int, int> PackingView::pickAt(QPointF widgetPos) const {
    if (d->scene.empty)
        return {-1, -1};
    const QPointF w = mapToWorld(widgetPos);
    return scene::pickAt(d->scene, w.x(), w.y(), kPickPixels * d->worldPerPixel());
}

QString PackingView::describeDisk(int i) const {
    const FramePtr& frame = d->input.frame;
    if (!frame || i < 0 || i >= frame->size())
        return {};
    const Frame& f = *frame;
    const bool rattler = i < int(f.rattler.size()) && f.rattler[i];
    QString s = QString("disk %1: diameter %2, at (%3, %4)")
                    .arg(i)
                    .arg(f.diameter[i], 0, 'g', 6)
                    .arg(f.x[i], 0, 'g', 6)
                    .arg(f.y[i], 0, 'g', 6);
    if (i < int(f.contactNumber.size()))
        s += QString(", %1 contacts").arg(f.contactNumber[i]);
    s += QString(", pressure %1").arg(diskPressureOf(f, i), 0, 'g', 4);
    if (rattler)
        s += ", rattler";
    return s;
}

QString PackingView::describeContact(int k) const {
    const FramePtr& frame = d->input.frame;
    if (!frame || k < 0 || k >= int(frame->contacts.size()))
        return {};
    const FrameContact& c = frame->contacts[k];
    QString s = QString("contact %1: disks %2-%3").arg(k).arg(c.i).arg(c.j);
    if (c.n1 != 0 || c.n2 != 0)
        s += QString(" (image %1, %2)").arg(c.n1).arg(c.n2);
    s += QString(", force %1, overlap %2").arg(c.force, 0, 'g', 4).arg(c.overlap, 0, 'g', 4);
    if (!c.backbone)
        s += ", rattler contact";
    return s;
}

const SceneInput& PackingView::sceneInput() const {
    return d->input;
}

const PackingScene& PackingView::scene() const {
    return d->scene;
}

ViewState PackingView::viewForImage(QSize size) const {
    const double aspect = double(std::max(1, size.width())) / std::max(1, size.height());
    return d->fitted ? scene::fitView(d->scene, aspect)
                     : viewForAspect(d->view, aspectOf(this), aspect);
}

QImage PackingView::renderImage(QSize size) {
    if (size.isEmpty())
        return {};
    if (!d->initialized) {
        grabFramebuffer(); // Qt creates the context on a grab even for a hidden widget
        if (!d->initialized)
            return {};
    }
    makeCurrent();
    QImage image;
    {
        // VTK draws straight into it (WidgetRenderWindow): the layers need its depth buffer.
        QOpenGLFramebufferObject target(size, QOpenGLFramebufferObject::CombinedDepthStencil);
        target.bind();
        const ViewState v = viewForImage(size);
        d->exportWorldPerPixel = 2 * v.halfHeight / size.height();
        d->scaleChanged(); // pixel-wide contacts at the image's scale
        d->drawer.render(v, size.width(), size.height());
        d->exportWorldPerPixel = 0;
        d->scaleChanged();
        image = target.toImage();
        target.release();
    }
    const qreal dpr = devicePixelRatioF();
    d->drawer.window()->SetSize(std::max(1, int(width() * dpr)), std::max(1, int(height() * dpr)));
    doneCurrent();
    update();
    image = image.convertToFormat(QImage::Format_RGB32);
    if (d->hasDecorations()) {
        QPainter p(&image);
        render::paintDecorations(p, d->scene, QSizeF(size));
    }
    return image;
}

int PackingView::drawnDisks() const {
    return d->drawer.drawnDisks();
}
int PackingView::drawnContacts() const {
    return d->drawer.drawnContacts();
}
int PackingView::drawnArrows() const {
    return d->drawer.drawnArrows();
}
int PackingView::drawnAddedContacts() const {
    return static_cast<int>(d->scene.added.size());
}
int PackingView::drawnRemovedContacts() const {
    return static_cast<int>(d->scene.removed.size());
}
int PackingView::drawnOverlayDisks() const {
    return static_cast<int>(d->scene.overlayDisks.size());
}
int PackingView::drawnOverlayContacts() const {
    return static_cast<int>(d->scene.overlayContacts.size());
}
int PackingView::drawnImageCopies() const {
    return d->scene.images && !d->scene.empty ? 8 : 0;
}

QStringList PackingView::legendLabels() const {
    QStringList out;
    for (const LegendEntry& e : d->scene.legend())
        out << QString::fromStdString(e.label);
    return out;
}

bool PackingView::colorBarVisible() const {
    return d->scene.hasColorBar();
}

QString PackingView::colorBarTitle() const {
    return d->scene.hasColorBar() ? QString::fromStdString(d->scene.colorScale.heading())
                                  : QString();
}

int PackingView::colorBarTickLabels() const {
    if (!d->scene.hasColorBar())
        return 0;
    return static_cast<int>(
        render::colorBarTicks(d->scene.colorScale, QSizeF(size())).values.size());
}
QColor PackingView::uniformDiskColor() {
    return render::toQColor(kDisk);
}
QColor PackingView::rattlerColor() {
    return render::toQColor(kRattler);
}
QColor PackingView::outlineColor() {
    return render::toQColor(kOutline);
}
QColor PackingView::backgroundColor() {
    return render::toQColor(kBackground);
}
double PackingView::lastGeometryMilliseconds() const {
    return d->geometryMs;
}
double PackingView::lastPaintMilliseconds() const {
    return d->paintMs;
}
long PackingView::paintCount() const {
    return d->paints;
}

void PackingView::initializeGL() {
    vtkGenericOpenGLRenderWindow* w = d->drawer.window();
    w->SetReadyForRendering(true);
    w->SetOwnContext(false);
    w->SetIsCurrent(true);
    w->InitializeFromCurrentContext();
    float pointSizes[2] = {1, 1};
    context()->functions()->glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, pointSizes);
    d->drawer.setMaxPointSize(pointSizes[1]);
    d->initialized = true;
    // The context goes away when the widget moves to another window: release VTK's resources
    // in it; initializeGL runs again on the new one.
    QObject::disconnect(d->contextConnection);
    d->contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        if (!d->initialized)
            return;
        makeCurrent();
        d->releaseGl();
        d->drawer.window()->Finalize();
        doneCurrent();
        d->initialized = false;
    });
}

void PackingView::resizeGL(int, int) {
    const qreal dpr = devicePixelRatioF();
    d->drawer.window()->SetSize(std::max(1, int(width() * dpr)), std::max(1, int(height() * dpr)));
    d->refit();
    d->scaleChanged();
}

void PackingView::paintGL() {
    QElapsedTimer t;
    t.start();
    d->refit();
    const qreal dpr = devicePixelRatioF();
    d->drawer.render(d->view, int(width() * dpr), int(height() * dpr));
    if (d->hasDecorations())
        d->drawDecorations(QSize(int(width() * dpr), int(height() * dpr)), dpr);
    d->paintMs = t.nsecsElapsed() * 1e-6;
    ++d->paints;
}

void PackingView::mousePressEvent(QMouseEvent* e) {
    d->pressed = true;
    d->dragging = false;
    d->pressPos = d->lastPos = e->position();
    e->accept();
}

void PackingView::mouseMoveEvent(QMouseEvent* e) {
    if (!d->pressed)
        return;
    const QPointF p = e->position();
    if (!d->dragging && (p - d->pressPos).manhattanLength() > 3) {
        d->dragging = true;
        setCursor(Qt::ClosedHandCursor);
    }
    if (d->dragging)
        panBy(p - d->lastPos);
    d->lastPos = p;
    e->accept();
}

void PackingView::mouseReleaseEvent(QMouseEvent* e) {
    const bool click = d->pressed && !d->dragging && e->button() == Qt::LeftButton;
    if (d->dragging)
        unsetCursor();
    d->pressed = d->dragging = false;
    if (click) {
        const auto [disk, contact] = pickAt(e->position());
        if (disk >= 0)
            emit diskPicked(disk);
        else if (contact >= 0)
            emit contactPicked(contact);
    }
    e->accept();
}

void PackingView::mouseDoubleClickEvent(QMouseEvent* e) {
    d->pressed = d->dragging = false;
    fitView();
    e->accept();
}

void PackingView::wheelEvent(QWheelEvent* e) {
    const double notches = e->angleDelta().y() / 120.0;
    if (notches != 0)
        zoomBy(std::pow(1.2, notches), e->position());
    e->accept();
}

} // namespace jamscope
