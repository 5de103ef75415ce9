#pragma once
// The app's headless mode (--screenshot, --landscape-picture): wait for the first frame, take K
// steps (or let the demo reach its change) and for a landscape being opened, render the window to
// a PNG (and the landscape view's picture to its file) and quit. Every wait is bounded, and an
// error ends the run with its message and an exit code (ErrorExitCode.hpp).
#include <QPointF>
#include <QSize>
#include <QString>
#include <optional>

class QApplication;

namespace jamscope {

class MainWindow;

struct HeadlessJob {
    int steps = 0;
    bool demo = false;  ///< run until the demo's change instead of K steps
    QString screenshot; ///< the window (empty: none)
    QSize size;
    bool landscape = false;   ///< wait for the landscape being opened
    QString landscapePicture; ///< the landscape view's picture at `size` (empty: none)
    /// A point (strain, phi) of the landscape whose cell is inspected (as a click) before the
    /// steps and the screenshot.
    std::optional<QPointF> inspect;
};

/// Runs the job in the application's event loop; returns the exit code.
int runHeadless(QApplication& app, MainWindow& window, const HeadlessJob& job);

} // namespace jamscope
