#include "MainWindow.hpp"
#include "ControlPanel.hpp"
#include "EventTable.hpp"
#include "ExportMenu.hpp"
#include "HelpMenu.hpp"
#include "Inspector.hpp"
#include "ModulusName.hpp"
#include "NewPackingDialog.hpp"
#include "PackingView.hpp"
#include "PlotPanel.hpp"
#include "PlotPanelStyle.hpp"
#include "StatusPanel.hpp"
#include "Timeline.hpp"
#include "protocols/Preset.hpp"
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace jamscope {

namespace {
QDockWidget* dock(QMainWindow* w, const QString& title, const QString& name, QWidget* content,
                  Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, w);
    d->setObjectName(name);
    d->setWidget(content);
    w->addDockWidget(area, d);
    return d;
}
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("Jamscope"));
    setAcceptDrops(true);
    view_ = new PackingView(this);
    setCentralWidget(view_);

    controls_ = new ControlPanel(this);
    inspector_ = new Inspector(this);
    status_ = new StatusPanel(this);
    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->addWidget(controls_);
    leftLayout->addWidget(status_);
    leftLayout->addWidget(inspector_);
    leftLayout->addStretch(1);
    // The column scrolls rather than set the window's least height: the window fits a 1280 x 720
    // projector.
    auto* leftScroll = new QScrollArea(this);
    leftScroll->setWidget(left);
    leftScroll->setWidgetResizable(true);
    leftScroll->setFrameShape(QFrame::NoFrame);
    leftScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    leftScroll->setMinimumWidth(left->minimumSizeHint().width() +
                                leftScroll->verticalScrollBar()->sizeHint().width());
    QDockWidget* controlsDock =
        dock(this, tr("Controls"), "controls", leftScroll, Qt::LeftDockWidgetArea);

    plots_ = new PlotPanel(this);
    plots_->setMinimumWidth(360);
    QDockWidget* plotsDock = dock(this, tr("Plots"), "plots", plots_, Qt::RightDockWidgetArea);
    guide_ = new QTextBrowser(this);
    QDockWidget* guideDock = dock(this, tr("Guide"), "guide", guide_, Qt::RightDockWidgetArea);

    events_ = new EventTable(this);
    timeline_ = new Timeline(this);
    auto* bottom = new QWidget(this);
    auto* bottomLayout = new QVBoxLayout(bottom);
    bottomLayout->addWidget(timeline_);
    bottomLayout->addWidget(events_);
    QDockWidget* eventsDock =
        dock(this, tr("Events and timeline"), "events", bottom, Qt::BottomDockWidgetArea);
    // Default proportions: the view in the middle, plots a third of the width, the events low.
    resizeDocks({controlsDock, plotsDock}, {300, 520}, Qt::Horizontal);
    resizeDocks({plotsDock, guideDock}, {600, 300}, Qt::Vertical);
    resizeDocks({eventsDock}, {130}, Qt::Vertical);
    statusBar()->showMessage(tr("Ready"));

    buildMenus();
    connectEngine();
    connect(controls_, &ControlPanel::settingsChanged, this, &MainWindow::applySettings);
    connect(controls_, &ControlPanel::displayChanged, this, &MainWindow::applyDisplay);
    connect(timeline_, &Timeline::scrubbed, this, [this](long index) {
        following_ = index >= engine_.worker()->frameCount() - 1;
        display(engine_.worker()->frameAt(index));
    });
    connect(events_, &EventTable::eventSelected, this,
            [this](int, long before, long after) { showEventAt(before, after); });
    connect(view_, &PackingView::diskPicked, inspector_, &Inspector::pickDisk);
    connect(view_, &PackingView::contactPicked, this, &MainWindow::inspectContact);
    connect(inspector_, &Inspector::pickChanged, this,
            [this] { view_->setHighlight(inspector_->pickedDisks()); });

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    applySettings();
    applyDisplay();
}

void MainWindow::connectEngine() {
    EngineWorker* w = engine_.worker();
    // At most one update per display refresh: a fast engine (hundreds of steps a second at small
    // N) would otherwise keep the GUI thread, and the rasterizer behind it, busy on frames nobody
    // sees, and take CPU from the engine. Frames stay coalesced in the worker meanwhile.
    frameTimer_.setSingleShot(true);
    connect(&frameTimer_, &QTimer::timeout, this, &MainWindow::onFrameReady);
    connect(
        w, &EngineWorker::frameReady, this,
        [this] {
            if (frameTimer_.isActive())
                return;
            const qint64 since = lastUpdate_.isValid() ? lastUpdate_.elapsed() : refreshMs;
            if (since >= refreshMs)
                onFrameReady();
            else
                frameTimer_.start(int(refreshMs - since));
        },
        Qt::QueuedConnection);
    connect(w, &EngineWorker::sessionStarted, this, &MainWindow::onSessionStarted,
            Qt::QueuedConnection);
    connect(
        w, &EngineWorker::presetLoaded, this, [this](const QString& name) { onPresetLoaded(name); },
        Qt::QueuedConnection);
    connect(w, &EngineWorker::packingOpened, this, &MainWindow::onPackingOpened,
            Qt::QueuedConnection);
    connect(w, &EngineWorker::trajectoryOpened, this, &MainWindow::onTrajectoryOpened,
            Qt::QueuedConnection);
    connect(w, &EngineWorker::errorOccurred, this, &MainWindow::error, Qt::QueuedConnection);
    connect(
        w, &EngineWorker::message, this,
        [this](const QString& m) { statusBar()->showMessage(m, 5000); }, Qt::QueuedConnection);
    connect(
        w, &EngineWorker::settingsChanged, this,
        [this](const SessionSettings& s) {
            controls_->setSettings(s);
            updateReadout();
        },
        Qt::QueuedConnection);
    connect(
        w, &EngineWorker::reachedStop, this,
        [this](double q) {
            statusBar()->showMessage(
                tr("Run reached %1 = %2, where it stops; Run again to go on "
                   "past it")
                    .arg(shown_ ? strainSymbol(shown_->strainName) : QStringLiteral("the strain"))
                    .arg(q, 0, 'g', 10));
        },
        Qt::QueuedConnection);
    connect(
        w, &EngineWorker::generationProgress, this,
        [this](double phi, double p) {
            if (progress_)
                progress_->setLabelText(tr("Compressing from φ = 0.1: φ = %1, p = %2")
                                            .arg(phi, 0, 'f', 5)
                                            .arg(p, 0, 'g', 3));
        },
        Qt::QueuedConnection);
    connect(
        w, &EngineWorker::busyChanged, this,
        [this](bool busy) {
            if (!busy && progress_)
                progress_->close();
        },
        Qt::QueuedConnection);
}

MainWindow::~MainWindow() = default;

QString MainWindow::guideText() const {
    return guide_->toPlainText();
}

QString MainWindow::inspectorText() const {
    return inspector_->text();
}

QString MainWindow::readoutText() const {
    return readout_->text();
}

QProgressDialog* MainWindow::generationProgress() const {
    return progress_;
}

QList<double> MainWindow::speedChoices() {
    return {0, 50, 20, 10, 5, 2, 1};
}

void MainWindow::buildMenus() {
    auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, auto slot) {
        QAction* a = menu->addAction(text);
        a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        return a;
    };
    QMenu* file = menuBar()->addMenu(tr("&File"));
    add(file, tr("&New packing..."), QKeySequence::New, [this] { newPacking(); });
    add(file, tr("&Open..."), QKeySequence::Open, [this] {
        QSettings s;
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open a packing or a trajectory"), s.value("lastFolder").toString(),
            tr("Packings and trajectories (*.h5 *.h5md *.hdf5 *.xyz *.extxyz *.data *.lmp *.dump "
               "*.lammpstrj);;H5MD (*.h5 *.h5md *.hdf5);;Extended XYZ (*.xyz *.extxyz);;LAMMPS "
               "(*.data *.lmp *.dump *.lammpstrj)"));
        if (!path.isEmpty())
            openFile(path);
    });
    add(file, tr("&Save state..."), QKeySequence::Save, [this] {
        QSettings s;
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Save state"), s.value("lastFolder").toString(),
                                         tr("H5MD (*.h5);;Extended XYZ (*.xyz)"));
        if (!path.isEmpty())
            engine_.savePacking(path);
    });
    add(file, tr("Save session..."), QKeySequence(tr("Ctrl+Shift+S")), [this] {
        QSettings s;
        const QString path = QFileDialog::getSaveFileName(this, tr("Save session (trajectory)"),
                                                          s.value("lastFolder").toString(),
                                                          tr("H5MD trajectory (*.h5)"));
        if (!path.isEmpty())
            engine_.saveSession(path);
    });
    exports_ = new ExportMenu(
        file, view_, plots_, engine_.worker(),
        [this](const QString& text) { error(text, ErrorKind::System); }, this);
    file->addSeparator();
    add(file, tr("&Quit"), QKeySequence::Quit, [this] { close(); });

    buildRunBar(menuBar()->addMenu(tr("&Run")));

    QMenu* presets = menuBar()->addMenu(tr("&Presets"));
    for (const auto& name : presetNames()) {
        const Preset p = loadPreset(name);
        QAction* a = presets->addAction(QString::fromStdString(p.title));
        a->setToolTip(QString::fromStdString(p.description));
        const QString n = QString::fromStdString(name);
        connect(a, &QAction::triggered, this, [this, n] { openPreset(n); });
    }
    QMenu* demos = menuBar()->addMenu(tr("&Demos"));
    for (const Demo& d : {pointChangeDemo(), jumpChangeDemo()}) {
        QAction* a = demos->addAction(d.title);
        connect(a, &QAction::triggered, this, [this, d] { startDemo(d); });
    }
    // Every dock and the toolbar can be closed; here they come back.
    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    add(viewMenu, tr("&Fit"), QKeySequence(Qt::Key_F), [this] { view_->fitView(); });
    viewMenu->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>())
        viewMenu->addAction(d->toggleViewAction());
    for (QToolBar* t : findChildren<QToolBar*>())
        viewMenu->addAction(t->toggleViewAction());
    addHelpMenu(this);
}

void MainWindow::buildRunBar(QMenu* run) {
    QToolBar* bar = addToolBar(tr("Run toolbar"));
    bar->setObjectName("runbar");
    const auto both = [&](const QString& text, const QKeySequence& key, auto slot) {
        QAction* a = run->addAction(text);
        a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        bar->addAction(a);
    };
    both(tr("Step"), QKeySequence(Qt::Key_Right), [this] { engine_.step(); });
    both(tr("Run"), QKeySequence(Qt::Key_R), [this] { engine_.run(); });
    both(tr("Pause"), QKeySequence(Qt::Key_Space), [this] { engine_.pause(); });
    both(tr("Step back"), QKeySequence(Qt::Key_Left), [this] { engine_.stepBack(); });
    both(tr("Reverse"), QKeySequence(Qt::Key_V), [this] { engine_.reverse(); });
    both(tr("Reset"), QKeySequence(tr("Ctrl+R")), [this] { engine_.reset(); });
    bar->addSeparator();
    speed_ = new QComboBox(bar);
    speed_->setObjectName("speed");
    speed_->setToolTip(tr("The most steps a second a Run takes"));
    for (const double v : speedChoices())
        speed_->addItem(v > 0 ? tr("%1 steps/s").arg(v) : tr("full speed"), v);
    connect(speed_, &QComboBox::currentIndexChanged, this,
            [this] { engine_.worker()->setSpeedLimit(speed_->currentData().toDouble()); });
    bar->addWidget(speed_);
    bar->addSeparator();
    readout_ = new QLabel(bar);
    readout_->setObjectName("readout");
    // Wide enough for the longest read-out: a toolbar does not grow a widget when its text does.
    readout_->setMinimumWidth(readout_->fontMetrics().horizontalAdvance(
        QStringLiteral("γ = -0.00123456   ← backward;  Run stops at γ = -0.00123456")));
    readout_->setToolTip(tr("The strain shown, the direction of Step and Run (Reverse flips "
                            "it), and where a Run stops"));
    bar->addWidget(readout_);
    updateReadout();
}

void MainWindow::updateReadout() {
    if (!readout_)
        return;
    const SessionSettings& s = controls_->shownSettings();
    const QString q =
        shown_ ? strainSymbol(shown_->strainName) : strainSymbol(strainName(s.spec.protocol));
    QString text = shown_ ? QStringLiteral("%1 = %2").arg(q).arg(shown_->strain, 0, 'g', 8)
                          : QStringLiteral("%1 = —").arg(q);
    text += s.direction > 0 ? tr("   → forward") : tr("   ← backward");
    const bool ahead =
        shown_ && std::isfinite(s.stopAt) && s.direction * (s.stopAt - shown_->strain) > 0;
    text += ahead ? tr(";  Run stops at %1 = %2").arg(q).arg(s.stopAt, 0, 'g', 8)
                  : tr(";  Run goes on until paused");
    readout_->setText(text);
}

void MainWindow::openPreset(const QString& name) {
    // The engine reads the preset and reports an error once; the guide follows its success.
    demo_.reset();
    engine_.loadPreset(name);
}

void MainWindow::onPresetLoaded(const QString& name) {
    if (demo_)
        return; // the demo's guide
    try {
        const Preset p = loadPreset(name.toStdString());
        guide_->setHtml(QStringLiteral("<h3>%1</h3><p>%2</p><p><i>Paper figure: %3</i></p>")
                            .arg(QString::fromStdString(p.title).toHtmlEscaped(),
                                 QString::fromStdString(p.description).toHtmlEscaped(),
                                 QString::fromStdString(p.figure)));
    } catch (const std::exception& e) {
        error(QString::fromStdString(e.what()), ErrorKind::BadInput);
    }
}

void MainWindow::openFile(const QString& path) {
    demo_.reset();
    QSettings().setValue("lastFolder", QFileInfo(path).absolutePath());
    engine_.loadPacking(path);
}

void MainWindow::startDemo(const Demo& demo) {
    engine_.loadPreset(demo.preset);
    demo_ = demo;
    guide_->setHtml(tr("<h3>%1</h3><p>Straining step by step up to the first contact "
                       "change...</p>")
                        .arg(demo.title));
}

void MainWindow::onPackingOpened(const QString& source, const QString& note) {
    const FramePtr first = engine_.worker()->frameAt(0);
    if (!first)
        return;
    QString html = tr("<h3>%1</h3><p>%2 disks, &phi; = %3, p = %4, at fixed packing fraction: "
                      "the packing as it is.</p>")
                       .arg(QFileInfo(source).fileName().toHtmlEscaped())
                       .arg(first->size())
                       .arg(first->phi, 0, 'g', 8)
                       .arg(first->pressure, 0, 'g', 6);
    if (!note.isEmpty())
        html += QStringLiteral("<p><b>%1</b></p>").arg(note.toHtmlEscaped());
    html += tr("<p>Choose the protocol, or <i>Fixed pressure</i> with a target, in the "
               "controls.</p>");
    guide_->setHtml(html);
}

void MainWindow::onTrajectoryOpened(const QString& source, long frames, int changes) {
    const FramePtr last = engine_.worker()->frameAt(frames - 1);
    if (!last)
        return;
    guide_->setHtml(
        tr("<h3>%1</h3><p>A trajectory of %2 states of %3 disks, %4 %5 from %6 to "
           "%7, with %8 contact changes.</p><p>Scrub the timeline or choose an event "
           "to see any state; Step and Run go on from the last one.</p>")
            .arg(QFileInfo(source).fileName().toHtmlEscaped())
            .arg(frames)
            .arg(last->size())
            .arg(strainSymbol(last->strainName))
            .arg(last->ensemble == Ensemble::FixedPressure
                     ? tr("at fixed pressure p = %1").arg(last->targetPressure)
                     : tr("at fixed φ"))
            .arg(engine_.worker()->frameAt(0) ? engine_.worker()->frameAt(0)->strain : last->strain,
                 0, 'g', 8)
            .arg(last->strain, 0, 'g', 8)
            .arg(changes));
}

void MainWindow::onSessionStarted(const QString& title) {
    inspector_->clearPick();
    plots_->clear();
    events_->clear();
    timeline_->setFrameCount(0);
    timeline_->clearEventMarks();
    appended_ = -1;
    following_ = true;
    setWindowTitle(tr("Jamscope - %1").arg(title));
}

void MainWindow::onFrameReady() {
    lastUpdate_.start();
    EngineWorker* w = engine_.worker();
    // The cut first: a step back after it shows in the latest frame (index <= appended_).
    long cut = w->takeHistoryCut();
    const FramePtr latest = w->takeLatestFrame();
    if (!latest)
        return;
    if (latest->index <= appended_)
        cut = cut < 0 ? latest->index : std::min(cut, latest->index);
    // Frames past the cut are gone: so are their points, events and marks.
    if (cut >= 0 && cut <= appended_) {
        plots_->truncate(cut);
        events_->truncate(cut);
        timeline_->truncateEventMarks(cut);
        appended_ = cut - 1;
    }
    // Frames coalesce: add every frame since the last one seen to the plots and tables.
    for (long i = appended_ + 1; i <= latest->index; ++i) {
        const FramePtr f = w->frameAt(i);
        if (!f && i >= w->frameCount())
            break; // cut meanwhile: the next frameReady brings the new frames
        if (!f)
            continue; // unreadable (the worker reported it)
        const ModulusName m = modulusName(f->protocol, f->ensemble);
        events_->eventModel()->setSymbols(energySymbol(f->ensemble), m.symbol, m.details);
        plots_->appendFrame(f);
        appended_ = i;
        if (!f->events.empty()) {
            events_->addEvents(f->events, i);
            for (const auto& e : f->events)
                timeline_->addEventMarks(i, e.type);
        }
    }
    timeline_->setFrameCount(latest->index + 1);
    if (following_) {
        timeline_->setCurrent(latest->index);
        display(latest);
    }
    // The plots redraw now rather than on their own timer, so that the whole window is repainted
    // and composed once per update (with a GL widget inside, each composition is a full-window
    // pass, about 10 ms on a software rasterizer).
    plots_->flush();
    if (demo_) {
        if (!latest->events.empty() && latest->index > 0) {
            guide_->setHtml(demo_->explanation);
            demo_.reset();
            showEventAt(latest->index - 1, latest->index);
        } else if (!engine_.worker()->running()) {
            engine_.step();
        }
    }
}

void MainWindow::display(const FramePtr& frame, const FramePtr& overlay) {
    if (!frame)
        return;
    shown_ = frame;
    view_->setFrame(frame);
    view_->setOverlay(overlay);
    status_->setFrame(frame);
    inspector_->setFrame(frame);
    plots_->setCurrentStrain(frame->strain);
    updateReadout();
}

void MainWindow::showEventAt(long before, long after) {
    const FramePtr a = engine_.worker()->frameAt(before), b = engine_.worker()->frameAt(after);
    if (!b)
        return;
    following_ = after >= engine_.worker()->frameCount() - 1;
    timeline_->setCurrent(after);
    display(b, a);
}

void MainWindow::applySettings() {
    engine_.choose(controls_->choices());
}

void MainWindow::applyDisplay() {
    controls_->saveDisplay();
    view_->setColoring(controls_->coloring());
    view_->setShowContacts(controls_->showContacts());
    view_->setShowMotion(controls_->showMotion());
    view_->setShowImages(controls_->showImages());
}

void MainWindow::error(const QString& text, ErrorKind kind) {
    if (errors_.isEmpty())
        firstError_ = kind;
    errors_ << text;
    if (headless_)
        return;
    QMessageBox::warning(this, tr("Jamscope"), text);
}

void MainWindow::newPacking() {
    NewPackingDialog dialog(this);
    if (dialog.exec() == QDialog::Accepted)
        startGeneration(dialog.request());
}

void MainWindow::startGeneration(const GenerateRequest& request) {
    if (progress_)
        return; // one at a time
    progress_ = new QProgressDialog(tr("Starting..."), tr("Cancel"), 0, 0, this);
    progress_->setObjectName("generationProgress");
    progress_->setWindowTitle(tr("New packing"));
    progress_->setWindowModality(Qt::WindowModal);
    progress_->setMinimumDuration(0);
    progress_->setAttribute(Qt::WA_DeleteOnClose);
    // Cancel stops the generator within one minimization step; the session before it stays.
    connect(progress_, &QProgressDialog::canceled, this, [this] { engine_.pause(); });
    progress_->show();
    engine_.generate(request);
}

void MainWindow::inspectContact(int k) {
    if (shown_ && k >= 0 && k < static_cast<int>(shown_->contacts.size()))
        inspector_->pickContact(shown_->contacts[k]);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    engine_.pause();
    QMainWindow::closeEvent(e);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls())
        e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
    const auto urls = e->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile())
        openFile(urls.first().toLocalFile());
}

} // namespace jamscope
