#pragma once
// The Jamscope window: the packing view in the centre, controls on the left, live plots and the
// guide on the right, the events table and the timeline below, the status at the bottom. The window
// never runs physics: it sends commands to the engine thread and draws the frames it receives.
#include "DemoGuide.hpp"
#include "Engine.hpp"
#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <QTimer>
#include <optional>

class QComboBox;
class QLabel;
class QProgressDialog;
class QTextBrowser;

namespace jamscope {

class ControlPanel;
class EventTable;
class ExportMenu;
class Inspector;
class PackingView;
class PlotPanel;
class StatusPanel;
class Timeline;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Engine& engine() { return engine_; }
    PackingView* packingView() const { return view_; }
    PlotPanel* plots() const { return plots_; }
    EventTable* events() const { return events_; }
    Timeline* timeline() const { return timeline_; }
    StatusPanel* status() const { return status_; }
    ControlPanel* controls() const { return controls_; }
    /// File > Export: pictures, plots, movies.
    ExportMenu* exports() const { return exports_; }
    /// The frame on display (the latest, or the one scrubbed to).
    FramePtr shownFrame() const { return shown_; }
    /// Errors are shown as dialogs, or (headless) collected here and printed.
    void setHeadless(bool headless) { headless_ = headless; }
    QStringList errors() const { return errors_; }
    /// What the first error was (meaningful when errors() is not empty).
    ErrorKind firstErrorKind() const { return firstError_; }
    /// The guide's text, the inspector's (what was clicked), and the read-out of the strain,
    /// the direction and where a Run stops.
    QString guideText() const;
    QString inspectorText() const;
    QString readoutText() const;
    /// The progress dialog of New packing while it is open (else null).
    QProgressDialog* generationProgress() const;

    /// The speed limits offered for a Run, in steps a second (0: as fast as it computes).
    static QList<double> speedChoices();

public slots:
    void openPreset(const QString& name);
    void openFile(const QString& path);
    void startDemo(const jamscope::Demo& demo);
    /// Generates a packing in the engine thread, with a progress dialog whose Cancel stops it
    /// (the session before it stays).
    void startGeneration(const jamscope::GenerateRequest& request);

protected:
    void closeEvent(QCloseEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void buildMenus();
    void buildRunBar(QMenu* run);
    void connectEngine();
    void onFrameReady();
    void onSessionStarted(const QString& title);
    void onPresetLoaded(const QString& name);
    void onPackingOpened(const QString& source, const QString& note);
    void onTrajectoryOpened(const QString& source, long frames, int changes);
    void display(const FramePtr& frame, const FramePtr& overlay = {});
    void showEventAt(long frameBefore, long frameAfter);
    void applySettings();
    void applyDisplay();
    void updateReadout();
    void error(const QString& text, ErrorKind kind);
    void newPacking();
    void inspectContact(int index);

    static constexpr qint64 refreshMs = 16; ///< the least time between two updates (60 Hz)
    QTimer frameTimer_;
    QElapsedTimer lastUpdate_;
    Engine engine_;
    PackingView* view_;
    PlotPanel* plots_;
    EventTable* events_;
    Timeline* timeline_;
    StatusPanel* status_;
    ControlPanel* controls_;
    QTextBrowser* guide_;
    ExportMenu* exports_ = nullptr;
    Inspector* inspector_;
    QLabel* readout_ = nullptr;
    QComboBox* speed_ = nullptr;
    QPointer<QProgressDialog> progress_;
    FramePtr shown_;
    long appended_ = -1;       ///< last frame index added to the plots and tables
    bool following_ = true;    ///< show the latest frame (false while scrubbed back)
    std::optional<Demo> demo_; ///< a demo running up to its first change
    bool headless_ = false;
    QStringList errors_;
    ErrorKind firstError_ = ErrorKind::System;
};

} // namespace jamscope
