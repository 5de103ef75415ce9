#pragma once
// The GUI thread's handle on the engine thread: it starts a QThread running an EngineWorker,
// forwards commands as queued calls (so they run in order, in the engine thread), and shuts the
// thread down cleanly when destroyed, even mid-run (pause first, then quit and wait).
#include "EngineWorker.hpp"
#include <QThread>
#include <limits>

namespace jamscope {

class Engine : public QObject {
    Q_OBJECT
public:
    explicit Engine(QObject* parent = nullptr);
    ~Engine() override;

    EngineWorker* worker() const { return worker_; }

    void loadPacking(const QString& path);
    void loadPreset(const QString& name);
    void generate(const GenerateRequest& request);
    void configure(const SessionSettings& settings);
    void choose(const ControlChoices& choices);
    void step();
    void run(double target = std::numeric_limits<double>::infinity());
    void pause() { worker_->pause(); }
    void stepBack();
    void reverse();
    void reset();
    void savePacking(const QString& path);
    void saveSession(const QString& path);
    void startSession(const Packing<long double>& packing, const SessionSettings& settings,
                      const QString& title);
    /// Calls f with the current state in the engine thread, after the commands before it.
    void withState(const std::function<void(const Packing<long double>&)>& f);

private:
    QThread thread_;
    EngineWorker* worker_; // owned by the thread: deleted on its finished() signal
};

} // namespace jamscope
