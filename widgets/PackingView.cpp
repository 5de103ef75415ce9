#include "PackingView.hpp"
#include "PackingGeometry.hpp"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkTypeInt64Array.h>
#include <vtkUniforms.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVariant.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace jamscope {

using packing::Cell;
using packing::Rgb;
using packing::Wrapped;

QString toString(DiskColoring c) {
    switch (c) {
    case DiskColoring::Uniform:
        return "uniform";
    case DiskColoring::Size:
        return "size";
    case DiskColoring::Pressure:
        return "pressure";
    case DiskColoring::ContactNumber:
        return "contacts";
    }
    return "uniform";
}

namespace {

// ---- style ----------------------------------------------------------------------------------
// Widths are in units of the mean diameter; z orders the flat layers (camera looks down -z).
constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kDisk{240, 200, 120};
constexpr Rgb kRattler{185, 185, 185};
constexpr Rgb kOutline{90, 90, 90};
constexpr Rgb kCell{0, 0, 0};
constexpr Rgb kContact{30, 30, 30};
constexpr Rgb kRattlerContact{160, 160, 160};
constexpr Rgb kAdded{0, 170, 60};
constexpr Rgb kRemoved{230, 20, 20};
constexpr Rgb kOverlay{110, 40, 170};
constexpr Rgb kArrow{20, 90, 220};
constexpr Rgb kHighlight{230, 0, 160}; ///< the ring around the disks picked
constexpr double kImageLightening = 0.6;
constexpr double kContactMaxWidth = 0.15;  ///< at the largest force
constexpr double kContactMinWidth = 0.03;  ///< floor of the width, and rattler contacts
constexpr double kContactMinPixels = 1.0;  ///< floor of the width on screen
constexpr double kContactLinePixels = 1.5; ///< contacts drawn narrower than this are lines
constexpr double kChangeWidth = 0.14;
constexpr double kArrowLongest = 0.8;
constexpr double kPickPixels = 4;
constexpr double kLegendFraction = 0.17; ///< of the view width kept free for the colour bar
constexpr double kImageDepth = -5;       ///< image copies are drawn below everything
constexpr double kCameraDistance = 50;

QColor toQColor(Rgb c) {
    return QColor(c.r, c.g, c.b);
}

void setColor(vtkProperty* p, Rgb c) {
    p->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

// ---- the render window ------------------------------------------------------------------------
// VTK 9.1 renders into a framebuffer of its own, and at the end of a frame blits it (colour and
// depth) into a second one and that into the current framebuffer (BlitToCurrent): two copies of
// the whole view before Qt composes the widget's framebuffer into the window, about 2 ms of each
// frame at 800x800 under llvmpipe. This window renders straight into the framebuffer bound when
// Render() is called: the QOpenGLWidget's (bound by Qt before paintGL; it has a depth and stencil
// buffer) or renderImage's target.
class WidgetRenderWindow : public vtkGenericOpenGLRenderWindow {
public:
    static WidgetRenderWindow* New();
    vtkTypeMacro(WidgetRenderWindow, vtkGenericOpenGLRenderWindow);

    // vtkOpenGLRenderWindow::Start without creating and binding its render framebuffer.
    void Start() override {
        this->MakeCurrent();
        // The context is Qt's: VTK's cached GL state is re-read (as Start does for such contexts).
        this->GetState()->Initialize(this);
        this->GetState()->vtkglEnable(GL_BLEND);
        this->GetState()->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                                 GL_ONE_MINUS_SRC_ALPHA);
        this->GetState()->PushFramebufferBindings(); // End() pops them
    }
    // The frame is already where Qt wants it: nothing to blit.
    void Frame() override { this->InvokeEvent(vtkCommand::WindowFrameEvent, nullptr); }
};
vtkStandardNewMacro(WidgetRenderWindow);

// ---- the disks -------------------------------------------------------------------------------
// One point per disk, drawn as an impostor: a screen-facing square whose fragment shader keeps
// the circle of the disk's radius and darkens its outermost pixel into the outline (one pixel at
// any zoom); one primitive per disk instead of a polygon fan, which llvmpipe rasterizes an order
// of magnitude slower. The radius and colour are per-point arrays of one polydata, drawn
// - as GL point sprites (vertex cells, gl_PointSize from the radius) when every centre is in view
//   and the largest disk fits the largest point size: no geometry shader and one primitive per
//   disk, which under llvmpipe halves what the disks cost. GL drops a point whose centre is out of
//   view, which is why the sprites need every centre in view (a fitted view always has them);
// - else as vtkPointGaussianMapper splats, whose geometry shader emits a square per point.
// The image copies are always splats (their centres lie outside the cell), from a second splat
// mapper on the same data whose shader blends the colours towards white.
std::string outlineGlsl() {
    const double o = kOutline.r / 255.0;
    return "vec3(" + std::to_string(o) + ")";
}

std::string splatCode(double lightening) {
    return "//VTK::Color::Impl\n"
           "  float r2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
           "  if (r2 > 1.0) { discard; }\n"
           "  float r = sqrt(r2);\n"
           "  if (r > 1.0 - length(vec2(dFdx(r), dFdy(r)))) { diffuseColor = " +
           outlineGlsl() +
           "; }\n"
           "  diffuseColor = mix(diffuseColor, vec3(1.0), " +
           std::to_string(lightening) +
           ");\n"
           "  ambientColor = vec3(0.0);\n";
}

// The splat mapper emits one equilateral triangle per point; a square around the circle has 30 %
// fewer fragments, so its geometry shader is edited to emit a quad. If VTK's shader text ever
// differs, nothing is replaced and the triangles remain (the circle still fits: triangleScale 1 is
// the triangle's incircle).
void useQuadSplats(vtkActor* actor) {
    vtkShaderProperty* sp = actor->GetShaderProperty();
    sp->AddGeometryShaderReplacement("layout(triangle_strip, max_vertices = 3) out;", true,
                                     "layout(triangle_strip, max_vertices = 4) out;", false);
    sp->AddGeometryShaderReplacement(
        "offset = vec4(-1.73205*radiusVCVSOutput[0], -radiusVCVSOutput[0], 0.0, 0.0);", true,
        "offset = vec4(-radius, -radius, 0.0, 0.0);", false);
    sp->AddGeometryShaderReplacement(
        "offset = vec4(1.73205*radiusVCVSOutput[0], -radiusVCVSOutput[0], 0.0, 0.0);", true,
        "offset = vec4(radius, -radius, 0.0, 0.0);", false);
    sp->AddGeometryShaderReplacement("offset = vec4(0.0, 2.0*radiusVCVSOutput[0], 0.0, 0.0);", true,
                                     "offset = vec4(-radius, radius, 0.0, 0.0);", false);
    sp->AddGeometryShaderReplacement(
        "EndPrimitive();", true,
        "offset = vec4(radius, radius, 0.0, 0.0);\n"
        "  offsetVCGSOutput = offset.xy/radius;\n"
        "  gl_Position = VCDCMatrix * (gl_in[0].gl_Position + offset.x*base1 + offset.y*base2);\n"
        "  EmitVertex();\n"
        "  EndPrimitive();",
        false);
}

// The sprites' shaders: the point size is the disk's diameter in pixels (the uniform
// pixelsPerWorld is set for each render) and the fragment shader cuts the circle and its
// one-pixel outline (2 / diameter in units of the radius) as splatCode does.
void usePointSprites(vtkActor* actor) {
    vtkShaderProperty* sp = actor->GetShaderProperty();
    sp->GetVertexCustomUniforms()->SetUniformf("pixelsPerWorld", 1.0f);
    sp->AddVertexShaderReplacement("//VTK::PositionVC::Dec", true,
                                   "//VTK::PositionVC::Dec\n"
                                   "in float radiusMC;\n"
                                   "out float diameterPixels;",
                                   false);
    sp->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true,
                                   "//VTK::PositionVC::Impl\n"
                                   "  diameterPixels = 2.0 * radiusMC * pixelsPerWorld;\n"
                                   "  gl_PointSize = diameterPixels;",
                                   false);
    sp->AddFragmentShaderReplacement("//VTK::Color::Dec", true,
                                     "//VTK::Color::Dec\n"
                                     "in float diameterPixels;",
                                     false);
    sp->AddFragmentShaderReplacement(
        "//VTK::Color::Impl", true,
        "//VTK::Color::Impl\n"
        "  vec2 c = 2.0 * gl_PointCoord - 1.0;\n"
        "  float r2 = dot(c, c);\n"
        "  if (r2 > 1.0) { discard; }\n"
        "  if (sqrt(r2) > 1.0 - 2.0 / diameterPixels) { diffuseColor = " +
            outlineGlsl() +
            "; }\n"
            "  ambientColor = vec3(0.0);\n",
        false);
}

class DiskLayer {
public:
    DiskLayer(vtkRenderer* renderer, double z) : z_(z) {
        points_->SetDataTypeToFloat();
        colors_->SetName("colors");
        colors_->SetNumberOfComponents(3);
        radius_->SetName("radius");
        radius_->SetNumberOfComponents(1);
        verts_->SetData(vertOffsets_, vertConnectivity_);
        data_->SetPoints(points_);
        data_->SetVerts(verts_);
        data_->GetPointData()->AddArray(colors_);
        data_->GetPointData()->AddArray(radius_);
        spriteMapper_->SetInputData(data_);
        spriteMapper_->ScalarVisibilityOn();
        spriteMapper_->SetScalarModeToUsePointFieldData();
        spriteMapper_->SelectColorArray("colors");
        spriteMapper_->SetColorModeToDirectScalars();
        spriteMapper_->MapDataArrayToVertexAttribute("radiusMC", "radius",
                                                     vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
        setUpSplats(splatMapper_, 0.0);
        setUpSplats(imageMapper_, kImageLightening);
        sprites_->SetMapper(spriteMapper_);
        usePointSprites(sprites_);
        splats_->SetMapper(splatMapper_);
        useQuadSplats(splats_);
        for (vtkActor* a : {sprites_.Get(), splats_.Get()}) {
            a->GetProperty()->LightingOff();
            a->SetPosition(0, 0, z_);
            a->PickableOff();
            a->VisibilityOff();
            renderer->AddActor(a);
        }
        for (auto& a : images_) {
            a = vtkSmartPointer<vtkActor>::New();
            a->SetMapper(imageMapper_);
            useQuadSplats(a);
            a->GetProperty()->LightingOff();
            a->PickableOff();
            a->VisibilityOff();
            renderer->AddActor(a);
        }
    }

    void resize(int n) {
        if (n != items_) {
            points_->SetNumberOfPoints(n);
            colors_->SetNumberOfTuples(n);
            radius_->SetNumberOfTuples(n);
            vertOffsets_->SetNumberOfValues(n + 1);
            vertConnectivity_->SetNumberOfValues(n);
            auto* off = vertOffsets_->GetPointer(0);
            auto* con = vertConnectivity_->GetPointer(0);
            for (vtkIdType i = 0; i <= n; ++i)
                off[i] = i;
            for (vtkIdType i = 0; i < n; ++i)
                con[i] = i;
            vertOffsets_->Modified();
            vertConnectivity_->Modified();
            verts_->SetData(vertOffsets_, vertConnectivity_);
            resized_ = true;
        }
        items_ = n;
        lo_ = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity()};
        hi_ = {-lo_[0], -lo_[1]};
        maxRadius_ = 0;
        radiiChanged_ = false;
    }
    /// Disk i, between resize() and commitGeometry().
    void set(int i, double x, double y, double r) {
        float* p = points() + 3 * vtkIdType(i);
        p[0] = static_cast<float>(x);
        p[1] = static_cast<float>(y);
        p[2] = 0.f;
        lo_ = {std::min(lo_[0], p[0]), std::min(lo_[1], p[1])};
        hi_ = {std::max(hi_[0], p[0]), std::max(hi_[1], p[1])};
        const float fr = static_cast<float>(r);
        float& old = radius_->GetPointer(0)[i];
        if (old != fr) {
            old = fr;
            radiiChanged_ = true;
        }
        maxRadius_ = std::max(maxRadius_, fr);
    }
    int items() const { return items_; }
    /// Marks the centres modified; the radii (and, in setColors, the colours) only if one changed,
    /// so that an unchanged array is not uploaded again.
    void commitGeometry() {
        points_->Modified();
        if (radiiChanged_ || resized_)
            radius_->Modified();
    }
    /// Sets the colour of every disk from colorOf(i).
    template <class ColorOf>
    void setColors(ColorOf colorOf) {
        bool changed = resized_;
        unsigned char* c = colors_->GetPointer(0);
        for (int i = 0; i < items_; ++i, c += 3) {
            const Rgb k = colorOf(i);
            if (c[0] != k.r || c[1] != k.g || c[2] != k.b) {
                c[0] = k.r;
                c[1] = k.g;
                c[2] = k.b;
                changed = true;
            }
        }
        if (changed)
            colors_->Modified();
        resized_ = false;
    }
    void showImages(bool show, const Cell& cell) {
        for (std::size_t k = 0; k < images_.size(); ++k) {
            const auto& n = packing::neighbourImages[k];
            const auto a = cell.image(n[0], n[1]);
            images_[k]->SetPosition(a[0], a[1], z_ + kImageDepth);
            images_[k]->SetVisibility(show && items_ > 0);
        }
    }
    /// Chooses sprites or splats for a render of the world rectangle `view` {x0, y0, x1, y1} at
    /// `pixelsPerWorld`, with points up to `maxPointSize` pixels.
    void prepareRender(double pixelsPerWorld, const std::array<double, 4>& view,
                       double maxPointSize) {
        const double inset = 1 / pixelsPerWorld; // a pixel's margin against rounding at the edge
        const bool inView = lo_[0] > view[0] + inset && lo_[1] > view[1] + inset &&
                            hi_[0] < view[2] - inset && hi_[1] < view[3] - inset;
        const bool sprites = inView && 2 * maxRadius_ * pixelsPerWorld <= maxPointSize;
        sprites_->SetVisibility(items_ > 0 && sprites);
        splats_->SetVisibility(items_ > 0 && !sprites);
        if (sprites)
            sprites_->GetShaderProperty()->GetVertexCustomUniforms()->SetUniformf(
                "pixelsPerWorld", static_cast<float>(pixelsPerWorld));
    }

private:
    float* points() { return static_cast<vtkFloatArray*>(points_->GetData())->GetPointer(0); }

    void setUpSplats(vtkPointGaussianMapper* m, double lightening) {
        m->SetInputData(data_);
        m->SetScaleArray("radius");
        m->SetScaleFactor(1.0);
        m->SetTriangleScale(1.0f); // the circle is the triangle's incircle, or the quad's
        m->EmissiveOff();
        m->SetSplatShaderCode(splatCode(lightening).c_str());
        m->ScalarVisibilityOn();
        m->SetScalarModeToUsePointFieldData();
        m->SelectColorArray("colors");
        m->SetColorModeToDirectScalars();
    }

    double z_;
    int items_ = 0;
    bool resized_ = true, radiiChanged_ = false;
    std::array<float, 2> lo_{}, hi_{}; ///< bounding box of the centres
    float maxRadius_ = 0;
    vtkNew<vtkPoints> points_;
    vtkNew<vtkUnsignedCharArray> colors_;
    vtkNew<vtkFloatArray> radius_;
    vtkNew<vtkTypeInt64Array> vertOffsets_, vertConnectivity_;
    vtkNew<vtkCellArray> verts_;
    vtkNew<vtkPolyData> data_;
    vtkNew<vtkPolyDataMapper> spriteMapper_;
    vtkNew<vtkPointGaussianMapper> splatMapper_, imageMapper_;
    vtkNew<vtkActor> sprites_, splats_;
    std::array<vtkSmartPointer<vtkActor>, 8> images_;
};

// ---- a layer of repeated items ----------------------------------------------------------------
// One polydata whose topology repeats per item: item k owns points [k P, (k + 1) P) and the cells
// of `pattern` shifted by k P (all pattern cells have the same size), drawn in one colour. Points
// and cells are arrays reused from frame to frame: resizing rewrites the topology only when the
// item count changes, and the geometry is written in place through raw pointers.
class Layer {
public:
    Layer(vtkRenderer* renderer, int pointsPerItem, std::vector<std::vector<int>> pattern,
          bool lines, double z)
        : pointsPerItem_(pointsPerItem), pattern_(std::move(pattern)), lines_(lines), z_(z) {
        points_->SetDataTypeToFloat();
        cells_->SetData(offsets_, connectivity_);
        data_->SetPoints(points_);
        if (lines_)
            data_->SetLines(cells_);
        else
            data_->SetPolys(cells_);
        mapper_->SetInputData(data_);
        mapper_->ScalarVisibilityOff();
        actor_->SetMapper(mapper_);
        actor_->GetProperty()->LightingOff();
        actor_->GetProperty()->SetLineWidth(1);
        actor_->SetPosition(0, 0, z_);
        actor_->PickableOff();
        actor_->VisibilityOff();
        renderer->AddActor(actor_);
    }

    void setColor(Rgb c) { jamscope::setColor(actor_->GetProperty(), c); }
    void setLineWidth(double w) { actor_->GetProperty()->SetLineWidth(w); }

    /// Eight image copies sharing this layer's geometry, drawn in the lighter colour `light`.
    void enableImages(vtkRenderer* renderer, Rgb light) {
        for (auto& a : images_) {
            a = vtkSmartPointer<vtkActor>::New();
            a->SetMapper(mapper_);
            a->GetProperty()->LightingOff();
            a->GetProperty()->SetLineWidth(actor_->GetProperty()->GetLineWidth());
            jamscope::setColor(a->GetProperty(), light);
            a->PickableOff();
            a->VisibilityOff();
            renderer->AddActor(a);
        }
    }

    /// Sets the number of items.
    void resize(int items) {
        items_ = items;
        points_->SetNumberOfPoints(vtkIdType(items) * pointsPerItem_);
        if (items != topologyItems_)
            rebuildTopology();
        actor_->SetVisibility(items > 0);
    }
    float* points() { return static_cast<vtkFloatArray*>(points_->GetData())->GetPointer(0); }
    int items() const { return items_; }

    /// Marks the points as changed so that the mapper uploads them again (the polydata's time
    /// follows its points and cells).
    void commit() { points_->Modified(); }

    /// Shows the image copies at the cell's lattice vectors, or hides them.
    void showImages(bool show, const Cell& cell) {
        for (std::size_t k = 0; k < images_.size(); ++k) {
            const auto& n = packing::neighbourImages[k];
            const auto a = cell.image(n[0], n[1]);
            images_[k]->SetPosition(a[0], a[1], z_ + kImageDepth);
            images_[k]->SetVisibility(show && items_ > 0);
        }
    }

private:
    void rebuildTopology() {
        const int cellSize = static_cast<int>(pattern_.front().size());
        const vtkIdType cells = vtkIdType(items_) * static_cast<vtkIdType>(pattern_.size());
        offsets_->SetNumberOfValues(cells + 1);
        connectivity_->SetNumberOfValues(cells * cellSize);
        auto* off = offsets_->GetPointer(0);
        auto* con = connectivity_->GetPointer(0);
        for (vtkIdType c = 0; c <= cells; ++c)
            off[c] = c * cellSize;
        vtkIdType k = 0;
        for (int item = 0; item < items_; ++item) {
            const vtkIdType base = vtkIdType(item) * pointsPerItem_;
            for (const auto& cell : pattern_)
                for (int id : cell)
                    con[k++] = base + id;
        }
        offsets_->Modified();
        connectivity_->Modified();
        cells_->SetData(offsets_, connectivity_);
        topologyItems_ = items_;
    }

    int pointsPerItem_;
    std::vector<std::vector<int>> pattern_;
    bool lines_;
    double z_;
    int items_ = 0, topologyItems_ = -1;
    vtkNew<vtkPoints> points_;
    vtkNew<vtkTypeInt64Array> offsets_, connectivity_;
    vtkNew<vtkCellArray> cells_;
    vtkNew<vtkPolyData> data_;
    vtkNew<vtkPolyDataMapper> mapper_;
    vtkNew<vtkActor> actor_;
    std::array<vtkSmartPointer<vtkActor>, 8> images_;
};

inline float* put(float* p, double x, double y) {
    p[0] = static_cast<float>(x);
    p[1] = static_cast<float>(y);
    p[2] = 0.f;
    return p + 3;
}

/// A rectangle of half width hw around the segment a -> b (4 points).
inline float* quad(float* p, double ax, double ay, double bx, double by, double hw) {
    double ux = bx - ax, uy = by - ay;
    const double len = std::sqrt(ux * ux + uy * uy); // not hypot: several times slower
    if (len > 0) {
        ux /= len;
        uy /= len;
    } else {
        ux = 1;
        uy = 0;
    }
    const double nx = -uy * hw, ny = ux * hw;
    p = put(p, ax + nx, ay + ny);
    p = put(p, ax - nx, ay - ny);
    p = put(p, bx - nx, by - ny);
    return put(p, bx + nx, by + ny);
}

struct Segment {
    double ax, ay, bx, by;
};

/// Splits a segment into `n` dashes, each `duty` of its period long.
void dashes(const Segment& s, int n, double duty, std::vector<Segment>& out) {
    const double ux = s.bx - s.ax, uy = s.by - s.ay;
    for (int k = 0; k < n; ++k) {
        const double t0 = double(k) / n, t1 = (k + duty) / n;
        out.push_back({s.ax + t0 * ux, s.ay + t0 * uy, s.ax + t1 * ux, s.ay + t1 * uy});
    }
}

const FrameContact* findContact(const Frame& f, int i, int j, int n1, int n2, bool& reversed) {
    for (const auto& c : f.contacts) {
        if (c.i == i && c.j == j && c.n1 == n1 && c.n2 == n2) {
            reversed = false;
            return &c;
        }
        if (c.i == j && c.j == i && c.n1 == -n1 && c.n2 == -n2) {
            reversed = true;
            return &c;
        }
    }
    return nullptr;
}

double meanDiameter(const Frame& f) {
    if (f.diameter.empty())
        return 1;
    double s = 0;
    for (double v : f.diameter)
        s += v;
    return s / f.diameter.size();
}

double aspectOf(const QWidget* w) {
    return double(std::max(1, w->width())) / std::max(1, w->height());
}

// The view: a centre and the half height of the visible region, in world units.
struct ViewState {
    double cx = 0, cy = 0, halfHeight = 1;
};

} // namespace

// ---- implementation ----------------------------------------------------------------------------

struct PackingView::Impl {
    PackingView* q;
    vtkNew<WidgetRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderer> legend; ///< the colour bar's strip, drawn over the scene
    vtkNew<vtkScalarBarActor> colorBar;
    vtkNew<vtkLookupTable> lut;

    std::unique_ptr<DiskLayer> disks;
    std::unique_ptr<Layer> cellOutline, added, removed, overlayDisks, overlayContacts, arrows;
    std::unique_ptr<Layer> highlight;
    std::vector<int> highlighted; ///< the disks ringed (picked)
    // The contact network: quads of the contact's width, or one-pixel lines for contacts drawn
    // narrower than kContactLinePixels (what a quad that thin rasterizes to anyway, at half the
    // primitives: under llvmpipe a thin quad costs its two triangles over its whole length).
    std::unique_ptr<Layer> contacts, contactLines, rattlerContacts, rattlerContactLines;

    FramePtr frame, previous, overlay;
    DiskColoring coloring = DiskColoring::Uniform;
    bool showContacts = true, showMotion = false, showImages = false, showChanges = true;
    Cell cell;
    std::vector<Wrapped> wrapped; ///< drawn centre of each disk, and the lattice vector removed
    double meanD = 1, maxRadius = 0.5, maxForce = 0;
    double contactMinHalf = 0;       ///< the half width floor the contact geometry was built with
    double contactWorldPerPixel = 0; ///< the pixel size it was built for
    DiskColoring barColoring = DiskColoring::Uniform; ///< what the colour bar shows
    double barLow = 0, barHigh = 0;
    std::vector<int> barCategories;
    std::array<double, packing::circleSides> rimCos{}, rimSin{}; ///< unit circle (dashed outlines)
    std::vector<int> arrowDisks; ///< the disks with an arrow, kept to reuse its storage
    double maxPointSize = 0;     ///< of the GL implementation, in pixels

    ViewState view;
    bool fitted = true;
    bool initialized = false;
    QMetaObject::Connection contextConnection;

    QPointF pressPos, lastPos;
    bool pressed = false, dragging = false;

    int addedCount = 0, removedCount = 0, overlayDiskCount = 0, overlayContactCount = 0;
    double geometryMs = 0, paintMs = 0;
    long paints = 0;

    explicit Impl(PackingView* owner);
    void rebuildAll();
    void rebuildDisks();
    void rebuildColors();
    void rebuildCell();
    void rebuildContacts();
    void rebuildArrows();
    void rebuildChanges();
    void rebuildOverlay();
    void rebuildHighlight();
    void updateImages();
    void updateColorBar(double lo, double hi, bool uniform, const std::vector<int>& categories);
    void showLegend(bool show);

    double contactHalfWidth(const FrameContact& c) const;
    double minimumContactHalfWidth() const;
    /// Refits a fitted view (after the frame, the colour bar or the widget size changed).
    void refit();
    /// After a zoom: contacts are at least a pixel wide, so their geometry follows the scale.
    void scaleChanged();
    ViewState fitFor(double aspect) const;
    void applyCamera(const ViewState& v);
    void render(const ViewState& v, int pixelWidth, int pixelHeight);
    double exportWorldPerPixel = 0; ///< set while rendering an image of another size
    double worldPerPixel() const {
        return exportWorldPerPixel > 0 ? exportWorldPerPixel
                                       : 2 * view.halfHeight / std::max(1, q->height());
    }
};

PackingView::Impl::Impl(PackingView* owner) : q(owner) {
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
    const std::vector<std::vector<int>> quadPattern{{0, 1, 2}, {0, 2, 3}};
    const std::vector<std::vector<int>> linePattern{{0, 1}};

    disks = std::make_unique<DiskLayer>(renderer, 0.0);
    cellOutline = std::make_unique<Layer>(renderer, 2, linePattern, true, 0.2);
    cellOutline->setColor(kCell);
    cellOutline->setLineWidth(2);
    for (auto [layer, lines, color, z] :
         {std::tuple{&rattlerContacts, false, kRattlerContact, 0.25},
          std::tuple{&rattlerContactLines, true, kRattlerContact, 0.25},
          std::tuple{&contacts, false, kContact, 0.3},
          std::tuple{&contactLines, true, kContact, 0.3}}) {
        *layer = std::make_unique<Layer>(renderer, lines ? 2 : 4, lines ? linePattern : quadPattern,
                                         lines, z);
        (*layer)->setColor(color);
        (*layer)->enableImages(renderer, packing::lighter(color, kImageLightening));
    }
    overlayDisks = std::make_unique<Layer>(renderer, 2, linePattern, true, 0.4);
    overlayDisks->setColor(kOverlay);
    overlayDisks->setLineWidth(2);
    overlayContacts = std::make_unique<Layer>(renderer, 2, linePattern, true, 0.45);
    overlayContacts->setColor(kOverlay);
    overlayContacts->setLineWidth(2);
    added = std::make_unique<Layer>(renderer, 4, quadPattern, false, 0.5);
    added->setColor(kAdded);
    removed = std::make_unique<Layer>(renderer, 4, quadPattern, false, 0.52);
    removed->setColor(kRemoved);
    // An arrow: a needle (one triangle from the disk centre to the head) and the head, two
    // triangles in all: llvmpipe's cost grows with the primitive count.
    arrows = std::make_unique<Layer>(
        renderer, 6, std::vector<std::vector<int>>{{0, 1, 2}, {3, 4, 5}}, false, 0.6);
    arrows->setColor(kArrow);
    highlight = std::make_unique<Layer>(renderer, 2, linePattern, true, 0.7);
    highlight->setColor(kHighlight);
    highlight->setLineWidth(3);

    colorBar->SetLookupTable(lut);
    colorBar->SetOrientationToVertical();
    // The bar has a renderer of its own over the strip that the fit keeps free for it: the strip
    // is cleared there, so what the scene draws in it (zoomed, panned, periodic images) goes
    // under the bar rather than through it.
    legend->SetViewport(1.0 - kLegendFraction, 0, 1, 1);
    legend->SetBackground(kBackground.r / 255.0, kBackground.g / 255.0, kBackground.b / 255.0);
    legend->SetBackgroundAlpha(1.0);
    legend->SetDraw(false);
    window->AddRenderer(legend);
    colorBar->SetPosition(0.08, 0.1);
    colorBar->SetWidth(0.84);
    colorBar->SetHeight(0.8);
    colorBar->SetNumberOfLabels(5);
    colorBar->SetLabelFormat("%-#6.3g");
    colorBar->SetBarRatio(0.3); // more of the strip for the labels
    for (vtkTextProperty* t : {colorBar->GetTitleTextProperty(), colorBar->GetLabelTextProperty(),
                               colorBar->GetAnnotationTextProperty()}) {
        t->SetColor(0, 0, 0);
        t->ShadowOff();
        t->ItalicOff();
        t->BoldOff();
    }
    colorBar->VisibilityOff();
    legend->AddActor2D(colorBar);
}

void PackingView::Impl::showLegend(bool show) {
    colorBar->SetVisibility(show);
    legend->SetDraw(show);
}

void PackingView::Impl::rebuildAll() {
    if (!frame || frame->size() == 0) {
        disks->resize(0);
        disks->commitGeometry();
        for (Layer* l :
             {cellOutline.get(), contacts.get(), contactLines.get(), rattlerContacts.get(),
              rattlerContactLines.get(), added.get(), removed.get(), overlayDisks.get(),
              overlayContacts.get(), arrows.get(), highlight.get()}) {
            l->resize(0);
            l->commit();
        }
        wrapped.clear();
        addedCount = removedCount = overlayDiskCount = overlayContactCount = 0;
        showLegend(false);
        updateImages();
        refit();
        return;
    }
    const Frame& f = *frame;
    cell = Cell{f.Lx, f.Ly, f.gamma};
    meanD = meanDiameter(f);
    maxRadius =
        f.diameter.empty() ? 0.5 : *std::max_element(f.diameter.begin(), f.diameter.end()) / 2;
    rebuildDisks();
    rebuildColors();
    refit(); // before the geometry that depends on the pixel size
    rebuildCell();
    rebuildContacts();
    rebuildArrows();
    rebuildChanges();
    rebuildOverlay();
    rebuildHighlight();
    updateImages();
}

void PackingView::Impl::rebuildDisks() {
    const Frame& f = *frame;
    const int n = f.size();
    wrapped.resize(n);
    disks->resize(n);
    for (int i = 0; i < n; ++i) {
        const Wrapped w = packing::wrapIntoCell(cell, f.x[i], f.y[i]);
        wrapped[i] = w;
        disks->set(i, w.x, w.y, f.diameter[i] / 2);
    }
    disks->commitGeometry();
}

void PackingView::Impl::rebuildColors() {
    const Frame& f = *frame;
    const int n = f.size();
    auto isRattler = [&](int i) { return i < int(f.rattler.size()) && f.rattler[i]; };
    auto value = [&](int i) -> double {
        switch (coloring) {
        case DiskColoring::Size:
            return f.diameter[i];
        case DiskColoring::Pressure:
            return i < int(f.diskPressure.size()) ? f.diskPressure[i] : 0.0;
        case DiskColoring::ContactNumber:
            return i < int(f.contactNumber.size()) ? f.contactNumber[i] : 0;
        case DiskColoring::Uniform:
            break;
        }
        return 0;
    };
    // The colour range (or the categories) over the non-rattlers, or over all if all rattle.
    bool anyMobile = false;
    for (int i = 0; i < n && !anyMobile; ++i)
        anyMobile = !isRattler(i);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::vector<int> categories;
    bool uniform = false; ///< one value over the disks coloured
    if (coloring != DiskColoring::Uniform) {
        for (int i = 0; i < n; ++i) {
            if (anyMobile && isRattler(i))
                continue;
            const double v = value(i);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            if (coloring == DiskColoring::ContactNumber)
                categories.push_back(static_cast<int>(v));
        }
        std::sort(categories.begin(), categories.end());
        categories.erase(std::unique(categories.begin(), categories.end()), categories.end());
        uniform = !(hi > lo);
        if (uniform) { // one value: a small range around it
            const double pad = std::max(std::abs(lo) * 1e-3, 1e-12);
            lo -= pad;
            hi += pad;
        }
    }
    auto colorOf = [&](int i) -> Rgb {
        if (isRattler(i))
            return kRattler;
        switch (coloring) {
        case DiskColoring::Uniform:
            return kDisk;
        case DiskColoring::Size:
            return packing::viridis((value(i) - lo) / (hi - lo));
        case DiskColoring::Pressure:
            return packing::yellowOrangeRed((value(i) - lo) / (hi - lo));
        case DiskColoring::ContactNumber: {
            const auto it =
                std::lower_bound(categories.begin(), categories.end(), static_cast<int>(value(i)));
            const double m = double(categories.size());
            return packing::viridis(m > 1 ? (it - categories.begin()) / (m - 1) : 0.5);
        }
        }
        return kDisk;
    };
    disks->setColors(colorOf);
    updateColorBar(lo, hi, uniform, categories);
}

void PackingView::Impl::updateColorBar(double lo, double hi, bool uniform,
                                       const std::vector<int>& categories) {
    if (coloring == DiskColoring::Uniform) {
        showLegend(false);
        return;
    }
    // The legend is laid out again (text included) only when what it shows changes.
    if (colorBar->GetVisibility() && coloring == barColoring && lo == barLow && hi == barHigh &&
        categories == barCategories)
        return;
    barColoring = coloring;
    barLow = lo;
    barHigh = hi;
    barCategories = categories;
    lut->ResetAnnotations();
    if (coloring == DiskColoring::ContactNumber) {
        const int m = static_cast<int>(categories.size());
        lut->IndexedLookupOn();
        lut->SetNumberOfTableValues(std::max(1, m));
        for (int k = 0; k < m; ++k) {
            const Rgb c = packing::viridis(m > 1 ? double(k) / (m - 1) : 0.5);
            lut->SetTableValue(k, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
            lut->SetAnnotation(vtkVariant(categories[k]), std::to_string(categories[k]));
        }
        colorBar->DrawAnnotationsOn();
        colorBar->SetTitle("contacts");
    } else {
        lut->IndexedLookupOff();
        // A uniform field: the one colour every disk has (the middle of the map).
        const int m = uniform ? 1 : 256;
        lut->SetNumberOfTableValues(m);
        for (int k = 0; k < m; ++k) {
            const double t = m > 1 ? double(k) / (m - 1) : 0.5;
            const Rgb c =
                coloring == DiskColoring::Size ? packing::viridis(t) : packing::yellowOrangeRed(t);
            lut->SetTableValue(k, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
        }
        lut->SetTableRange(lo, hi);
        colorBar->DrawAnnotationsOff();
        // A uniform field has one value: it is said in the title, not as five equal ticks.
        const std::string name = coloring == DiskColoring::Size ? "diameter" : "pressure";
        char value[32];
        std::snprintf(value, sizeof value, "%.6g", (lo + hi) / 2);
        colorBar->SetDrawTickLabels(!uniform);
        colorBar->SetTitle(uniform ? (name + "\n" + value + "\n(uniform)").c_str() : name.c_str());
    }
    lut->Modified();
    showLegend(true);
}

void PackingView::Impl::rebuildCell() {
    cellOutline->resize(4);
    const double gx = cell.gamma * cell.Lx;
    const double xs[5] = {0, cell.Lx, cell.Lx + gx, gx, 0};
    const double ys[5] = {0, 0, cell.Ly, cell.Ly, 0};
    float* p = cellOutline->points();
    for (int k = 0; k < 4; ++k) {
        p = put(p, xs[k], ys[k]);
        p = put(p, xs[k + 1], ys[k + 1]);
    }
    cellOutline->commit();
}

double PackingView::Impl::minimumContactHalfWidth() const {
    // A floor in units of the mean diameter, and one pixel: thinner quads rasterize into
    // broken dashes.
    return std::max(kContactMinWidth * meanD, kContactMinPixels * worldPerPixel()) / 2;
}

double PackingView::Impl::contactHalfWidth(const FrameContact& c) const {
    if (!c.backbone || !(maxForce > 0))
        return contactMinHalf;
    return std::max(kContactMaxWidth * meanD * c.force / maxForce / 2, contactMinHalf);
}

void PackingView::Impl::refit() {
    if (fitted)
        view = fitFor(aspectOf(q));
}

void PackingView::Impl::scaleChanged() {
    if (frame && frame->size() > 0 && showContacts && worldPerPixel() != contactWorldPerPixel)
        rebuildContacts();
}

void PackingView::Impl::rebuildContacts() {
    // [backbone][drawn as a line]
    Layer* const layers[2][2] = {{rattlerContacts.get(), rattlerContactLines.get()},
                                 {contacts.get(), contactLines.get()}};
    if (!showContacts) {
        for (auto& row : layers)
            for (Layer* l : row) {
                l->resize(0);
                l->commit();
            }
        return;
    }
    const Frame& f = *frame;
    contactMinHalf = minimumContactHalfWidth();
    contactWorldPerPixel = worldPerPixel();
    maxForce = 0;
    for (const auto& c : f.contacts)
        if (c.backbone)
            maxForce = std::max(maxForce, c.force);
    const double lineHalf = kContactLinePixels / 2 * contactWorldPerPixel;
    int counts[2][2] = {};
    for (const auto& c : f.contacts)
        ++counts[c.backbone ? 1 : 0][contactHalfWidth(c) < lineHalf ? 1 : 0];
    float* p[2][2];
    for (int b = 0; b < 2; ++b)
        for (int l = 0; l < 2; ++l) {
            layers[b][l]->resize(counts[b][l]);
            p[b][l] = layers[b][l]->points();
        }
    for (const auto& c : f.contacts) {
        const Wrapped& a = wrapped[c.i];
        const double hw = contactHalfWidth(c);
        if (hw < lineHalf) {
            float*& q = p[c.backbone ? 1 : 0][1];
            q = put(q, a.x, a.y);
            q = put(q, a.x + c.dx, a.y + c.dy);
        } else {
            float*& q = p[c.backbone ? 1 : 0][0];
            q = quad(q, a.x, a.y, a.x + c.dx, a.y + c.dy, hw);
        }
    }
    for (auto& row : layers)
        for (Layer* l : row)
            l->commit();
}

void PackingView::Impl::rebuildArrows() {
    const Frame& f = *frame;
    const int n = f.size();
    if (!showMotion || int(f.motionX.size()) != n || int(f.motionY.size()) != n) {
        arrows->resize(0);
        arrows->commit();
        return;
    }
    auto norm2 = [&](int i) { return f.motionX[i] * f.motionX[i] + f.motionY[i] * f.motionY[i]; };
    double longest2 = 0;
    for (int i = 0; i < n; ++i)
        longest2 = std::max(longest2, norm2(i));
    const double longest = std::sqrt(longest2);
    // dr/dq is in units of <sigma> per unit strain; a field below 1e-9 is zero up to rounding
    // (e.g. a perfect crystal) and is not blown up to full-length arrows.
    arrowDisks.clear();
    if (longest > 1e-9)
        for (int i = 0; i < n; ++i)
            if (norm2(i) > 1e-24 * longest2) // |m| > 1e-12 |m|max
                arrowDisks.push_back(i);
    arrows->resize(static_cast<int>(arrowDisks.size()));
    const double scale = longest > 0 ? kArrowLongest * meanD / longest : 0;
    float* p = arrows->points();
    for (int i : arrowDisks) {
        const Wrapped& c = wrapped[i];
        const double mx = f.motionX[i] * scale, my = f.motionY[i] * scale;
        const double len = std::sqrt(mx * mx + my * my);
        const double ux = mx / len, uy = my / len;
        const double head = std::min(0.25 * meanD, 0.45 * len);
        const double headHalf = 0.5 * head;
        const double shaftHalf = std::min(0.035 * meanD, 0.5 * headHalf);
        const double bx = c.x + (len - head) * ux, by = c.y + (len - head) * uy;
        p = put(p, c.x, c.y);
        p = put(p, bx - uy * shaftHalf, by + ux * shaftHalf);
        p = put(p, bx + uy * shaftHalf, by - ux * shaftHalf);
        p = put(p, bx - uy * headHalf, by + ux * headHalf);
        p = put(p, c.x + mx, c.y + my);
        p = put(p, bx + uy * headHalf, by - ux * headHalf);
    }
    arrows->commit();
}

void PackingView::Impl::rebuildChanges() {
    const Frame& f = *frame;
    std::vector<Segment> plus, minus;
    int removedPairs = 0;
    if (showChanges && !f.events.empty()) {
        const ContactChange& e = f.events.back();
        const int n = f.size();
        auto valid = [n](const PairImage& q) { return q.i >= 0 && q.j >= 0 && q.i < n && q.j < n; };
        // From the centres: the separation to the given image of j, at the drawn centre of i.
        auto fromCentres = [&](const Frame& g, const PairImage& q, double ox, double oy) {
            const auto a = packing::Cell{g.Lx, g.Ly, g.gamma}.image(q.n1, q.n2);
            return Segment{ox, oy, ox + g.x[q.j] - g.x[q.i] + a[0],
                           oy + g.y[q.j] - g.y[q.i] + a[1]};
        };
        auto fromContact = [](const FrameContact& c, bool reversed, double ox, double oy) {
            // A reversed match stores the separation from j to i: draw it from i all the same.
            return reversed ? Segment{ox, oy, ox - c.dx, oy - c.dy}
                            : Segment{ox, oy, ox + c.dx, oy + c.dy};
        };
        for (const PairImage& q : e.added) {
            if (!valid(q))
                continue;
            const Wrapped& w = wrapped[q.i];
            bool reversed = false;
            const FrameContact* c = findContact(f, q.i, q.j, q.n1, q.n2, reversed);
            plus.push_back(c ? fromContact(*c, reversed, w.x, w.y) : fromCentres(f, q, w.x, w.y));
        }
        const bool havePrevious = previous && previous->size() == n;
        for (const PairImage& q : e.removed) {
            if (!valid(q))
                continue;
            const Wrapped& w = wrapped[q.i];
            Segment s = fromCentres(f, q, w.x, w.y);
            if (havePrevious) {
                // Where the contact was: the previous centre of i, in the image of the drawn disk.
                const Frame& g = *previous;
                const double ox = w.x + g.x[q.i] - f.x[q.i], oy = w.y + g.y[q.i] - f.y[q.i];
                bool reversed = false;
                const FrameContact* c = findContact(g, q.i, q.j, q.n1, q.n2, reversed);
                s = c ? fromContact(*c, reversed, ox, oy) : fromCentres(g, q, ox, oy);
            }
            const double len = std::hypot(s.bx - s.ax, s.by - s.ay);
            dashes(s, std::max(3, static_cast<int>(std::lround(len / (0.2 * meanD)))), 0.6, minus);
            ++removedPairs;
        }
    }
    addedCount = static_cast<int>(plus.size());
    removedCount = removedPairs;
    added->resize(static_cast<int>(plus.size()));
    removed->resize(static_cast<int>(minus.size()));
    const double hw = kChangeWidth * meanD / 2;
    float* p = added->points();
    for (const auto& s : plus)
        p = quad(p, s.ax, s.ay, s.bx, s.by, hw);
    p = removed->points();
    for (const auto& s : minus)
        p = quad(p, s.ax, s.ay, s.bx, s.by, hw);
    added->commit();
    removed->commit();
}

void PackingView::Impl::rebuildOverlay() {
    overlayDiskCount = overlayContactCount = 0;
    if (!overlay || !frame) {
        overlayDisks->resize(0);
        overlayContacts->resize(0);
        overlayDisks->commit();
        overlayContacts->commit();
        return;
    }
    const Frame& g = *overlay;
    const int n = g.size();
    const Cell other{g.Lx, g.Ly, g.gamma};
    // The overlaid disks are wrapped by the lattice vectors of the same disks in the frame, so
    // that the two states of one disk are drawn side by side.
    const bool same = n == frame->size();
    std::vector<Wrapped> w(n);
    for (int i = 0; i < n; ++i)
        w[i] = same ? packing::shiftByImage(other, g.x[i], g.y[i], wrapped[i].n1, wrapped[i].n2)
                    : packing::wrapIntoCell(other, g.x[i], g.y[i]);
    constexpr int sides = packing::circleSides;
    constexpr int perDisk = sides / 2; // every other polygon edge: a dashed circle
    overlayDisks->resize(n * perDisk);
    float* p = overlayDisks->points();
    for (int i = 0; i < n; ++i) {
        const double r = g.diameter[i] / 2;
        for (int k = 0; k < sides; k += 2) {
            p = put(p, w[i].x + r * rimCos[k], w[i].y + r * rimSin[k]);
            p = put(p, w[i].x + r * rimCos[k + 1], w[i].y + r * rimSin[k + 1]);
        }
    }
    overlayDiskCount = n;
    std::vector<Segment> lines;
    if (showContacts) {
        for (const auto& c : g.contacts) {
            if (c.i < 0 || c.i >= n)
                continue;
            const Segment s{w[c.i].x, w[c.i].y, w[c.i].x + c.dx, w[c.i].y + c.dy};
            const double len = std::hypot(c.dx, c.dy);
            dashes(s, std::max(2, static_cast<int>(std::lround(len / (0.16 * meanD)))), 0.5, lines);
            ++overlayContactCount;
        }
    }
    overlayContacts->resize(static_cast<int>(lines.size()));
    p = overlayContacts->points();
    for (const auto& s : lines) {
        p = put(p, s.ax, s.ay);
        p = put(p, s.bx, s.by);
    }
    overlayDisks->commit();
    overlayContacts->commit();
}

void PackingView::Impl::rebuildHighlight() {
    // A full circle just outside each picked disk's outline, where that disk is drawn.
    constexpr int sides = packing::circleSides;
    std::vector<int> shown;
    for (const int i : highlighted)
        if (frame && i >= 0 && i < frame->size())
            shown.push_back(i);
    highlight->resize(static_cast<int>(shown.size()) * sides);
    float* p = highlight->points();
    for (const int i : shown) {
        const double r = frame->diameter[i] / 2 + 2 * worldPerPixel();
        for (int k = 0; k < sides; ++k) {
            const int next = (k + 1) % sides;
            p = put(p, wrapped[i].x + r * rimCos[k], wrapped[i].y + r * rimSin[k]);
            p = put(p, wrapped[i].x + r * rimCos[next], wrapped[i].y + r * rimSin[next]);
        }
    }
    highlight->commit();
}

void PackingView::Impl::updateImages() {
    const bool show = showImages && frame && frame->size() > 0;
    disks->showImages(show, cell);
    for (Layer* l :
         {contacts.get(), contactLines.get(), rattlerContacts.get(), rattlerContactLines.get()})
        l->showImages(show, cell);
}

ViewState PackingView::Impl::fitFor(double aspect) const {
    ViewState v;
    if (!frame || !(aspect > 0)) {
        v.cx = v.cy = 0.5;
        v.halfHeight = 0.6;
        return v;
    }
    const double gx = cell.gamma * cell.Lx;
    const double margin = maxRadius + 0.03 * std::max(cell.Lx, cell.Ly);
    const double x0 = std::min(0.0, gx) - margin, x1 = std::max(cell.Lx, cell.Lx + gx) + margin;
    const double y0 = -margin, y1 = cell.Ly + margin;
    const double legend = colorBar->GetVisibility() ? kLegendFraction : 0.0;
    v.halfHeight = std::max((y1 - y0) / 2, (x1 - x0) / 2 / (aspect * (1 - legend)));
    v.cx = (x0 + x1) / 2 + legend * v.halfHeight * aspect;
    v.cy = (y0 + y1) / 2;
    return v;
}

void PackingView::Impl::applyCamera(const ViewState& v) {
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(v.cx, v.cy, 0);
    cam->SetPosition(v.cx, v.cy, kCameraDistance);
    cam->SetViewUp(0, 1, 0);
    cam->SetParallelScale(v.halfHeight);
    cam->SetClippingRange(1, 2 * kCameraDistance);
    // The aspect ratio comes from the window size, which the camera does not see: without this
    // the splat mapper keeps the projection of the previous size when rendering at a new one.
    cam->Modified();
}

void PackingView::Impl::render(const ViewState& v, int pixelWidth, int pixelHeight) {
    const int w = std::max(1, pixelWidth), h = std::max(1, pixelHeight);
    window->SetSize(w, h);
    applyCamera(v);
    const double halfWidth = v.halfHeight * w / h;
    disks->prepareRender(
        h / (2 * v.halfHeight),
        {v.cx - halfWidth, v.cy - v.halfHeight, v.cx + halfWidth, v.cy + v.halfHeight},
        maxPointSize);
    // Qt changes GL state between paints: VTK's cached state is re-read, and Qt's restored after.
    vtkOpenGLState* state = window->GetState();
    state->Reset();
    state->Push();
    // The sprites take their size from the vertex shader; VTK's state cache does not track this.
    QOpenGLFunctions* gl = QOpenGLContext::currentContext()->functions();
    gl->glEnable(GL_PROGRAM_POINT_SIZE);
    window->Render();
    gl->glDisable(GL_PROGRAM_POINT_SIZE);
    state->Pop();
}

// ---- PackingView
// ---------------------------------------------------------------------------------

PackingView::PackingView(QWidget* parent) : QOpenGLWidget(parent), d(new Impl(this)) {
    setMinimumSize(120, 120);
    setFocusPolicy(Qt::StrongFocus);
}

PackingView::~PackingView() {
    QObject::disconnect(d->contextConnection); // it would fire in ~QOpenGLWidget, after d
    if (d->initialized) {
        makeCurrent();
        d->window->Finalize();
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
    if (frame != d->frame) {
        d->previous = d->frame;
        d->frame = std::move(frame);
    }
    d->rebuildAll();
    d->geometryMs = t.nsecsElapsed() * 1e-6;
    update();
}

FramePtr PackingView::frame() const {
    return d->frame;
}

void PackingView::setOverlay(FramePtr other) {
    d->overlay = std::move(other);
    if (d->frame)
        d->rebuildOverlay();
    update();
}

FramePtr PackingView::overlay() const {
    return d->overlay;
}

void PackingView::setHighlight(std::vector<int> disks) {
    d->highlighted = std::move(disks);
    if (d->frame)
        d->rebuildHighlight();
    update();
}

int PackingView::drawnHighlights() const {
    int n = 0;
    for (const int i : d->highlighted)
        n += d->frame && i >= 0 && i < d->frame->size();
    return n;
}

QColor PackingView::highlightColor() {
    return toQColor(kHighlight);
}

void PackingView::setColoring(DiskColoring coloring) {
    if (coloring == d->coloring)
        return;
    d->coloring = coloring;
    if (d->frame && d->frame->size() > 0)
        d->rebuildColors();
    d->refit(); // the colour bar takes room
    d->scaleChanged();
    update();
}

DiskColoring PackingView::coloring() const {
    return d->coloring;
}

void PackingView::setShowContacts(bool show) {
    if (show == d->showContacts)
        return;
    d->showContacts = show;
    if (d->frame && d->frame->size() > 0) {
        d->rebuildContacts();
        d->rebuildOverlay();
        d->updateImages();
    }
    update();
}

bool PackingView::showContacts() const {
    return d->showContacts;
}

void PackingView::setShowMotion(bool show) {
    if (show == d->showMotion)
        return;
    d->showMotion = show;
    if (d->frame && d->frame->size() > 0)
        d->rebuildArrows();
    update();
}

bool PackingView::showMotion() const {
    return d->showMotion;
}

void PackingView::setShowImages(bool show) {
    if (show == d->showImages)
        return;
    d->showImages = show;
    d->updateImages();
    update();
}

bool PackingView::showImages() const {
    return d->showImages;
}

void PackingView::setShowChanges(bool show) {
    if (show == d->showChanges)
        return;
    d->showChanges = show;
    if (d->frame && d->frame->size() > 0)
        d->rebuildChanges();
    update();
}

bool PackingView::showChanges() const {
    return d->showChanges;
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
    const double size = d->frame ? std::max(d->cell.Lx, d->cell.Ly) : 1.0;
    const double h = std::clamp(d->view.halfHeight / factor, 1e-4 * size, 1e3 * size);
    const double s = h / d->view.halfHeight;
    d->view.cx = p.x() - (p.x() - d->view.cx) * s;
    d->view.cy = p.y() - (p.y() - d->view.cy) * s;
    d->view.halfHeight = h;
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
    const double s = d->worldPerPixel();
    return {d->view.cx + (p.x() - width() / 2.0) * s, d->view.cy - (p.y() - height() / 2.0) * s};
}

QPointF PackingView::mapFromWorld(QPointF w) const {
    const double s = d->worldPerPixel();
    return {width() / 2.0 + (w.x() - d->view.cx) / s, height() / 2.0 - (w.y() - d->view.cy) / s};
}

int PackingView::diskAt(QPointF world) const {
    if (!d->frame)
        return -1;
    const Frame& f = *d->frame;
    int best = -1;
    double bestD2 = std::numeric_limits<double>::infinity();
    const int copies = d->showImages ? 9 : 1;
    for (int i = 0; i < f.size(); ++i) {
        const double r = f.diameter[i] / 2;
        for (int k = 0; k < copies; ++k) {
            const auto a = k == 0 ? std::array<double, 2>{0, 0}
                                  : d->cell.image(packing::neighbourImages[k - 1][0],
                                                  packing::neighbourImages[k - 1][1]);
            const double dx = world.x() - d->wrapped[i].x - a[0];
            const double dy = world.y() - d->wrapped[i].y - a[1];
            const double d2 = dx * dx + dy * dy;
            if (d2 <= r * r && d2 < bestD2) {
                bestD2 = d2;
                best = i;
            }
        }
    }
    return best;
}

int PackingView::contactAt(QPointF world, double tolerance) const {
    if (!d->frame)
        return -1;
    const Frame& f = *d->frame;
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    const int copies = d->showImages ? 9 : 1;
    for (int k = 0; k < int(f.contacts.size()); ++k) {
        const FrameContact& c = f.contacts[k];
        const double reach = std::max(tolerance, d->contactHalfWidth(c));
        for (int m = 0; m < copies; ++m) {
            const auto a = m == 0 ? std::array<double, 2>{0, 0}
                                  : d->cell.image(packing::neighbourImages[m - 1][0],
                                                  packing::neighbourImages[m - 1][1]);
            const double ax = d->wrapped[c.i].x + a[0], ay = d->wrapped[c.i].y + a[1];
            const double dist = std::sqrt(packing::distanceToSegmentSquared(
                world.x(), world.y(), ax, ay, ax + c.dx, ay + c.dy));
            if (dist <= reach && dist < bestD) {
                bestD = dist;
                best = k;
            }
        }
    }
    return best;
}

std::pair<int, int> PackingView::pickAt(QPointF widgetPos) const {
    if (!d->frame)
        return {-1, -1};
    const QPointF w = mapToWorld(widgetPos);
    const int disk = diskAt(w);
    if (d->showContacts) {
        const int contact = contactAt(w, kPickPixels * d->worldPerPixel());
        if (contact >= 0) {
            // Near a disk centre, where all its contacts meet, the disk wins.
            if (disk >= 0) {
                const double r = d->frame->diameter[disk] / 2;
                double nearest = std::numeric_limits<double>::infinity();
                const int copies = d->showImages ? 9 : 1;
                for (int k = 0; k < copies; ++k) {
                    const auto a = k == 0 ? std::array<double, 2>{0, 0}
                                          : d->cell.image(packing::neighbourImages[k - 1][0],
                                                          packing::neighbourImages[k - 1][1]);
                    nearest = std::min(nearest, std::hypot(w.x() - d->wrapped[disk].x - a[0],
                                                           w.y() - d->wrapped[disk].y - a[1]));
                }
                if (nearest < 0.3 * r)
                    return {disk, -1};
            }
            return {-1, contact};
        }
    }
    return {disk, -1};
}

QString PackingView::describeDisk(int i) const {
    if (!d->frame || i < 0 || i >= d->frame->size())
        return {};
    const Frame& f = *d->frame;
    const bool rattler = i < int(f.rattler.size()) && f.rattler[i];
    QString s = QString("disk %1: diameter %2, at (%3, %4)")
                    .arg(i)
                    .arg(f.diameter[i], 0, 'g', 6)
                    .arg(f.x[i], 0, 'g', 6)
                    .arg(f.y[i], 0, 'g', 6);
    if (i < int(f.contactNumber.size()))
        s += QString(", %1 contacts").arg(f.contactNumber[i]);
    if (i < int(f.diskPressure.size()))
        s += QString(", pressure %1").arg(f.diskPressure[i], 0, 'g', 4);
    if (rattler)
        s += ", rattler";
    return s;
}

QString PackingView::describeContact(int k) const {
    if (!d->frame || k < 0 || k >= int(d->frame->contacts.size()))
        return {};
    const FrameContact& c = d->frame->contacts[k];
    QString s = QString("contact %1: disks %2-%3").arg(k).arg(c.i).arg(c.j);
    if (c.n1 != 0 || c.n2 != 0)
        s += QString(" (image %1, %2)").arg(c.n1).arg(c.n2);
    s += QString(", force %1, overlap %2").arg(c.force, 0, 'g', 4).arg(c.overlap, 0, 'g', 4);
    if (!c.backbone)
        s += ", rattler contact";
    return s;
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
        ViewState v;
        const double aspect = double(size.width()) / size.height();
        if (d->fitted) {
            v = d->fitFor(aspect);
        } else {
            v = d->view;
            const double halfWidth = d->view.halfHeight * aspectOf(this);
            v.halfHeight = std::max(d->view.halfHeight, halfWidth / aspect);
        }
        d->exportWorldPerPixel = 2 * v.halfHeight / size.height();
        d->scaleChanged(); // pixel-wide contacts at the image's scale
        d->render(v, size.width(), size.height());
        d->exportWorldPerPixel = 0;
        d->scaleChanged();
        image = target.toImage();
        target.release();
    }
    const qreal dpr = devicePixelRatioF();
    d->window->SetSize(std::max(1, int(width() * dpr)), std::max(1, int(height() * dpr)));
    doneCurrent();
    update();
    return image.convertToFormat(QImage::Format_RGB32);
}

int PackingView::drawnDisks() const {
    return d->disks->items();
}
int PackingView::drawnContacts() const {
    return d->contacts->items() + d->contactLines->items() + d->rattlerContacts->items() +
           d->rattlerContactLines->items();
}
int PackingView::drawnArrows() const {
    return d->arrows->items();
}
int PackingView::drawnAddedContacts() const {
    return d->addedCount;
}
int PackingView::drawnRemovedContacts() const {
    return d->removedCount;
}
int PackingView::drawnOverlayDisks() const {
    return d->overlayDiskCount;
}
int PackingView::drawnOverlayContacts() const {
    return d->overlayContactCount;
}
int PackingView::drawnImageCopies() const {
    return d->showImages && d->frame && d->frame->size() > 0 ? 8 : 0;
}
bool PackingView::colorBarVisible() const {
    return d->colorBar->GetVisibility();
}

QString PackingView::colorBarTitle() const {
    return QString::fromUtf8(d->colorBar->GetTitle() ? d->colorBar->GetTitle() : "");
}

int PackingView::colorBarTickLabels() const {
    if (!d->colorBar->GetVisibility() || !d->colorBar->GetDrawTickLabels() ||
        d->colorBar->GetLookupTable()->GetIndexedLookup())
        return 0;
    return d->colorBar->GetNumberOfLabels();
}
QColor PackingView::uniformDiskColor() {
    return toQColor(kDisk);
}
QColor PackingView::rattlerColor() {
    return toQColor(kRattler);
}
QColor PackingView::outlineColor() {
    return toQColor(kOutline);
}
QColor PackingView::backgroundColor() {
    return toQColor(kBackground);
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
    d->window->SetReadyForRendering(true);
    d->window->SetOwnContext(false);
    d->window->SetIsCurrent(true);
    d->window->InitializeFromCurrentContext();
    float pointSizes[2] = {1, 1};
    context()->functions()->glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, pointSizes);
    d->maxPointSize = pointSizes[1];
    d->initialized = true;
    // The context goes away when the widget moves to another window: release VTK's resources
    // in it; initializeGL runs again on the new one.
    QObject::disconnect(d->contextConnection);
    d->contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        if (!d->initialized)
            return;
        makeCurrent();
        d->window->Finalize();
        doneCurrent();
        d->initialized = false;
    });
}

void PackingView::resizeGL(int, int) {
    const qreal dpr = devicePixelRatioF();
    d->window->SetSize(std::max(1, int(width() * dpr)), std::max(1, int(height() * dpr)));
    d->refit();
    d->scaleChanged();
}

void PackingView::paintGL() {
    QElapsedTimer t;
    t.start();
    d->refit();
    const qreal dpr = devicePixelRatioF();
    d->render(d->view, int(width() * dpr), int(height() * dpr));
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
