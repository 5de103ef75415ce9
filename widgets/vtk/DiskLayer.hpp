#pragma once
// The disks of a scene in VTK: one point per disk, drawn as an impostor, a screen-facing square
// whose fragment shader keeps the circle of the disk's radius and darkens its outermost pixel into
// the outline (one pixel at any zoom); one primitive per disk instead of a polygon fan, which
// llvmpipe rasterizes an order of magnitude slower. The radius and colour are per-point arrays of
// one polydata, drawn
// - as GL point sprites (vertex cells, gl_PointSize from the radius) when every centre is in view
//   and the largest disk fits the largest point size: no geometry shader and one primitive per
//   disk, which under llvmpipe halves what the disks cost. GL drops a point whose centre is out of
//   view, which is why the sprites need every centre in view (a fitted view always has them);
// - else as vtkPointGaussianMapper splats, whose geometry shader emits a square per point.
// The image copies are always splats (their centres lie outside the cell), from a second splat
// mapper on the same data whose shader blends the colours towards white.
//
// The arrays are reused from frame to frame, and marked modified only when they changed (an
// unchanged array is not uploaded again).
#include "PackingScene.hpp"
#include <array>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

class vtkRenderer;

namespace jamscope::vtkview {

class DiskLayer {
public:
    DiskLayer(vtkRenderer* renderer, double z);

    /// The centres and radii of the scene's disks.
    void setDisks(const std::vector<scene::Disk>& disks);
    /// The fills (one per disk, after setDisks).
    void setColors(const std::vector<scene::Rgb>& fills);
    int items() const { return items_; }
    /// Shows the image copies at the cell's lattice vectors, or hides them.
    void showImages(bool show, const std::array<scene::Point, 8>& offsets);
    /// Chooses sprites or splats for a render of the world rectangle `view` {x0, y0, x1, y1} at
    /// `pixelsPerWorld`, with points up to `maxPointSize` pixels.
    void prepareRender(double pixelsPerWorld, const std::array<double, 4>& view,
                       double maxPointSize);

private:
    void resize(int n);
    float* points() { return static_cast<vtkFloatArray*>(points_->GetData())->GetPointer(0); }
    void setUpSplats(vtkPointGaussianMapper* m, double lightening);

    double z_;
    int items_ = 0;
    bool resized_ = true;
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

} // namespace jamscope::vtkview
