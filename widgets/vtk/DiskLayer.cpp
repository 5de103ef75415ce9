#include "DiskLayer.hpp"
#include "LayerDepths.hpp"
#include "SceneStyle.hpp"
#include <algorithm>
#include <limits>
#include <string>
#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>

namespace jamscope::vtkview {

namespace {

std::string outlineGlsl() {
    const double o = scene::kOutline.r / 255.0;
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

} // namespace

DiskLayer::DiskLayer(vtkRenderer* renderer, double z) : z_(z) {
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
    setUpSplats(imageMapper_, scene::kImageLightening);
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

void DiskLayer::resize(int n) {
    if (n == items_)
        return;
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
    items_ = n;
}

void DiskLayer::setDisks(const std::vector<scene::Disk>& disks) {
    resize(static_cast<int>(disks.size()));
    lo_ = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity()};
    hi_ = {-lo_[0], -lo_[1]};
    maxRadius_ = 0;
    bool radiiChanged = false;
    float* p = points();
    float* radius = radius_->GetPointer(0);
    for (int i = 0; i < items_; ++i, p += 3) {
        const scene::Disk& d = disks[i];
        p[0] = static_cast<float>(d.x);
        p[1] = static_cast<float>(d.y);
        p[2] = 0.f;
        lo_ = {std::min(lo_[0], p[0]), std::min(lo_[1], p[1])};
        hi_ = {std::max(hi_[0], p[0]), std::max(hi_[1], p[1])};
        const float r = static_cast<float>(d.r);
        if (radius[i] != r) {
            radius[i] = r;
            radiiChanged = true;
        }
        maxRadius_ = std::max(maxRadius_, r);
    }
    points_->Modified();
    if (radiiChanged || resized_)
        radius_->Modified();
}

void DiskLayer::setColors(const std::vector<scene::Rgb>& fills) {
    bool changed = resized_;
    unsigned char* c = colors_->GetPointer(0);
    for (int i = 0; i < items_ && i < int(fills.size()); ++i, c += 3) {
        const scene::Rgb k = fills[i];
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

void DiskLayer::showImages(bool show, const std::array<scene::Point, 8>& offsets) {
    for (std::size_t k = 0; k < images_.size(); ++k) {
        images_[k]->SetPosition(offsets[k].x, offsets[k].y, z_ + depth::images);
        images_[k]->SetVisibility(show && items_ > 0);
    }
}

void DiskLayer::prepareRender(double pixelsPerWorld, const std::array<double, 4>& view,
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

void DiskLayer::setUpSplats(vtkPointGaussianMapper* m, double lightening) {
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

} // namespace jamscope::vtkview
