#pragma once
// A movie written from the app in a thread of its own, never in the GUI thread: the frames of a
// saved trajectory are analysed by the engine (RunFrames), and every frame is drawn and encoded
// there (render/MovieWriter.hpp). Progress is reported, Cancel stops it within a frame, and the
// movie is staged beside its target and put in place only when complete (io/AtomicFile.hpp): a
// failed or cancelled movie leaves no file.
#include "MovieWriter.hpp"
#include <QObject>
#include <QString>
#include <QThread>
#include <atomic>
#include <functional>
#include <memory>

namespace jamscope {

class MovieJob : public QObject {
    Q_OBJECT
public:
    /// Where the frames come from, made in the job's thread (opening a trajectory reads it).
    using SourceMaker = std::function<std::unique_ptr<render::MovieSource>()>;

    /// A movie of a saved run (a trajectory or a packing file).
    static SourceMaker savedRun(const QString& path);

    /// The format follows the path: .mp4, .gif, or a new folder (no extension) for a PNG
    /// sequence; settings.format is set from it.
    MovieJob(SourceMaker source, render::MovieSettings settings, QString path,
             QObject* parent = nullptr);
    /// Cancels a job still running and waits for its thread.
    ~MovieJob() override;

    void start();
    void cancel() { cancel_.store(true); }
    bool isRunning() const;
    QString path() const { return path_; }

signals:
    /// From the job's thread, queued to the receivers: frames done out of total.
    void progress(long done, long total);
    /// Once: error is empty on success, "cancelled" when cancelled, else what went wrong.
    void finished(const QString& error, long frames);

private:
    void run();

    SourceMaker source_;
    render::MovieSettings settings_;
    QString path_;
    std::atomic<bool> cancel_{false};
    std::unique_ptr<QThread> thread_;
};

} // namespace jamscope
