#pragma once
// Whether the app can open its window here. The packing view draws with OpenGL through an X
// display (DESIGN.md section 5): without one, QApplication aborts ("could not connect to
// display") and Qt's offscreen platform gives no OpenGL context, on which the view crashed. Asked
// before QApplication exists, so that both end in a message and an exit code instead.
//
// The check keeps its connection to the X server open until it is destroyed: an X server resets
// when its last client leaves (Xvfb under xvfb-run does), and one that is resetting refuses the
// connection QApplication makes next. Destroy the check after the application has connected.
#include <string>

struct xcb_connection_t;

namespace jamscope {

class DisplayCheck {
public:
    /// platform: the Qt platform asked for (QT_QPA_PLATFORM or -platform; empty for the
    /// default); display: the X display to use (DISPLAY or -display; null or empty if none).
    DisplayCheck(const std::string& platform, const char* display);
    ~DisplayCheck();
    DisplayCheck(const DisplayCheck&) = delete;
    DisplayCheck& operator=(const DisplayCheck&) = delete;

    /// "" if the window can open; otherwise what is missing and how to run the app headless.
    const std::string& problem() const { return problem_; }

private:
    std::string problem_;
    xcb_connection_t* connection_ = nullptr;
};

} // namespace jamscope
