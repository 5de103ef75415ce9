#pragma once
// The app's headless mode (--screenshot): wait for the first frame, take K steps (or let the demo
// reach its change), render the window to a PNG and quit. Every wait is bounded, and an error ends
// the run with its message and an exit code (ErrorExitCode.hpp).
#include <QSize>
#include <QString>

class QApplication;

namespace jamscope {

class MainWindow;

struct HeadlessJob {
    int steps = 0;
    bool demo = false; ///< run until the demo's change instead of K steps
    QString screenshot;
    QSize size;
};

/// Runs the job in the application's event loop; returns the exit code.
int runHeadless(QApplication& app, MainWindow& window, const HeadlessJob& job);

} // namespace jamscope
