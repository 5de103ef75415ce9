#include "HeadlessRun.hpp"
#include "ErrorExitCode.hpp"
#include "MainWindow.hpp"
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <iostream>

namespace jamscope {

int runHeadless(QApplication& app, MainWindow& window, const HeadlessJob& job) {
    constexpr qint64 timeoutMs = 300000;
    int taken = 0;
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
