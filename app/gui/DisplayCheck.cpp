#include "DisplayCheck.hpp"
#include <xcb/xcb.h>

namespace jamscope {

namespace {

const char* headless = "; for headless use run it under xvfb-run, e.g. `xvfb-run -a jamscope "
                       "--screenshot FILE.png`";

} // namespace

DisplayCheck::DisplayCheck(const std::string& platform, const char* display) {
    // QT_QPA_PLATFORM may carry options after a colon ("xcb:..."); the default on Linux is xcb.
    const std::string name = platform.substr(0, platform.find(':'));
    if (!name.empty() && name != "xcb") {
        problem_ = "the Qt platform '" + name +
                   "' has no X display, which the packing view's OpenGL needs" + headless;
        return;
    }
    if (!display || !*display) {
        problem_ = std::string("no X display (DISPLAY is not set)") + headless;
        return;
    }
    connection_ = xcb_connect(display, nullptr);
    if (xcb_connection_has_error(connection_) != 0)
        problem_ = "cannot connect to the X display '" + std::string(display) + "'" + headless;
}

DisplayCheck::~DisplayCheck() {
    if (connection_)
        xcb_disconnect(connection_); // also frees a connection that failed
}

} // namespace jamscope
