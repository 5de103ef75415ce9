#pragma once
// The Help menu of the window: the keyboard and mouse shortcuts (read from the window's actions,
// so the list cannot go stale), the paper the app is built from and how its figures map to the
// presets, and About. The dialogs are not modal: they can stay open beside the window.
class QMainWindow;
class QString;

namespace jamscope {

void addHelpMenu(QMainWindow* window);

/// The version, from the build (CMake's project version).
QString jamscopeVersion();

} // namespace jamscope
