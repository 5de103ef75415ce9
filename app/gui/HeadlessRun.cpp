#include "HeadlessRun.hpp"
#include "ErrorExitCode.hpp"
#include "LandscapeController.hpp"
#include "LandscapeExport.hpp"
#include "LandscapeView.hpp"
#include "MainWindow.hpp"
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <cmath>
#include <iostream>

namespace jamscope {

namespace {

enum class Inspection { NotYet, Asked, Shown };

/// Inspects the landscape's cell at `at` once the landscape is open, then waits until the
/// packing view shows that cell's state; true from then on. An `at` outside the grid fails.
template <class Fail>
bool inspected(MainWindow& window, QPointF at, Inspection& stage, Fail fail) {
    if (stage == Inspection::Shown)
        return true;
    LandscapeController* landscape = window.landscape();
    const LandscapeMapPtr map = landscape->view()->map();
    if (landscape->job()->busy() || !map)
        return false;
    int j = 0, k = 0;
    if (!map->cellAt(at.x(), at.y(), j, k)) {
        fail(QStringLiteral("--inspect %1,%2 is outside the landscape").arg(at.x()).arg(at.y()),
             BadUsage);
        return false;
    }
    if (stage == Inspection::NotYet) {
        stage = Inspection::Asked;
        landscape->inspect(j, k);
        return false;
    }
    const std::optional<QPointF> state = landscape->view()->picture().state();
    if (state && state->x() == map->strainValue(j) &&
        std::abs(state->y() - map->phiValue(k)) < 1e-12)
        stage = Inspection::Shown;
    return stage == Inspection::Shown;
}

} // namespace

int runHeadless(QApplication& app, MainWindow& window, const HeadlessJob& job) {
    constexpr qint64 timeoutMs = 300000;
    int taken = 0;
    Inspection inspection = Inspection::NotYet;
    int exitCode = Ok;
    long syncedAt = -1; ///< the frame count at the last round trip through the engine thread
    bool syncing = false;
    QTimer poll;
    QElapsedTimer clock;
    clock.start();
    QObject::connect(&poll, &QTimer::timeout, &app, [&] {
        const auto* w = window.engine().worker();
        auto fail = [&](const QString& why, int code) {
            std::cerr << "jamscope: " << why.toStdString() << '\n';
            exitCode = code;
            app.quit();
        };
        if (!window.errors().isEmpty())
            return fail(window.errors().join("; "), exitCodeOf(window.firstErrorKind()));
        if (clock.elapsed() > timeoutMs)
            return fail(QStringLiteral("timed out"), Failure);
        if (job.inspect && !inspected(window, *job.inspect, inspection, fail))
            return;
        const long frames = w->frameCount();
        if (frames == 0 || w->running())
            return;
        if (job.demo) {
            const auto f = window.shownFrame();
            if (!f || f->events.empty())
                return;
        } else if (frames < taken + 1) {
            return;
        } else if (taken < job.steps) {
            ++taken;
            window.engine().step();
            return;
        }
        if (window.shownFrame() == nullptr || window.shownFrame()->index + 1 < frames)
            return; // let the window draw the latest frame first
        // Then a round trip through the engine thread: every signal it sent before (the settings
        // after a preset's first frame, say) is delivered before the reply, and the next poll
        // leaves the layouts and plots that these changed time to update. Without it the grab
        // could catch a window half laid out, different from one run to the next.
        if (syncedAt != frames) {
            if (syncing)
                return;
            syncing = true;
            QMetaObject::invokeMethod(
                window.engine().worker(),
                [&, frames] {
                    QMetaObject::invokeMethod(
                        &app,
                        [&, frames] {
                            syncedAt = frames;
                            syncing = false;
                        },
                        Qt::QueuedConnection);
                },
                Qt::QueuedConnection);
            return;
        }
        const LandscapeController* landscape = window.landscape();
        if (job.landscape && (landscape->job()->busy() || !landscape->view()->map()))
            return;
        if (!job.landscapePicture.isEmpty()) {
            const QString why =
                exportLandscape(landscape->view()->picture(), job.landscapePicture, job.size);
            if (!why.isEmpty())
                return fail(why, Failure);
            if (job.screenshot.isEmpty())
                return app.quit();
        }
        const QImage image = window.grab().toImage();
        if (image.size() != job.size)
            return fail(QStringLiteral("the window is %1x%2, not the %3x%4 asked for")
                            .arg(image.width())
                            .arg(image.height())
                            .arg(job.size.width())
                            .arg(job.size.height()),
                        Failure);
        if (image.isNull() || !image.save(job.screenshot))
            return fail("could not write " + job.screenshot, Failure);
        app.quit();
    });
    poll.start(50);
    app.exec();
    return exitCode;
}

} // namespace jamscope
