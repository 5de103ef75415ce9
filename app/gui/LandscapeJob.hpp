#pragma once
// The landscape's own thread: the GUI's handle on the landscape open in the app
// (LandscapeDocument). Opening, computing (a new landscape around a packing, or resuming one) and
// saving run one at a time in a thread of their own (QtConcurrent on a private pool; computing
// spreads its columns over more threads, core/landscape/ParallelFor.hpp), never in the GUI
// thread. While a landscape is computed the job hands the GUI immutable snapshots, the latest
// one winning (snapshotReady() is emitted only when the GUI took the previous one); Cancel stops
// the computation within one minimization step and keeps every finished column, which can then
// be saved, or resumed here or by `jamscope-cli landscape --resume`.
#include "EngineWorker.hpp"
#include "LandscapeDocument.hpp"
#include <QFuture>
#include <QMutex>
#include <QObject>
#include <QThreadPool>
#include <atomic>
#include <memory>

namespace jamscope {

class LandscapeJob : public QObject {
    Q_OBJECT
public:
    explicit LandscapeJob(QObject* parent = nullptr);
    /// Cancels what runs and waits for it.
    ~LandscapeJob() override;

    /// Opening, computing or saving (one at a time: the others are refused while busy).
    bool busy() const { return busy_; }
    bool hasLandscape() const { return document_ != nullptr; }
    /// The open landscape is complete (every column and seam computed).
    bool complete() const { return complete_; }
    /// The latest snapshot, taken by the GUI (re-arms snapshotReady()).
    LandscapeSnapshot takeSnapshot();
    /// The snapshot last taken.
    const LandscapeSnapshot& snapshot() const { return shown_; }

    /// Each returns false (and does nothing) while busy.
    bool open(const QString& path);
    bool compute(const LandscapeSpec& spec, const Packing<long double>& source, Precision precision,
                 int threads);
    bool resume(int threads);
    bool save(const QString& path);
    /// Stops a computation (thread-safe); the finished columns stay.
    void cancel() { cancel_.store(true); }
    /// The contour spacing the snapshots' scenes are built with (0: the default; thread-safe).
    void setContourSpacing(double spacing) { spacing_.store(spacing); }

    /// Seconds between two snapshots while computing (default 0.25; 0: after every column or
    /// seam, as a test needs to act at a known point of the computation; thread-safe).
    void setSnapshotInterval(double seconds) { snapshotInterval_.store(seconds); }

signals:
    void snapshotReady();
    void busyChanged(bool busy);
    /// What the job does now ("Reading...", "Straining the packing...", "Computing...").
    void phase(const QString& text);
    /// An operation ended: what ("open", "compute", "save"), and for compute whether the
    /// landscape is complete and which runs stopped early.
    void finished(const QString& what, bool complete, const QStringList& stopReasons);
    void failed(const QString& text, jamscope::ErrorKind kind);

private:
    /// Runs in the job's thread; sets `document` as soon as it has one, so that a failure
    /// after that keeps what it computed.
    using Work = std::function<void(std::atomic<bool>& cancel,
                                    std::shared_ptr<LandscapeDocument>& document)>;
    bool launch(const QString& what, const QString& phase, Work work);
    void publish(const LandscapeSnapshot& s);
    /// Computes the document's unfinished columns and seams, publishing snapshots; the last one
    /// also when it fails.
    void computeAll(LandscapeDocument& document, int threads, std::atomic<bool>& cancel);

    QThreadPool pool_;
    QFuture<void> running_;
    std::atomic<bool> cancel_{false};
    std::atomic<double> spacing_{0};
    std::atomic<double> snapshotInterval_{0.25};
    bool busy_ = false;
    bool complete_ = false;
    std::shared_ptr<LandscapeDocument> document_; ///< touched by the GUI only while not busy
    mutable QMutex mutex_;                        ///< guards latest_
    LandscapeSnapshot latest_;
    std::atomic<bool> pending_{false};
    LandscapeSnapshot shown_;
};

} // namespace jamscope
