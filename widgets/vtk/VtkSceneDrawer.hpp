#pragma once
// The on-screen drawer of a PackingScene: VTK layers (one polydata for all disks, two per contact
// class: contacts as quads, and as lines where they are drawn under kContactLinePixels wide; one
// each for the cell, the changes, the dashed state, the arrows and the rings) rendered by a
// WidgetRenderWindow straight into the framebuffer bound at render(). Geometry is updated in
// place, per scene part, and actors are never rebuilt; each render is one VTK render. The colour
// bar and the legend are not VTK's: the view paints them over the render (render/ColorBarPainter,
// render/LegendPainter), as the raster and vector exports do.
#include "PackingScene.hpp"
#include "SceneView.hpp"
#include <memory>

class vtkGenericOpenGLRenderWindow;

namespace jamscope::vtkview {

class VtkSceneDrawer {
public:
    VtkSceneDrawer();
    ~VtkSceneDrawer();
    VtkSceneDrawer(const VtkSceneDrawer&) = delete;
    VtkSceneDrawer& operator=(const VtkSceneDrawer&) = delete;

    vtkGenericOpenGLRenderWindow* window() const;
    /// The largest GL point size (pixels), read once the context exists.
    void setMaxPointSize(double pixels);

    /// Takes these parts of the scene into the layers, for a view of worldPerPixel.
    void update(const scene::PackingScene& scene, unsigned parts, double worldPerPixel);
    /// The pixel size changed (zoom, resize, an image of another size): contacts are at least a
    /// pixel wide, thin ones drawn as lines, and rings sit a few pixels out; rebuilt if need be.
    void setWorldPerPixel(const scene::PackingScene& scene, double worldPerPixel);

    /// Renders the view into the framebuffer bound now (w x h device pixels). Needs the GL
    /// context current.
    void render(const scene::ViewState& view, int w, int h);

    int drawnDisks() const;
    int drawnContacts() const;
    int drawnArrows() const;

private:
    struct Layers;
    std::unique_ptr<Layers> d;
};

} // namespace jamscope::vtkview
