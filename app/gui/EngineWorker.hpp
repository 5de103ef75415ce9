#pragma once
// The engine thread of the app. The worker lives in its own QThread and owns the session; the GUI
// sends it commands through queued slots (honoured in order) and receives frames.
//
// Frames: the latest frame wins. Each new state is published into one slot; frameReady() is
// emitted only when the GUI has taken the previous frame, so a fast engine never floods the event
// queue. Every frame is also appended to the session's frame history (FrameHistory: within a memory
// budget, the oldest frames spilled to a temporary file), which the GUI reads (frames are
// immutable) to scrub back in time. If the history cannot be spilled, errorOccurred() says so once
// per session and the frames stay in memory. Pause is not a queued command: pause() sets an atomic
// flag that the minimizer polls, so a run stops within one minimization step.
#include "generation/HexagonalCrystal.hpp"
#include "generation/JammingGenerator.hpp"
#include "session/Frame.hpp"
#include "session/FrameHistory.hpp"
#include "session/Session.hpp"
#include <QMutex>
#include <QObject>
#include <QString>
#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

namespace jamscope {

/// What an error was: what the user gave (a parameter, a file, a preset), a run that did not
/// converge, or a failure of the system (a file that cannot be written, a full disk).
enum class ErrorKind { BadInput, NotConverged, System };

/// What the control panel chooses. The worker merges it into its session settings, which it alone
/// owns: the direction (Reverse), the refinement width and the memory budgets are not the panel's
/// and are kept.
struct ControlChoices {
    Protocol protocol = Protocol::Shear;
    Ensemble ensemble = Ensemble::FixedPhi;
    double targetPressure = 1e-4; ///< used at fixed pressure only
    double step = 1e-4;
    bool adaptive = false;
    double stopAt = std::numeric_limits<double>::quiet_NaN(); ///< where a Run stops (NaN: none)
    /// What the scene shows (the arrows of dr/dq, disks coloured by their pressure): the frames
    /// carry only that (FrameContent).
    bool motion = true;
    bool diskPressure = true;
    Precision precision = Precision::LongDouble;
    /// Into these settings: isotropic compression is at fixed phi, and the tolerance is the
    /// paper's for the ensemble (paperTolerance).
    void applyTo(SessionSettings& settings) const;
};

/// What "New packing" asks for: a disordered packing (JammingSpec) or a crystal (CrystalSpec).
struct GenerateRequest {
    bool crystal = false;
    JammingSpec jamming;
    CrystalSpec lattice;
};

class EngineWorker : public QObject {
    Q_OBJECT
public:
    explicit EngineWorker(QObject* parent = nullptr);
    ~EngineWorker() override;

    /// Thread-safe: stops a run (or a generation) within one minimization step. The last
    /// accepted state stays.
    void pause() { pause_.store(true); }
    bool running() const { return running_.load(); }
    /// Thread-safe: at most this many steps a second during a Run (0: as fast as it computes),
    /// taking effect at the next step.
    void setSpeedLimit(double stepsPerSecond) { speedLimit_.store(stepsPerSecond); }
    double speedLimit() const { return speedLimit_.load(); }
    /// Thread-safe: the newest frame; re-arms frameReady().
    FramePtr takeLatestFrame();
    /// Thread-safe: the lowest index from which a step back cut the history since the last call
    /// (frames from there on were replaced), or -1 if it was not cut.
    long takeHistoryCut();
    /// Thread-safe: one frame of the session so far (the timeline), read back from the spill file
    /// if need be; null out of range or if it cannot be read (errorOccurred() says why).
    FramePtr frameAt(long index);
    long frameCount() const;
    /// Thread-safe: the memory budget of the frame history (FrameHistory::defaultBudget unless
    /// set), and the folder of its spill file (the system's temporary folder unless set; used
    /// when the next spill file is created, at the first spill of a session).
    void setHistoryBudget(std::size_t bytes) { history_.setBudget(bytes); }
    void setHistorySpillFolder(const QString& folder);

    // Engine-thread commands that Engine queues (not slots: their arguments are no metatypes).
    /// Starts a session on this packing with these settings as they are (a landscape cell: its
    /// exact minimized state, stepped with the landscape's protocol at fixed phi), what the
    /// frames carry kept from the scene. The session before stays, with its settings, if the
    /// packing is refused.
    void startSession(const jamscope::Packing<long double>& packing,
                      const jamscope::SessionSettings& settings, const QString& title);
    /// Calls f with the current state (nothing without a session), in the engine thread.
    void withState(const std::function<void(const jamscope::Packing<long double>&)>& f);

public slots:
    void loadPacking(const QString& path);
    void loadPreset(const QString& name);
    void generate(const jamscope::GenerateRequest& request);
    /// Replaces the session settings as a whole (a change of precision restarts the session
    /// from the current state), except what the frames carry: that is the scene's, set by the
    /// control panel's choices (choose).
    void configure(const jamscope::SessionSettings& settings);
    /// Merges the control panel's choices into the session settings.
    void choose(const jamscope::ControlChoices& choices);
    void step();
    /// Steps until `target` if it is finite; else to the settings' stopAt if it lies ahead in
    /// the current direction, else until paused.
    void run(double target);
    void stepBack();
    void reverse();
    void reset();
    void savePacking(const QString& path);
    void saveSession(const QString& path);

signals:
    void frameReady();
    void busyChanged(bool busy);
    /// The generator's progress during New packing.
    void generationProgress(double phi, double pressure);
    /// A Run stopped at the settings' stopAt.
    void reachedStop(double strain);
    void message(const QString& text);
    void errorOccurred(const QString& text, jamscope::ErrorKind kind);
    /// A new session started (loaded, generated, preset, reset): the frame history restarts.
    void sessionStarted(const QString& title);
    /// A preset was loaded with these settings.
    void presetLoaded(const QString& name, const jamscope::SessionSettings& settings);
    /// The session settings changed (configure, choose, reverse, a preset, a file opened).
    void settingsChanged(const jamscope::SessionSettings& settings);
    /// A packing from a file or the generator started a session, at fixed phi as it is; the
    /// note says if it had to be minimized (empty if not).
    void packingOpened(const QString& source, const QString& note);
    /// A trajectory (of `strain -o` or Save session) started a session: its states are the
    /// timeline, its events those of the table, and a run goes on from the last state.
    void trajectoryOpened(const QString& source, long frames, int changes);

private:
    void start(const Packing<long double>& initial, const QString& title);
    /// Starts a session with these settings; the settings before stay if it is refused.
    void startWith(const Packing<long double>& initial, const SessionSettings& settings,
                   const QString& title);
    void startAsItIs(const Packing<long double>& packing, const QString& title);
    void resume(const QString& path);
    void apply(const SessionSettings& settings);
    void publish(const FramePtr& frame, bool appendToHistory);
    void record(const FramePtr& frame);
    void clearHistory();
    template <class F>
    void guarded(const char* what, F&& f);

    std::unique_ptr<Session> session_;
    SessionSettings settings_; ///< the one copy of the session settings
    /// Waits until a Run at the speed limit may take its next step (from `last`), or a pause.
    void pace(std::chrono::steady_clock::time_point& last) const;

    std::atomic<bool> pause_{false};
    std::atomic<double> speedLimit_{0};
    std::atomic<bool> running_{false};
    std::atomic<bool> framePending_{false};
    mutable QMutex mutex_; ///< guards latest_ and historyCut_; history_ has its own lock
    FramePtr latest_;
    long historyCut_ = -1;
    FrameHistory history_;
    std::atomic<bool> spillReported_{false};
    std::atomic<bool> readReported_{false};
};

} // namespace jamscope

Q_DECLARE_METATYPE(jamscope::SessionSettings)
Q_DECLARE_METATYPE(jamscope::GenerateRequest)
Q_DECLARE_METATYPE(jamscope::ControlChoices)
Q_DECLARE_METATYPE(jamscope::ErrorKind)
