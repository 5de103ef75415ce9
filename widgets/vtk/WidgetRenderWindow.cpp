#include "WidgetRenderWindow.hpp"
#include <vtkCommand.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>

namespace jamscope::vtkview {

vtkStandardNewMacro(WidgetRenderWindow);

void WidgetRenderWindow::Start() {
    this->MakeCurrent();
    // The context is Qt's: VTK's cached GL state is re-read (as Start does for such contexts).
    this->GetState()->Initialize(this);
    this->GetState()->vtkglEnable(GL_BLEND);
    this->GetState()->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                             GL_ONE_MINUS_SRC_ALPHA);
    this->GetState()->PushFramebufferBindings(); // End() pops them
}

void WidgetRenderWindow::Frame() {
    this->InvokeEvent(vtkCommand::WindowFrameEvent, nullptr);
}

} // namespace jamscope::vtkview
