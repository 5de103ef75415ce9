#pragma once
// The File menu's exports: a picture of the packing view (PNG at any size and scale, rendered
// offscreen from the view's scene, not a screen grab; SVG and PDF as vector drawings with the
// colour bar and legend), the plots (PNG, SVG, PDF, CSV), a movie recorded while running (the
// frames of the session from the moment Record was checked), and a movie of a saved trajectory.
// Movies are written by a MovieJob in a thread of its own, with a progress dialog whose Cancel
// stops them; every file goes through the one atomic writer (io/AtomicFile.hpp).
#include "MovieWriter.hpp"
#include <QObject>
#include <QPointer>
#include <QSize>
#include <QString>
#include <functional>
#include <memory>

class QAction;
class QMenu;
class QProgressDialog;

namespace jamscope {

class EngineWorker;
class MovieJob;
class PackingView;
class PlotPanel;

class ExportMenu : public QObject {
    Q_OBJECT
public:
    /// Adds the actions to `file`; errors go to `error` (a dialog, or collected headless).
    ExportMenu(QMenu* file, PackingView* view, PlotPanel* plots, EngineWorker* worker,
               std::function<void(const QString&)> error, QWidget* parent);
    ~ExportMenu() override;

    // The steps behind the menu's dialogs (also for tests). Each reports its failure through
    // the error function and returns false.
    /// The packing view as shown (its frame, options and framing), in the format of the
    /// extension (.png, .svg, .pdf).
    bool exportPicture(const QString& path, QSize size, double scale);
    bool exportPlots(const QString& path, QSize size, double scale);
    /// Recording keeps the session's frames from the one shown now; stopping writes them.
    void startRecording();
    bool recording() const { return recordFrom_ >= 0; }
    /// The frames recorded (0 when not recording).
    long recordedFrames() const;
    void stopRecording(const QString& path, const render::MovieSettings& settings);
    /// A movie of the saved trajectory (or packing) at `trajectory`.
    void movieOfFile(const QString& trajectory, const QString& path,
                     const render::MovieSettings& settings);
    /// The movie's settings as the view draws now (colouring, contacts, arrows, images).
    render::MovieSettings movieDefaults() const;
    /// The progress dialog of the movie being written (null when none is).
    QProgressDialog* movieProgress() const;

signals:
    /// A movie ended: error empty on success, "cancelled", or what went wrong.
    void movieFinished(const QString& path, const QString& error, long frames);

private:
    void pictureDialog();
    void plotsDialog();
    void recordToggled(bool on);
    void movieOfFileDialog();
    void startMovie(std::unique_ptr<MovieJob> job);
    QString saveName(const QString& title, const QString& filters);
    QWidget* parentWidget() const;

    PackingView* view_;
    PlotPanel* plots_;
    EngineWorker* worker_;
    std::function<void(const QString&)> error_;
    QAction* record_ = nullptr;
    long recordFrom_ = -1;
    std::unique_ptr<MovieJob> job_;
    QPointer<QProgressDialog> progress_;
};

} // namespace jamscope
