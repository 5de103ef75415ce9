#pragma once
// A VTK layer of repeated items in one colour: one polydata whose topology repeats per item (item
// k owns points [k P, (k + 1) P) and the cells of `pattern` shifted by k P; all pattern cells have
// the same size), as lines or as triangles. Points and cells are arrays reused from frame to
// frame: resizing rewrites the topology only when the item count changes, and the geometry is
// written in place through raw pointers.
#include "PackingScene.hpp"
#include <array>
#include <vector>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>

class vtkRenderer;

namespace jamscope::vtkview {

class SegmentLayer {
public:
    SegmentLayer(vtkRenderer* renderer, int pointsPerItem, std::vector<std::vector<int>> pattern,
                 bool lines, double z);

    void setColor(scene::Rgb c);
    void setLineWidth(double w);
    /// Eight image copies sharing this layer's geometry, drawn in the lighter colour `light`.
    void enableImages(vtkRenderer* renderer, scene::Rgb light);

    /// Sets the number of items; their points are then written through points().
    void resize(int items);
    float* points() { return static_cast<vtkFloatArray*>(points_->GetData())->GetPointer(0); }
    int items() const { return items_; }
    /// Marks the points as changed so that the mapper uploads them again.
    void commit() { points_->Modified(); }
    /// Empties the layer.
    void clear() {
        resize(0);
        commit();
    }

    /// Shows the image copies at the cell's lattice vectors, or hides them.
    void showImages(bool show, const std::array<scene::Point, 8>& offsets);

private:
    void rebuildTopology();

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

/// Writes the point (x, y, 0) and returns the next.
inline float* put(float* p, double x, double y) {
    p[0] = static_cast<float>(x);
    p[1] = static_cast<float>(y);
    p[2] = 0.f;
    return p + 3;
}

/// Writes the rectangle of half width hw around the segment a -> b (4 points).
float* quad(float* p, const scene::Segment& s, double hw);

} // namespace jamscope::vtkview
