#include "LandscapeController.hpp"
#include "LandscapeExport.hpp"
#include "LandscapePanel.hpp"
#include "LandscapeView.hpp"
#include "io/LandscapeFile.hpp"
#include "landscape/ParallelFor.hpp"
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QVBoxLayout>
#include <cmath>

namespace jamscope {

namespace {

QString strainLetter(const LandscapeMap& m) {
    return m.spec.strain == Protocol::Polydispersity ? QStringLiteral("η") : QStringLiteral("γ");
}

} // namespace

LandscapeController::LandscapeController(QMainWindow* window, Engine& engine, ErrorSink error)
    : QObject(window), window_(window), engine_(engine), error_(std::move(error)),
      job_(new LandscapeJob(this)) {
    dock_ = new QDockWidget(tr("Landscape"), window);
    dock_->setObjectName("landscape");
    dock_->setWidget(buildDock());
    window->addDockWidget(Qt::RightDockWidgetArea, dock_);
    panel_ = new LandscapePanel(window);
    familyDock_ = new QDockWidget(tr("Family"), window);
    familyDock_->setObjectName("family");
    // Scrolled: a long network must not make the window taller than the screen.
    auto* scroll = new QScrollArea(familyDock_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(panel_);
    familyDock_->setWidget(scroll);
    window->addDockWidget(Qt::RightDockWidgetArea, familyDock_);
    arrangeDocks();

    connect(job_, &LandscapeJob::snapshotReady, this, &LandscapeController::onSnapshot);
    connect(job_, &LandscapeJob::phase, this, [this](const QString& t) { status_->setText(t); });
    connect(job_, &LandscapeJob::busyChanged, this, [this](bool busy) {
        progress_->setVisible(busy);
        cancelButton_->setVisible(busy);
        updateActions();
    });
    connect(job_, &LandscapeJob::finished, this, &LandscapeController::onFinished);
    connect(job_, &LandscapeJob::failed, this, [this](const QString& text, ErrorKind kind) {
        error_(tr("Landscape: %1").arg(text), kind);
    });
    connect(view_, &LandscapeView::cellClicked, this, &LandscapeController::inspect);
    connect(view_, &LandscapeView::readoutChanged, readout_, &QLabel::setText);
    connect(panel_, &LandscapePanel::neighborSelected, view_, &LandscapeView::setSecondary);
    connect(panel_, &LandscapePanel::stepAlongStrain, this, [this] { stepAlong(false); });
    connect(panel_, &LandscapePanel::stepAlongPhi, this, [this] { stepAlong(true); });
}

LandscapeController::~LandscapeController() = default;

void LandscapeController::arrangeDocks() {
    // Tabs beside the plots and the guide: the window keeps fitting a 1280 x 720 screen.
    if (auto* plots = window_->findChild<QDockWidget*>("plots"))
        window_->tabifyDockWidget(plots, dock_);
    if (auto* guide = window_->findChild<QDockWidget*>("guide"))
        window_->tabifyDockWidget(guide, familyDock_);
    // Hidden until a landscape is opened or computed.
    if (!job_->hasLandscape() && !job_->busy()) {
        dock_->hide();
        familyDock_->hide();
    }
}

QWidget* LandscapeController::buildDock() {
    auto* w = new QWidget(window_);
    auto* layout = new QVBoxLayout(w);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* options = new QHBoxLayout;
    coloring_ = new QComboBox(w);
    coloring_->setObjectName("landscapeColoring");
    coloring_->addItem(tr("networks"), int(LandscapeColoring::Network));
    coloring_->addItem(tr("z"), int(LandscapeColoring::Coordination));
    coloring_->setToolTip(tr("Colour the families by contact network (red isostatic, green "
                             "hyperstatic) or by coordination number z"));
    contours_ = new QCheckBox(tr("Σ every"), w);
    contours_->setChecked(true);
    spacing_ = new QLineEdit(w);
    spacing_->setObjectName("contourSpacing");
    spacing_->setToolTip(tr("The distance between contour levels of Σ (empty: a round value "
                            "giving about 20 levels)"));
    spacing_->setMaximumWidth(90);
    lines_ = new QCheckBox(tr("lines"), w);
    lines_->setChecked(true);
    auto* fit = new QPushButton(tr("Fit"), w);
    options->addWidget(new QLabel(tr("Colour"), w));
    options->addWidget(coloring_);
    options->addWidget(contours_);
    options->addWidget(spacing_);
    options->addWidget(lines_);
    options->addStretch(1);
    options->addWidget(fit);
    layout->addLayout(options);
    view_ = new LandscapeView(w);
    view_->setObjectName("landscapeView");
    layout->addWidget(view_, 1);
    readout_ = new QLabel(w);
    readout_->setObjectName("landscapeReadout");
    readout_->setWordWrap(true);
    readout_->setMinimumHeight(2 * readout_->fontMetrics().height());
    layout->addWidget(readout_);
    auto* bottom = new QHBoxLayout;
    status_ = new QLabel(w);
    status_->setObjectName("landscapeStatus");
    status_->setWordWrap(true);
    progress_ = new QProgressBar(w);
    progress_->setMaximumWidth(160);
    progress_->hide();
    cancelButton_ = new QPushButton(tr("Cancel"), w);
    cancelButton_->setObjectName("landscapeCancel");
    cancelButton_->hide();
    bottom->addWidget(status_, 1);
    bottom->addWidget(progress_);
    bottom->addWidget(cancelButton_);
    layout->addLayout(bottom);

    connect(coloring_, &QComboBox::currentIndexChanged, this,
            [this] { view_->setColoring(LandscapeColoring(coloring_->currentData().toInt())); });
    connect(contours_, &QCheckBox::toggled, view_, &LandscapeView::setShowContours);
    connect(lines_, &QCheckBox::toggled, view_, &LandscapeView::setShowLines);
    connect(spacing_, &QLineEdit::editingFinished, this, &LandscapeController::applySpacing);
    connect(fit, &QPushButton::clicked, view_, &LandscapeView::fitView);
    connect(cancelButton_, &QPushButton::clicked, this, &LandscapeController::cancel);
    return w;
}

void LandscapeController::applySpacing() {
    const QString text = spacing_->text().trimmed();
    bool ok = true;
    const double v = text.isEmpty() ? 0 : text.toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < 0) {
        error_(tr("The contour spacing must be a positive number (or empty for the default), not "
                  "'%1'")
                   .arg(text),
               ErrorKind::BadInput);
        spacing_->clear();
        return;
    }
    view_->setContourSpacing(v);
    job_->setContourSpacing(v);
    spacing_->setPlaceholderText(tr("auto: %1").arg(view_->picture().contourSpacing(), 0, 'g', 3));
}

void LandscapeController::setDisplay(LandscapeColoring coloring, double contourSpacing) {
    coloring_->setCurrentIndex(coloring_->findData(int(coloring)));
    spacing_->setText(contourSpacing > 0 ? QString::number(contourSpacing, 'g', 6) : QString());
    applySpacing();
}

void LandscapeController::addFileActions(QMenu* file) {
    open_ = file->addAction(tr("Open &landscape..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            window_, tr("Open landscape"), QSettings().value("lastFolder").toString(),
            tr("Landscapes (*.h5 *.hdf5)"));
        if (!path.isEmpty())
            openLandscape(path);
    });
    save_ = file->addAction(tr("Save l&andscape..."), this, [this] {
        QString path = QFileDialog::getSaveFileName(window_, tr("Save landscape"),
                                                    QSettings().value("lastFolder").toString(),
                                                    tr("Landscape (*.h5)"));
        if (path.isEmpty())
            return;
        if (QFileInfo(path).suffix().isEmpty())
            path += ".h5";
        saveLandscape(path);
    });
    export_ = file->addAction(tr("Export landscape &picture..."), this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            window_, tr("Export landscape picture"), QSettings().value("lastFolder").toString(),
            tr("PNG (*.png);;SVG (*.svg);;PDF (*.pdf)"));
        if (!path.isEmpty())
            exportPicture(path, {1200, 860});
    });
    updateActions();
}

void LandscapeController::addMenu(QMenuBar* bar) {
    QMenu* menu = bar->addMenu(tr("&Landscape"));
    compute_ = menu->addAction(tr("Landscape around this packing..."), this, [this] {
        LandscapeDialog dialog(shown_ ? shown_->gamma : 0, shown_ ? shown_->eta : 0, window_);
        if (dialog.exec() == QDialog::Accepted)
            computeAround(dialog.request());
    });
    resume_ = menu->addAction(tr("Resume the computation"), this, [this] { resume(); });
    cancel_ = menu->addAction(tr("Cancel the computation"), this, [this] { cancel(); });
    menu->addSeparator();
    menu->addAction(tr("Fit the landscape"), view_, &LandscapeView::fitView);
    menu->addAction(dock_->toggleViewAction());
    menu->addAction(familyDock_->toggleViewAction());
    updateActions();
}

void LandscapeController::updateActions() {
    const bool busy = job_->busy();
    const bool has = job_->hasLandscape();
    auto enable = [](QAction* a, bool on) {
        if (a)
            a->setEnabled(on);
    };
    enable(open_, !busy);
    enable(save_, has && !busy);
    enable(export_, view_->map() != nullptr);
    enable(compute_, !busy);
    enable(resume_, has && !busy && !job_->complete());
    enable(cancel_, busy);
}

bool LandscapeController::isLandscapeFile(const QString& path) {
    try {
        landscapePrecision(path.toStdString());
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

void LandscapeController::openLandscape(const QString& path) {
    if (!job_->open(path)) {
        error_(tr("A landscape is being computed or written; cancel it or wait"),
               ErrorKind::BadInput);
        return;
    }
    QSettings().setValue("lastFolder", QFileInfo(path).absolutePath());
    openedPath_ = path;
    dock_->show();
    dock_->raise();
}

void LandscapeController::saveLandscape(const QString& path) {
    if (!job_->hasLandscape()) {
        error_(tr("No landscape to save"), ErrorKind::BadInput);
        return;
    }
    if (!job_->save(path))
        error_(tr("A landscape is being computed or written; cancel it or wait"),
               ErrorKind::BadInput);
    else
        QSettings().setValue("lastFolder", QFileInfo(path).absolutePath());
}

bool LandscapeController::exportPicture(const QString& path, QSize size) {
    const QString why = exportLandscape(view_->picture(), path, size);
    if (!why.isEmpty())
        error_(tr("Could not export the landscape: %1").arg(why), ErrorKind::System);
    return why.isEmpty();
}

void LandscapeController::computeAround(const LandscapeRequest& request) {
    if (job_->busy()) {
        error_(tr("A landscape is being computed or written; cancel it or wait"),
               ErrorKind::BadInput);
        return;
    }
    dock_->show();
    dock_->raise();
    status_->setText(tr("Waiting for the session's state..."));
    // The exact state, from the engine thread once its current command is done; the landscape's
    // thread takes it from there.
    engine_.pause();
    engine_.withState([this, request](const Packing<long double>& p) {
        QMetaObject::invokeMethod(
            this,
            [this, request, p] {
                openedPath_.clear();
                if (!job_->compute(request.spec, p, request.precision, request.threads))
                    error_(tr("A landscape is being computed or written; cancel it or wait"),
                           ErrorKind::BadInput);
            },
            Qt::QueuedConnection);
    });
}

void LandscapeController::resume() {
    if (!job_->resume(hardwareThreads()))
        error_(tr("Nothing to resume: no landscape is open, or it is busy"), ErrorKind::BadInput);
}

void LandscapeController::cancel() {
    job_->cancel();
    status_->setText(tr("Cancelling (the finished columns are kept)..."));
}

QString LandscapeController::statusText() const {
    return status_->text();
}

void LandscapeController::onSnapshot() {
    const LandscapeSnapshot s = job_->takeSnapshot();
    if (!s.map)
        return;
    const bool first = !view_->map();
    view_->setScene(s.scene);
    if (spacing_->text().isEmpty())
        spacing_->setPlaceholderText(
            tr("auto: %1").arg(view_->picture().contourSpacing(), 0, 'g', 3));
    const LandscapeMap& m = *s.map;
    if (job_->busy()) {
        progress_->setRange(0, m.columns + m.seams);
        progress_->setValue(m.finishedColumns + m.finishedSeams);
        status_->setText(tr("Computing: %1 of %2 columns, %3 of %4 seams, %5 families")
                             .arg(m.finishedColumns)
                             .arg(m.columns)
                             .arg(m.finishedSeams)
                             .arg(m.seams)
                             .arg(m.analysis.families.size()));
    }
    if (inspected_.x() >= 0 && inspected_.x() < m.columns && inspected_.y() < m.rows) {
        panel_->showCell(m, inspected_.x(), inspected_.y());
        view_->setHighlight(m.cellClass(inspected_.x(), inspected_.y()));
    }
    if (first && !widened_) {
        // The landscape needs room: the right-hand column widens once.
        widened_ = true;
        window_->resizeDocks({dock_}, {std::max(dock_->width(), window_->width() * 9 / 20)},
                             Qt::Horizontal);
    }
    updatePath();
    updateActions();
}

void LandscapeController::onFinished(const QString& what, bool complete,
                                     const QStringList& stopped) {
    updateActions();
    const LandscapeMapPtr m = view_->map();
    if (what == "save") {
        status_->setText(tr("Saved the landscape"));
        return;
    }
    if (!m) {
        status_->setText(tr("No landscape"));
        return;
    }
    QString text = tr("%1 × %2 cells, %3 families, %4 lines, %5 merges")
                       .arg(m->columns)
                       .arg(m->rows)
                       .arg(m->analysis.families.size())
                       .arg(m->analysis.lines.size())
                       .arg(m->analysis.merges.size());
    if (what == "open" && !openedPath_.isEmpty())
        text = QFileInfo(openedPath_).fileName() + ": " + text;
    if (!complete)
        text += tr("; %1 of %2 columns and %3 of %4 seams computed (Landscape > Resume the "
                   "computation, or save it and resume with jamscope-cli landscape --resume)")
                    .arg(m->finishedColumns)
                    .arg(m->columns)
                    .arg(m->finishedSeams)
                    .arg(m->seams);
    status_->setText(text);
    if (what == "compute" && !stopped.isEmpty()) {
        QStringList shown = stopped.mid(0, 8);
        if (stopped.size() > shown.size())
            shown << tr("... and %1 more").arg(stopped.size() - shown.size());
        error_(tr("Landscape: %1 runs stopped early (their cells are missing):\n%2")
                   .arg(stopped.size())
                   .arg(shown.join('\n')),
               ErrorKind::NotConverged);
    }
}

SessionSettings LandscapeController::cellSettings(bool alongPhi) const {
    const LandscapeSnapshot& s = job_->snapshot();
    const LandscapeSpec& spec = s.map->spec;
    SessionSettings st;
    st.spec.protocol = alongPhi ? Protocol::Compression : spec.strain;
    st.spec.ensemble = Ensemble::FixedPhi;
    st.spec.targetPressure = 0;
    st.spec.minimizer.tolerance = spec.tolerance;
    st.precision = s.states->precision();
    st.step = alongPhi ? spec.phiAxis.step : spec.strainAxis.step;
    st.direction = 1;
    st.refine = spec.refine;
    st.stopAt = alongPhi ? spec.phiAxis.last() : spec.strainAxis.last();
    return st;
}

void LandscapeController::inspect(int column, int row) {
    const LandscapeSnapshot& s = job_->snapshot();
    if (!s.map || !s.states || !s.states->has(column, row))
        return;
    const LandscapeMap& m = *s.map;
    const QString title = tr("Landscape cell %1 = %2, φ = %3")
                              .arg(strainLetter(m))
                              .arg(m.strainValue(column), 0, 'g', 8)
                              .arg(m.phiValue(row), 0, 'g', 8);
    engine_.pause();
    engine_.startSession(s.states->cellPacking(column, row), cellSettings(false), title);
    inspected_ = {column, row};
    view_->setHighlight(m.cellClass(column, row));
    view_->setSecondary(-1);
    panel_->showCell(m, column, row);
    familyDock_->show();
    familyDock_->raise();
}

void LandscapeController::stepAlong(bool phi) {
    if (!job_->snapshot().map || !job_->snapshot().states)
        return;
    engine_.pause();
    engine_.configure(cellSettings(phi));
}

std::optional<QPointF> LandscapeController::pointOf(double gamma, double eta, double phi) const {
    const LandscapeMapPtr m = view_->map();
    if (!m)
        return std::nullopt;
    return QPointF(m->spec.strain == Protocol::Shear ? gamma : eta, phi);
}

bool LandscapeController::sessionOnLandscape() const {
    const LandscapeMapPtr m = view_->map();
    if (!m || sessionDelta_.size() != m->sourceDelta.size() || sessionDelta_.empty())
        return false;
    for (std::size_t i = 0; i < sessionDelta_.size(); ++i)
        if (std::abs(sessionDelta_[i] - m->sourceDelta[i]) > 1e-12)
            return false;
    return true;
}

void LandscapeController::updatePath() {
    if (!sessionOnLandscape()) {
        view_->setPath({});
        view_->setState(std::nullopt);
        return;
    }
    QPolygonF path;
    for (const SessionPoint& p : session_)
        path << *pointOf(p.gamma, p.eta, p.phi);
    view_->setPath(path);
    view_->setState(shown_ ? pointOf(shown_->gamma, shown_->eta, shown_->phi) : std::nullopt);
}

void LandscapeController::sessionStarted() {
    session_.clear();
    sessionDelta_.clear();
    shown_.reset();
    updatePath();
}

void LandscapeController::frameAppended(const FramePtr& f) {
    if (!f)
        return;
    if (session_.empty())
        sessionDelta_ = f->delta;
    session_.push_back({f->index, f->gamma, f->eta, f->phi});
}

void LandscapeController::historyCut(long count) {
    while (!session_.empty() && session_.back().index >= count)
        session_.pop_back();
}

void LandscapeController::frameShown(const FramePtr& f) {
    shown_ = f;
    if (f && sessionDelta_.empty())
        sessionDelta_ = f->delta;
    updatePath();
}

} // namespace jamscope
