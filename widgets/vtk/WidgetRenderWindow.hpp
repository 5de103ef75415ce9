#pragma once
// A VTK render window that renders straight into the framebuffer bound when Render() is called:
// the QOpenGLWidget's (bound by Qt before paintGL; it has a depth and stencil buffer) or an
// offscreen target's. VTK 9.1 renders into a framebuffer of its own, and at the end of a frame
// blits it (colour and depth) into a second one and that into the current framebuffer
// (BlitToCurrent): two copies of the whole view before Qt composes the widget's framebuffer into
// the window, about 2 ms of each frame at 800x800 under llvmpipe. (DESIGN.md section 5.)
#include <vtkGenericOpenGLRenderWindow.h>

namespace jamscope::vtkview {

class WidgetRenderWindow : public vtkGenericOpenGLRenderWindow {
public:
    static WidgetRenderWindow* New();
    vtkTypeMacro(WidgetRenderWindow, vtkGenericOpenGLRenderWindow);

    /// vtkOpenGLRenderWindow::Start without creating and binding its render framebuffer.
    void Start() override;
    /// The frame is already where Qt wants it: nothing to blit.
    void Frame() override;
};

} // namespace jamscope::vtkview
