#pragma once
// The engine thread of the app. The worker lives in its own QThread and owns the session; the GUI
// sends it commands through queued slots (honoured in order) and receives frames.
//
// Frames: the latest frame wins. Each new state is published into one slot; frameReady() is
// emitted only when the GUI has taken the previous frame, so a fast engine never floods the event
// queue. Every frame is also appended to the session's frame history, which the GUI reads (frames
// are immutable) to scrub back in time. Pause is not a queued command: pause() sets an atomic flag
// that the minimizer polls, so a run stops within one minimization step.
#include "Frame.hpp"
#include "HexagonalCrystal.hpp"
#include "JammingGenerator.hpp"
#include "Session.hpp"
#include <QMutex>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace jamscope {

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
    /// Thread-safe: the newest frame; re-arms frameReady().
    FramePtr takeLatestFrame();
    /// Thread-safe: every frame of the session so far (the timeline), and one of them.
    std::vector<FramePtr> frames() const;
    FramePtr frameAt(long index) const;
    long frameCount() const;

public slots:
    void loadPacking(const QString& path);
    void loadPreset(const QString& name);
    void generate(const jamscope::GenerateRequest& request);
    void configure(const jamscope::SessionSettings& settings, jamscope::Precision precision);
    void step();
    /// Steps until paused, or until `target` if it is finite.
    void run(double target);
    void stepBack();
    void reverse();
    void reset();
    void savePacking(const QString& path);
    void saveSession(const QString& path);

signals:
    void frameReady();
    void busyChanged(bool busy);
    void message(const QString& text);
    void errorOccurred(const QString& text);
    /// A new session started (loaded, generated, preset, reset): the frame history restarts.
    void sessionStarted(const QString& title);
    /// A preset was loaded with these settings.
    void presetLoaded(const QString& name, const jamscope::SessionSettings& settings);

private:
    void start(const Packing<long double>& initial, const QString& title);
    void publish(const FramePtr& frame, bool appendToHistory);
    template <class F>
    void guarded(const char* what, F&& f);

    std::unique_ptr<Session> session_;
    SessionSettings settings_;
    Precision precision_ = Precision::LongDouble;
    std::atomic<bool> pause_{false};
    std::atomic<bool> running_{false};
    std::atomic<bool> framePending_{false};
    mutable QMutex mutex_;
    FramePtr latest_;
    std::vector<FramePtr> history_;
};

} // namespace jamscope

Q_DECLARE_METATYPE(jamscope::SessionSettings)
Q_DECLARE_METATYPE(jamscope::GenerateRequest)
Q_DECLARE_METATYPE(jamscope::Precision)
