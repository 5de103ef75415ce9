#pragma once
// The landscape in the window: a "Landscape" dock (the landscape view, its display options, the
// hover read-out and the progress of a computation) and a "Family" dock (LandscapePanel), the
// File menu's landscape actions (open, save, export the picture), and a Landscape menu (compute
// around the packing shown, resume, cancel, colouring, contours, fit).
//
// It ties the landscape to the session: a click on a cell starts a session on that cell's exact
// packing, stepped with the landscape's strain at fixed phi (EngineWorker::startSession), and
// highlights the cell's family; the state shown in the packing view is marked on the landscape and
// the session's path drawn, when the session is on the landscape's disks (the same delta). The
// landscape's work runs in its own thread (LandscapeJob); errors go to the window's dialogs.
#include "Engine.hpp"
#include "LandscapeColors.hpp"
#include "LandscapeDialog.hpp"
#include "LandscapeJob.hpp"
#include <QObject>
#include <QPoint>
#include <functional>
#include <optional>
#include <vector>

class QAction;
class QComboBox;
class QCheckBox;
class QDockWidget;
class QLabel;
class QLineEdit;
class QMainWindow;
class QMenu;
class QMenuBar;
class QProgressBar;
class QPushButton;

namespace jamscope {

class LandscapePanel;
class LandscapeView;

class LandscapeController : public QObject {
    Q_OBJECT
public:
    using ErrorSink = std::function<void(const QString&, ErrorKind)>;
    /// Adds the two docks to the window.
    LandscapeController(QMainWindow* window, Engine& engine, ErrorSink error);
    ~LandscapeController() override;

    /// Puts the docks in tabs beside the plots and the guide, hidden until there is a landscape
    /// (after the window restored a saved layout, which may have had them elsewhere).
    void arrangeDocks();
    /// Open landscape..., Save landscape..., Export landscape picture...
    void addFileActions(QMenu* file);
    /// The Landscape menu.
    void addMenu(QMenuBar* bar);

    /// Whether the file is a landscape file (io/LandscapeFile.hpp).
    static bool isLandscapeFile(const QString& path);
    void openLandscape(const QString& path);
    void saveLandscape(const QString& path);
    /// The picture of the view as PNG, SVG or PDF (by the extension); false and an error dialog
    /// on failure.
    bool exportPicture(const QString& path, QSize size);
    /// Computes a landscape around the current state of the session (taken in the engine thread).
    void computeAround(const LandscapeRequest& request);
    void resume();
    void cancel();
    /// The view's colouring and contour spacing (0: the default), as the dock's controls set them.
    void setDisplay(LandscapeColoring coloring, double contourSpacing);
    /// Starts a session on the exact packing of a cell and shows its family.
    void inspect(int column, int row);

    // ---- what the window tells it ---------------------------------------------------------
    void sessionStarted();
    void frameAppended(const FramePtr& frame);
    /// Frames from index `count` on were replaced (a step back).
    void historyCut(long count);
    void frameShown(const FramePtr& frame);

    LandscapeView* view() const { return view_; }
    LandscapePanel* panel() const { return panel_; }
    LandscapeJob* job() const { return job_; }
    QDockWidget* dock() const { return dock_; }
    QDockWidget* familyDock() const { return familyDock_; }
    /// The line under the view: what the job does or did.
    QString statusText() const;
    /// The cell inspected last, or (-1, -1).
    QPoint inspectedCell() const { return inspected_; }

private:
    struct SessionPoint {
        long index;
        double gamma, eta, phi;
    };
    QWidget* buildDock();
    void onSnapshot();
    void onFinished(const QString& what, bool complete, const QStringList& stopped);
    void updateActions();
    void updatePath();
    void stepAlong(bool phi);
    void applySpacing();
    /// The session's settings for a landscape cell: the landscape's strain (or compression,
    /// alongPhi) at fixed phi, its step, tolerance and refinement, in its precision.
    SessionSettings cellSettings(bool alongPhi) const;
    std::optional<QPointF> pointOf(double gamma, double eta, double phi) const;
    bool sessionOnLandscape() const;

    QMainWindow* window_;
    Engine& engine_;
    ErrorSink error_;
    LandscapeJob* job_;
    LandscapeView* view_ = nullptr;
    LandscapePanel* panel_ = nullptr;
    QDockWidget* dock_ = nullptr;
    QDockWidget* familyDock_ = nullptr;
    QComboBox* coloring_ = nullptr;
    QCheckBox* contours_ = nullptr;
    QCheckBox* lines_ = nullptr;
    QLineEdit* spacing_ = nullptr;
    QLabel* readout_ = nullptr;
    QLabel* status_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QAction *open_ = nullptr, *save_ = nullptr, *export_ = nullptr, *compute_ = nullptr,
            *resume_ = nullptr, *cancel_ = nullptr;
    QPoint inspected_{-1, -1};
    QString openedPath_;
    bool widened_ = false;
    FramePtr shown_;
    std::vector<double> sessionDelta_;
    std::vector<SessionPoint> session_;
};

} // namespace jamscope
