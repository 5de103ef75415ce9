#include "SegmentLayer.hpp"
#include "LayerDepths.hpp"
#include <cmath>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace jamscope::vtkview {

namespace {

void setColorOf(vtkProperty* p, scene::Rgb c) {
    p->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

} // namespace

float* quad(float* p, const scene::Segment& s, double hw) {
    double ux = s.bx - s.ax, uy = s.by - s.ay;
    const double len = std::sqrt(ux * ux + uy * uy); // not hypot: several times slower
    if (len > 0) {
        ux /= len;
        uy /= len;
    } else {
        ux = 1;
        uy = 0;
    }
    const double nx = -uy * hw, ny = ux * hw;
    p = put(p, s.ax + nx, s.ay + ny);
    p = put(p, s.ax - nx, s.ay - ny);
    p = put(p, s.bx - nx, s.by - ny);
    return put(p, s.bx + nx, s.by + ny);
}

SegmentLayer::SegmentLayer(vtkRenderer* renderer, int pointsPerItem,
                           std::vector<std::vector<int>> pattern, bool lines, double z)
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

void SegmentLayer::setColor(scene::Rgb c) {
    setColorOf(actor_->GetProperty(), c);
}

void SegmentLayer::setLineWidth(double w) {
    actor_->GetProperty()->SetLineWidth(w);
}

void SegmentLayer::enableImages(vtkRenderer* renderer, scene::Rgb light) {
    for (auto& a : images_) {
        a = vtkSmartPointer<vtkActor>::New();
        a->SetMapper(mapper_);
        a->GetProperty()->LightingOff();
        a->GetProperty()->SetLineWidth(actor_->GetProperty()->GetLineWidth());
        setColorOf(a->GetProperty(), light);
        a->PickableOff();
        a->VisibilityOff();
        renderer->AddActor(a);
    }
}

void SegmentLayer::resize(int items) {
    items_ = items;
    points_->SetNumberOfPoints(vtkIdType(items) * pointsPerItem_);
    if (items != topologyItems_)
        rebuildTopology();
    actor_->SetVisibility(items > 0);
}

void SegmentLayer::showImages(bool show, const std::array<scene::Point, 8>& offsets) {
    for (std::size_t k = 0; k < images_.size(); ++k) {
        if (!images_[k])
            continue;
        images_[k]->SetPosition(offsets[k].x, offsets[k].y, z_ + depth::images);
        images_[k]->SetVisibility(show && items_ > 0);
    }
}

void SegmentLayer::rebuildTopology() {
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

} // namespace jamscope::vtkview
