#include "VtkSceneDrawer.hpp"
#include "DiskLayer.hpp"
#include "LayerDepths.hpp"
#include "SceneStyle.hpp"
#include "SegmentLayer.hpp"
#include "WidgetRenderWindow.hpp"
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <algorithm>
#include <cmath>
#include <tuple>
#include <vtkCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace jamscope::vtkview {

using namespace scene;

namespace {

const std::vector<std::vector<int>> quadPattern{{0, 1, 2}, {0, 2, 3}};
const std::vector<std::vector<int>> linePattern{{0, 1}};

/// The dashes of a dashed segment.
template <class F>
void forEachDash(const DashedSegment& d, F f) {
    const double ux = d.s.bx - d.s.ax, uy = d.s.by - d.s.ay;
    for (int k = 0; k < d.dashes; ++k) {
        const double t0 = double(k) / d.dashes, t1 = (k + d.duty) / d.dashes;
        f(Segment{d.s.ax + t0 * ux, d.s.ay + t0 * uy, d.s.ax + t1 * ux, d.s.ay + t1 * uy});
    }
}

int dashesIn(const std::vector<DashedSegment>& v) {
    int n = 0;
    for (const DashedSegment& d : v)
        n += d.dashes;
    return n;
}

} // namespace

struct VtkSceneDrawer::Layers {
    vtkNew<WidgetRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    std::unique_ptr<DiskLayer> disks;
    std::unique_ptr<SegmentLayer> cell, added, removed, overlayDisks, overlayContacts, arrows,
        highlight;
    // The contact network: quads of the contact's width, or one-pixel lines for contacts drawn
    // narrower than kContactLinePixels (what a quad that thin rasterizes to anyway, at half the
    // primitives: under llvmpipe a thin quad costs its two triangles over its whole length).
    std::unique_ptr<SegmentLayer> contacts, contactLines, rattlerContacts, rattlerContactLines;
    std::array<double, packing::circleSides> rimCos{}, rimSin{}; ///< unit circle
    double maxPointSize = 0;
    double contactWorldPerPixel = 0; ///< the pixel size the contacts were built for
    double ringWorldPerPixel = 0;    ///< and the rings

    Layers();
    void contactsFrom(const PackingScene& s, double wpp);
    void arrowsFrom(const PackingScene& s);
    void changesFrom(const PackingScene& s);
    void overlayFrom(const PackingScene& s);
    void ringsFrom(const PackingScene& s, double wpp);
    void cellFrom(const PackingScene& s);
    void imagesFrom(const PackingScene& s);
};

VtkSceneDrawer::Layers::Layers() {
    // Core-profile contexts have no wide lines: VTK draws lines wider than this with a geometry
    // shader.
    window->SetForceMaximumHardwareLineWidth(1);
    window->AddRenderer(renderer);
    renderer->SetBackground(kBackground.r / 255.0, kBackground.g / 255.0, kBackground.b / 255.0);
    renderer->SetBackgroundAlpha(1.0);
    renderer->GetActiveCamera()->ParallelProjectionOn();
    constexpr int sides = packing::circleSides;
    const double pi = 3.14159265358979323846;
    for (int k = 0; k < sides; ++k) {
        rimCos[k] = std::cos(2 * pi * k / sides);
        rimSin[k] = std::sin(2 * pi * k / sides);
    }
    disks = std::make_unique<DiskLayer>(renderer, depth::disks);
    cell = std::make_unique<SegmentLayer>(renderer, 2, linePattern, true, depth::cell);
    cell->setColor(kCell);
    cell->setLineWidth(kCellPixels);
    for (auto [layer, lines, color, z] :
         {std::tuple{&rattlerContacts, false, kRattlerContact, depth::rattlerContacts},
          std::tuple{&rattlerContactLines, true, kRattlerContact, depth::rattlerContacts},
          std::tuple{&contacts, false, kContact, depth::contacts},
          std::tuple{&contactLines, true, kContact, depth::contacts}}) {
        *layer = std::make_unique<SegmentLayer>(renderer, lines ? 2 : 4,
                                                lines ? linePattern : quadPattern, lines, z);
        (*layer)->setColor(color);
        (*layer)->enableImages(renderer, packing::lighter(color, kImageLightening));
    }
    overlayDisks =
        std::make_unique<SegmentLayer>(renderer, 2, linePattern, true, depth::overlayDisks);
    overlayContacts =
        std::make_unique<SegmentLayer>(renderer, 2, linePattern, true, depth::overlayContacts);
    for (SegmentLayer* l : {overlayDisks.get(), overlayContacts.get()}) {
        l->setColor(kOverlay);
        l->setLineWidth(kOverlayPixels);
    }
    added = std::make_unique<SegmentLayer>(renderer, 4, quadPattern, false, depth::added);
    added->setColor(kAdded);
    removed = std::make_unique<SegmentLayer>(renderer, 4, quadPattern, false, depth::removed);
    removed->setColor(kRemoved);
    // An arrow: a needle (one triangle from the disk centre to the head) and the head, two
    // triangles in all: llvmpipe's cost grows with the primitive count.
    arrows = std::make_unique<SegmentLayer>(
        renderer, 6, std::vector<std::vector<int>>{{0, 1, 2}, {3, 4, 5}}, false, depth::arrows);
    arrows->setColor(kArrow);
    highlight = std::make_unique<SegmentLayer>(renderer, 2, linePattern, true, depth::highlight);
    highlight->setColor(kHighlight);
    highlight->setLineWidth(kHighlightPixels);
}

void VtkSceneDrawer::Layers::cellFrom(const PackingScene& s) {
    if (s.empty)
        return cell->clear();
    cell->resize(4);
    float* p = cell->points();
    for (int k = 0; k < 4; ++k) {
        const Point& a = s.cellCorners[k];
        const Point& b = s.cellCorners[(k + 1) % 4];
        p = put(p, a.x, a.y);
        p = put(p, b.x, b.y);
    }
    cell->commit();
}

void VtkSceneDrawer::Layers::contactsFrom(const PackingScene& s, double wpp) {
    contactWorldPerPixel = wpp;
    // [backbone][drawn as a line]
    SegmentLayer* const layers[2][2] = {{rattlerContacts.get(), rattlerContactLines.get()},
                                        {contacts.get(), contactLines.get()}};
    // A pixel's floor: thinner quads rasterize into broken dashes.
    const double floorHalf = kContactMinPixels * wpp / 2;
    const double lineHalf = kContactLinePixels / 2 * wpp;
    int counts[2][2] = {};
    for (const ContactLine& c : s.contacts)
        ++counts[c.backbone ? 1 : 0][std::max(c.halfWidth, floorHalf) < lineHalf ? 1 : 0];
    float* p[2][2];
    for (int b = 0; b < 2; ++b)
        for (int l = 0; l < 2; ++l) {
            layers[b][l]->resize(counts[b][l]);
            p[b][l] = layers[b][l]->points();
        }
    for (const ContactLine& c : s.contacts) {
        const double hw = std::max(c.halfWidth, floorHalf);
        float*& q = p[c.backbone ? 1 : 0][hw < lineHalf ? 1 : 0];
        if (hw < lineHalf) {
            q = put(q, c.s.ax, c.s.ay);
            q = put(q, c.s.bx, c.s.by);
        } else {
            q = quad(q, c.s, hw);
        }
    }
    for (auto& row : layers)
        for (SegmentLayer* l : row)
            l->commit();
}

void VtkSceneDrawer::Layers::arrowsFrom(const PackingScene& s) {
    arrows->resize(static_cast<int>(s.arrows.size()));
    float* p = arrows->points();
    for (const Arrow& a : s.arrows)
        for (const Point& q : arrowTriangles(a))
            p = put(p, q.x, q.y);
    arrows->commit();
}

void VtkSceneDrawer::Layers::changesFrom(const PackingScene& s) {
    const double hw = kChangeWidth * s.meanDiameter / 2;
    added->resize(static_cast<int>(s.added.size()));
    float* p = added->points();
    for (const Segment& g : s.added)
        p = quad(p, g, hw);
    removed->resize(dashesIn(s.removed));
    p = removed->points();
    for (const DashedSegment& d : s.removed)
        forEachDash(d, [&](const Segment& g) { p = quad(p, g, hw); });
    added->commit();
    removed->commit();
}

void VtkSceneDrawer::Layers::overlayFrom(const PackingScene& s) {
    constexpr int sides = packing::circleSides;
    overlayDisks->resize(static_cast<int>(s.overlayDisks.size()) * kCircleDashes);
    float* p = overlayDisks->points();
    for (const Circle& c : s.overlayDisks)
        for (int k = 0; k < sides; k += 2) { // every other polygon edge: a dashed circle
            p = put(p, c.x + c.r * rimCos[k], c.y + c.r * rimSin[k]);
            p = put(p, c.x + c.r * rimCos[k + 1], c.y + c.r * rimSin[k + 1]);
        }
    overlayContacts->resize(dashesIn(s.overlayContacts));
    p = overlayContacts->points();
    for (const DashedSegment& d : s.overlayContacts)
        forEachDash(d, [&](const Segment& g) {
            p = put(p, g.ax, g.ay);
            p = put(p, g.bx, g.by);
        });
    overlayDisks->commit();
    overlayContacts->commit();
}

void VtkSceneDrawer::Layers::ringsFrom(const PackingScene& s, double wpp) {
    ringWorldPerPixel = wpp;
    // A full circle just outside each picked disk's outline.
    constexpr int sides = packing::circleSides;
    highlight->resize(static_cast<int>(s.highlights.size()) * sides);
    float* p = highlight->points();
    for (const Circle& c : s.highlights) {
        const double r = c.r + kHighlightGapPixels * wpp;
        for (int k = 0; k < sides; ++k) {
            const int next = (k + 1) % sides;
            p = put(p, c.x + r * rimCos[k], c.y + r * rimSin[k]);
            p = put(p, c.x + r * rimCos[next], c.y + r * rimSin[next]);
        }
    }
    highlight->commit();
}

void VtkSceneDrawer::Layers::imagesFrom(const PackingScene& s) {
    const bool show = s.images && !s.empty;
    const auto offsets = s.imageOffsets();
    disks->showImages(show, offsets);
    for (SegmentLayer* l :
         {contacts.get(), contactLines.get(), rattlerContacts.get(), rattlerContactLines.get()})
        l->showImages(show, offsets);
}

VtkSceneDrawer::VtkSceneDrawer() : d(new Layers) {}
VtkSceneDrawer::~VtkSceneDrawer() = default;

vtkGenericOpenGLRenderWindow* VtkSceneDrawer::window() const {
    return d->window;
}

void VtkSceneDrawer::setMaxPointSize(double pixels) {
    d->maxPointSize = pixels;
}

void VtkSceneDrawer::update(const PackingScene& s, unsigned parts, double wpp) {
    if (parts & DisksPart) {
        d->disks->setDisks(s.disks);
        d->cellFrom(s);
    }
    if (parts & (DisksPart | ColorsPart))
        d->disks->setColors(s.fills);
    if (parts & ContactsPart)
        d->contactsFrom(s, wpp);
    if (parts & ArrowsPart)
        d->arrowsFrom(s);
    if (parts & ChangesPart)
        d->changesFrom(s);
    if (parts & OverlayPart)
        d->overlayFrom(s);
    if (parts & HighlightPart)
        d->ringsFrom(s, wpp);
    d->imagesFrom(s);
}

void VtkSceneDrawer::setWorldPerPixel(const PackingScene& s, double wpp) {
    if (wpp != d->contactWorldPerPixel && !s.contacts.empty())
        d->contactsFrom(s, wpp);
    if (wpp != d->ringWorldPerPixel && !s.highlights.empty())
        d->ringsFrom(s, wpp);
}

void VtkSceneDrawer::render(const ViewState& v, int pixelWidth, int pixelHeight) {
    const int w = std::max(1, pixelWidth), h = std::max(1, pixelHeight);
    d->window->SetSize(w, h);
    vtkCamera* cam = d->renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(v.cx, v.cy, 0);
    cam->SetPosition(v.cx, v.cy, depth::camera);
    cam->SetViewUp(0, 1, 0);
    cam->SetParallelScale(v.halfHeight);
    cam->SetClippingRange(1, 2 * depth::camera);
    // The aspect ratio comes from the window size, which the camera does not see: without this
    // the splat mapper keeps the projection of the previous size when rendering at a new one.
    cam->Modified();
    const ViewTransform t(v, w, h);
    d->disks->prepareRender(1 / t.worldPerPixel(), t.worldBounds(), d->maxPointSize);
    // Qt changes GL state between paints: VTK's cached state is re-read, and Qt's restored after.
    vtkOpenGLState* state = d->window->GetState();
    state->Reset();
    state->Push();
    // The sprites take their size from the vertex shader; VTK's state cache does not track this.
    QOpenGLFunctions* gl = QOpenGLContext::currentContext()->functions();
    gl->glEnable(GL_PROGRAM_POINT_SIZE);
    d->window->Render();
    gl->glDisable(GL_PROGRAM_POINT_SIZE);
    state->Pop();
}

int VtkSceneDrawer::drawnDisks() const {
    return d->disks->items();
}

int VtkSceneDrawer::drawnContacts() const {
    return d->contacts->items() + d->contactLines->items() + d->rattlerContacts->items() +
           d->rattlerContactLines->items();
}

int VtkSceneDrawer::drawnArrows() const {
    return d->arrows->items();
}

} // namespace jamscope::vtkview
