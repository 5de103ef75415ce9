#include "ExportMenu.hpp"
#include "EngineWorker.hpp"
#include "ExportDialog.hpp"
#include "ImageExport.hpp"
#include "MovieJob.hpp"
#include "PackingView.hpp"
#include "PlotPanel.hpp"
#include "ScenePainter.hpp"
#include "session/RunFrames.hpp"
#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QProgressDialog>
#include <QSettings>

namespace jamscope {

ExportMenu::ExportMenu(QMenu* file, PackingView* view, PlotPanel* plots, EngineWorker* worker,
                       std::function<void(const QString&)> error, QWidget* parent)
    : QObject(parent), view_(view), plots_(plots), worker_(worker), error_(std::move(error)) {
    QMenu* menu = file->addMenu(tr("&Export"));
    menu->setObjectName("exportMenu");
    connect(menu->addAction(tr("&Picture of the packing...")), &QAction::triggered, this,
            [this] { pictureDialog(); });
    QAction* plotsAction = menu->addAction(tr("P&lots..."));
    plotsAction->setShortcut(QKeySequence(tr("Ctrl+E")));
    connect(plotsAction, &QAction::triggered, this, [this] { plotsDialog(); });
    menu->addSeparator();
    record_ = menu->addAction(tr("&Record movie"));
    record_->setCheckable(true);
    record_->setToolTip(tr("Keeps the frames from now on; unchecking it writes them as a movie"));
    connect(record_, &QAction::toggled, this, &ExportMenu::recordToggled);
    connect(menu->addAction(tr("&Movie of a trajectory...")), &QAction::triggered, this,
            [this] { movieOfFileDialog(); });
}

ExportMenu::~ExportMenu() = default;

QProgressDialog* ExportMenu::movieProgress() const {
    return progress_;
}

QWidget* ExportMenu::parentWidget() const {
    return qobject_cast<QWidget*>(parent());
}

QString ExportMenu::saveName(const QString& title, const QString& filters) {
    QSettings s;
    const QString path = QFileDialog::getSaveFileName(parentWidget(), title,
                                                      s.value("lastFolder").toString(), filters);
    if (!path.isEmpty())
        s.setValue("lastFolder", QFileInfo(path).absolutePath());
    return path;
}

bool ExportMenu::exportPicture(const QString& path, QSize size, double scale) {
    const std::optional<render::ImageFormat> format = render::imageFormatOf(path.toStdString());
    if (!format) {
        error_(tr("%1: a picture is written as .png, .svg or .pdf").arg(path));
        return false;
    }
    if (!view_->frame()) {
        error_(tr("There is no packing to export yet"));
        return false;
    }
    render::ImageRequest request;
    request.size = size;
    request.scale = scale;
    request.title = tr("Jamscope");
    request.description =
        tr("%1 disks, frame %2").arg(view_->frame()->size()).arg(view_->frame()->index);
    // The view's own scene and framing, drawn at the picture's size (ScenePainter.hpp).
    const scene::PackingScene& scene = view_->scene();
    const scene::ViewState framing = view_->viewForImage(size);
    try {
        render::writeImage(path.toStdString(), *format, request, [&](QPainter& p, QSizeF area) {
            render::paintScene(p, scene, framing, area);
        });
    } catch (const std::exception& e) {
        error_(tr("Could not export the picture: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    return true;
}

bool ExportMenu::exportPlots(const QString& path, QSize size, double scale) {
    const bool csv = path.endsWith(".csv", Qt::CaseInsensitive);
    const std::optional<render::ImageFormat> format = render::imageFormatOf(path.toStdString());
    if (!csv && !format) {
        error_(tr("%1: the plots are written as .png, .svg, .pdf or .csv").arg(path));
        return false;
    }
    const bool ok = csv ? plots_->exportCsv(path) : plots_->exportImage(path, *format, size, scale);
    if (!ok)
        error_(tr("Could not export the plots to %1: %2").arg(path, plots_->errorString()));
    return ok;
}

void ExportMenu::pictureDialog() {
    const QString path =
        saveName(tr("Export picture of the packing"), tr("PNG (*.png);;SVG (*.svg);;PDF (*.pdf)"));
    if (path.isEmpty())
        return;
    ExportDialog dialog(ExportDialog::Kind::Picture, view_->size(), {}, parentWidget());
    if (dialog.exec() == QDialog::Accepted)
        exportPicture(path, dialog.size(), dialog.scale());
}

void ExportMenu::plotsDialog() {
    const QString path =
        saveName(tr("Export plots"), tr("PNG (*.png);;SVG (*.svg);;PDF (*.pdf);;CSV (*.csv)"));
    if (path.isEmpty())
        return;
    if (path.endsWith(".csv", Qt::CaseInsensitive)) {
        exportPlots(path, {}, 1);
        return;
    }
    ExportDialog dialog(ExportDialog::Kind::Picture, {1600, 1200}, {}, parentWidget());
    if (dialog.exec() == QDialog::Accepted)
        exportPlots(path, dialog.size(), dialog.scale());
}

render::MovieSettings ExportMenu::movieDefaults() const {
    render::MovieSettings s;
    s.options = view_->sceneInput().options;
    return s;
}

void ExportMenu::startRecording() {
    const FramePtr shown = view_->frame();
    recordFrom_ = shown ? shown->index : std::max(0L, worker_->frameCount() - 1);
    const QSignalBlocker block(record_);
    record_->setChecked(true);
}

long ExportMenu::recordedFrames() const {
    return recording() ? std::max(0L, worker_->frameCount() - recordFrom_) : 0;
}

void ExportMenu::stopRecording(const QString& path, const render::MovieSettings& settings) {
    const long from = recordFrom_, count = recordedFrames();
    recordFrom_ = -1;
    const QSignalBlocker block(record_);
    record_->setChecked(false);
    if (count < 1) {
        error_(tr("The recording holds no frame"));
        return;
    }
    // The frames stay in the session's history (spilled to disk if need be), which the job's
    // thread reads (EngineWorker::frameAt is thread-safe).
    EngineWorker* worker = worker_;
    auto source = [worker, from, count]() -> std::unique_ptr<render::MovieSource> {
        return std::make_unique<render::FrameListSource>(
            count, [worker, from](long k) { return worker->frameAt(from + k); });
    };
    startMovie(std::make_unique<MovieJob>(source, settings, path));
}

void ExportMenu::movieOfFile(const QString& trajectory, const QString& path,
                             const render::MovieSettings& settings) {
    startMovie(std::make_unique<MovieJob>(MovieJob::savedRun(trajectory), settings, path));
}

void ExportMenu::recordToggled(bool on) {
    if (on) {
        startRecording();
        return;
    }
    const long count = recordedFrames();
    const QString path = saveName(tr("Save the recorded movie (%1 frames)").arg(count),
                                  tr("MP4 (*.mp4);;GIF (*.gif);;PNG sequence (a new folder) (*)"));
    ExportDialog dialog(ExportDialog::Kind::Movie, {1280, 720}, movieDefaults(), parentWidget());
    if (path.isEmpty() || dialog.exec() != QDialog::Accepted) {
        recordFrom_ = -1; // discarded
        return;
    }
    stopRecording(path, dialog.movieSettings(movieDefaults()));
}

void ExportMenu::movieOfFileDialog() {
    QSettings s;
    const QString trajectory = QFileDialog::getOpenFileName(
        parentWidget(), tr("Movie of a trajectory"), s.value("lastFolder").toString(),
        tr("H5MD trajectories (*.h5 *.h5md *.hdf5)"));
    if (trajectory.isEmpty())
        return;
    const QString path =
        saveName(tr("Save the movie"), tr("MP4 (*.mp4);;GIF (*.gif);;PNG sequence (a new "
                                          "folder) (*)"));
    if (path.isEmpty())
        return;
    ExportDialog dialog(ExportDialog::Kind::Movie, {1280, 720}, movieDefaults(), parentWidget());
    if (dialog.exec() == QDialog::Accepted)
        movieOfFile(trajectory, path, dialog.movieSettings(movieDefaults()));
}

void ExportMenu::startMovie(std::unique_ptr<MovieJob> job) {
    if (job_ && job_->isRunning()) {
        error_(tr("A movie is being written; wait for it or cancel it first"));
        return;
    }
    job_ = std::move(job);
    progress_ = new QProgressDialog(tr("Writing %1...").arg(QFileInfo(job_->path()).fileName()),
                                    tr("Cancel"), 0, 0, parentWidget());
    progress_->setObjectName("movieProgress");
    progress_->setWindowTitle(tr("Movie"));
    // Modal: a step back meanwhile would change the recorded frames the job is reading.
    progress_->setWindowModality(Qt::WindowModal);
    progress_->setMinimumDuration(0);
    progress_->setAutoReset(false); // it closes when the job has finished, not at the last frame
    progress_->setAutoClose(false);
    progress_->setAttribute(Qt::WA_DeleteOnClose);
    MovieJob* j = job_.get();
    connect(progress_, &QProgressDialog::canceled, j, &MovieJob::cancel);
    connect(j, &MovieJob::progress, this, [this](long done, long total) {
        if (!progress_)
            return;
        progress_->setLabelText(tr("Frame %1 of %2").arg(done).arg(total));
        progress_->setMaximum(int(total));
        // Last: on a modal dialog setValue processes events, which may end the job and close
        // the dialog.
        progress_->setValue(int(done));
    });
    connect(j, &MovieJob::finished, this, [this, j](const QString& error, long frames) {
        if (progress_) {
            const QSignalBlocker block(progress_.data()); // closing it is not a Cancel
            progress_->close();
        }
        if (!error.isEmpty() && error != QStringLiteral("cancelled"))
            error_(tr("Could not write the movie %1: %2").arg(j->path(), error));
        emit movieFinished(j->path(), error, frames);
    });
    progress_->show();
    j->start();
}

} // namespace jamscope
