#include "EngineWorker.hpp"
#include "Error.hpp"
#include "io/FileFormat.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include "packing/Interaction.hpp"
#include "protocols/Preset.hpp"
#include <QMutexLocker>
#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <utility>

namespace jamscope {

void ControlChoices::applyTo(SessionSettings& s) const {
    s.spec.protocol = protocol;
    s.spec.ensemble = protocol == Protocol::Compression ? Ensemble::FixedPhi : ensemble;
    s.spec.targetPressure = s.spec.ensemble == Ensemble::FixedPressure ? targetPressure : 0.0;
    s.spec.minimizer.tolerance = paperTolerance(s.spec.ensemble);
    s.step = step;
    s.adaptive = adaptive;
    s.stopAt = stopAt;
    s.content.motion = motion;
    s.content.diskPressure = diskPressure;
    s.precision = precision;
}

EngineWorker::EngineWorker(QObject* parent) : QObject(parent) {
    qRegisterMetaType<SessionSettings>();
    qRegisterMetaType<GenerateRequest>();
    qRegisterMetaType<ControlChoices>();
    qRegisterMetaType<ErrorKind>();
}

EngineWorker::~EngineWorker() = default;

FramePtr EngineWorker::takeLatestFrame() {
    QMutexLocker lock(&mutex_);
    framePending_.store(false);
    return latest_;
}

long EngineWorker::takeHistoryCut() {
    QMutexLocker lock(&mutex_);
    return std::exchange(historyCut_, -1L);
}

FramePtr EngineWorker::frameAt(long index) {
    try {
        return history_.at(index);
    } catch (const IoError& e) {
        if (!readReported_.exchange(true))
            emit errorOccurred(
                QStringLiteral("The session history: %1").arg(QString::fromStdString(e.what())),
                ErrorKind::System);
        return {};
    }
}

long EngineWorker::frameCount() const {
    return history_.size();
}

void EngineWorker::setHistorySpillFolder(const QString& folder) {
    history_.setSpillFolder(folder.toStdString());
}

void EngineWorker::record(const FramePtr& frame) {
    // After a step back the history is cut at the current frame before growing again.
    if (frame->index < history_.size()) {
        history_.truncate(frame->index);
        QMutexLocker lock(&mutex_);
        historyCut_ = historyCut_ < 0 ? frame->index : std::min(historyCut_, frame->index);
    }
    history_.append(frame);
    if (!spillReported_.load()) {
        const std::string why = history_.spillError();
        if (!why.empty()) {
            spillReported_.store(true);
            emit errorOccurred(QStringLiteral("The session history could not be spilled to disk: "
                                              "%1; it stays in memory")
                                   .arg(QString::fromStdString(why)),
                               ErrorKind::System);
        }
    }
}

void EngineWorker::publish(const FramePtr& frame, bool appendToHistory) {
    // The history first: the GUI reads every frame up to the latest one from it.
    if (appendToHistory)
        record(frame);
    {
        QMutexLocker lock(&mutex_);
        latest_ = frame;
    }
    if (!framePending_.exchange(true))
        emit frameReady();
}

void EngineWorker::clearHistory() {
    history_.clear();
    spillReported_.store(false);
    readReported_.store(false);
    QMutexLocker lock(&mutex_);
    historyCut_ = -1;
}

template <class F>
void EngineWorker::guarded(const char* what, F&& f) {
    // Nothing the user does may crash the engine: bad input and failed runs become messages, and
    // the last good state stays.
    try {
        f();
    } catch (const Cancelled&) {
        emit message(QStringLiteral("%1 cancelled").arg(what));
    } catch (const BadInput& e) {
        emit errorOccurred(QStringLiteral("%1: %2").arg(what, QString::fromStdString(e.what())),
                           ErrorKind::BadInput);
    } catch (const std::exception& e) {
        emit errorOccurred(QStringLiteral("%1: %2").arg(what, QString::fromStdString(e.what())),
                           ErrorKind::System);
    }
}

void EngineWorker::start(const Packing<long double>& initial, const QString& title) {
    std::unique_ptr<Session> next = Session::create(initial, settings_);
    session_ = std::move(next);
    clearHistory();
    emit sessionStarted(title);
    publish(session_->current(), true);
}

void EngineWorker::startWith(const Packing<long double>& initial, const SessionSettings& settings,
                             const QString& title) {
    const SessionSettings previous = settings_;
    settings_ = settings;
    try {
        start(initial, title);
    } catch (...) {
        settings_ = previous;
        throw;
    }
    emit settingsChanged(settings_);
}

void EngineWorker::startAsItIs(const Packing<long double>& p, const QString& title) {
    // A packing brought in from outside (a file, the generator) is shown as it is: at fixed phi,
    // where the minimization keeps its box and, if it is in force balance, its disks. Only a
    // packing out of balance moves, and the note says so. Any other ensemble is the user's choice.
    SessionSettings s = settings_;
    s.spec.ensemble = Ensemble::FixedPhi;
    s.spec.targetPressure = 0;
    s.spec.minimizer.tolerance = paperTolerance(Ensemble::FixedPhi);
    s.stopAt = std::numeric_limits<double>::quiet_NaN();
    s.direction = 1;
    p.validate();
    Interaction<long double> interaction;
    Vector<long double> f;
    interaction.forces(p, f);
    const double balance = static_cast<double>(forceBalance(f));
    startWith(p, s, title);
    QString note;
    if (balance > s.spec.minimizer.tolerance)
        note = QStringLiteral("It was not in force balance (sum |f_i| = %1, above %2): it was "
                              "minimized at fixed phi, to %3.")
                   .arg(balance, 0, 'g', 3)
                   .arg(s.spec.minimizer.tolerance, 0, 'g', 3)
                   .arg(session_->current()->gradient, 0, 'g', 3);
    emit packingOpened(title, note);
}

void EngineWorker::loadPacking(const QString& path) {
    guarded("Open", [&] {
        const std::string file = path.toStdString();
        if (fileFormatOf(file) == FileFormat::H5md && isTrajectoryFile(file))
            resume(path);
        else
            startAsItIs(readPacking<long double>(file), path);
    });
}

void EngineWorker::resume(const QString& path) {
    SessionSettings s = settings_;
    s.stopAt = std::numeric_limits<double>::quiet_NaN();
    // The file is read and checked before the first frame comes: until then the session before
    // it stays, with its history.
    long frames = 0;
    int changes = 0;
    std::unique_ptr<Session> next = Session::resume(path.toStdString(), s, [&](const FramePtr& f) {
        if (frames++ == 0) {
            clearHistory();
            emit sessionStarted(path);
        }
        changes += static_cast<int>(f->events.size());
        record(f);
    });
    session_ = std::move(next);
    settings_ = session_->settings();
    publish(session_->current(), false);
    emit settingsChanged(settings_);
    emit trajectoryOpened(path, frames, changes);
}

void EngineWorker::loadPreset(const QString& name) {
    guarded("Preset", [&] {
        const Preset preset = jamscope::loadPreset(name.toStdString());
        const SessionSettings previous = settings_;
        settings_ = presetSettings(preset, settings_);
        try {
            start(readPacking<long double>(preset.packingPath),
                  QString::fromStdString(preset.title));
        } catch (...) {
            settings_ = previous; // the last good session stays, and so do its settings
            throw;
        }
        // Towards the preset's end strain.
        settings_.direction = preset.to >= session_->strain() ? 1 : -1;
        session_->configure(settings_);
        emit presetLoaded(name, settings_);
        emit settingsChanged(settings_);
    });
}

void EngineWorker::generate(const GenerateRequest& request) {
    running_.store(true);
    pause_.store(false);
    emit busyChanged(true);
    guarded("New packing", [&] {
        Packing<long double> p;
        if (request.crystal) {
            p = hexagonalCrystal<long double>(request.lattice);
        } else {
            JammingSpec spec = request.jamming;
            spec.minimizer.cancel = &pause_;
            p = generateJammed<long double>(spec, [this](const JammingProgress& g) {
                    emit generationProgress(g.phi, g.pressure);
                }).packing;
        }
        startAsItIs(p, request.crystal ? QStringLiteral("Hexagonal crystal")
                                       : QStringLiteral("Disordered packing"));
    });
    running_.store(false);
    emit busyChanged(false);
}

void EngineWorker::configure(const SessionSettings& settings) {
    SessionSettings s = settings;
    s.content = settings_.content;
    apply(s);
}

void EngineWorker::choose(const ControlChoices& choices) {
    SessionSettings s = settings_;
    choices.applyTo(s);
    apply(s);
}

void EngineWorker::apply(const SessionSettings& settings) {
    guarded("Settings", [&] {
        const SessionSettings previous = settings_;
        settings_ = settings;
        try {
            if (session_ && settings_.precision != previous.precision) {
                start(session_->state(),
                      QStringLiteral("Precision: %1")
                          .arg(QString::fromStdString(toString(settings_.precision))));
            } else if (session_) {
                // A new frame (a new state, or the current one built again with what the scene
                // shows now) replaces the history's at its index.
                const FramePtr before = session_->current();
                const FramePtr f = session_->configure(settings_);
                publish(f, f != before);
            }
        } catch (...) {
            settings_ = previous;
            emit settingsChanged(settings_);
            throw;
        }
        emit settingsChanged(settings_);
    });
}

void EngineWorker::step() {
    if (!session_)
        return;
    guarded("Step", [&] {
        pause_.store(false);
        const double target = session_->strain() + settings_.direction * settings_.step;
        const std::string why =
            session_->advance(target, &pause_, [this](const FramePtr& f) { publish(f, true); });
        if (!why.empty() && why != "cancelled")
            emit errorOccurred(QStringLiteral("Step stopped: %1").arg(QString::fromStdString(why)),
                               ErrorKind::NotConverged);
    });
}

void EngineWorker::pace(std::chrono::steady_clock::time_point& last) const {
    using Clock = std::chrono::steady_clock;
    const double rate = speedLimit_.load();
    if (rate > 0) {
        const Clock::time_point due = last + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(1 / rate));
        // In short sleeps, so that Pause (or a faster setting) is seen at once.
        while (!pause_.load() && Clock::now() < due && speedLimit_.load() == rate)
            std::this_thread::sleep_for(
                std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(10)));
    }
    last = Clock::now();
}

void EngineWorker::run(double target) {
    if (!session_)
        return;
    running_.store(true);
    pause_.store(false);
    emit busyChanged(true);
    guarded("Run", [&] {
        const double q = session_->strain();
        const double stop = settings_.stopAt;
        const bool toStop =
            !std::isfinite(target) && std::isfinite(stop) &&
            settings_.direction * (stop - q) > 1e-12 * std::max(1.0, std::abs(stop));
        const double end = std::isfinite(target) ? target
                           : toStop              ? stop
                                                 : q + settings_.direction * 1e6;
        auto last = std::chrono::steady_clock::now();
        const std::string why = session_->advance(end, &pause_, [&](const FramePtr& f) {
            publish(f, true);
            pace(last);
        });
        if (why == "cancelled")
            emit message(QStringLiteral("Paused"));
        else if (!why.empty())
            emit errorOccurred(QStringLiteral("Run stopped: %1").arg(QString::fromStdString(why)),
                               ErrorKind::NotConverged);
        else if (toStop)
            emit reachedStop(session_->strain());
    });
    running_.store(false);
    emit busyChanged(false);
}

void EngineWorker::stepBack() {
    if (!session_)
        return;
    if (session_->back())
        publish(session_->current(), true);
    else
        emit message(QStringLiteral("At the first state"));
}

void EngineWorker::reverse() {
    settings_.direction = -settings_.direction;
    if (session_)
        session_->configure(settings_);
    emit settingsChanged(settings_);
    emit message(settings_.direction > 0 ? QStringLiteral("Straining forward")
                                         : QStringLiteral("Straining backward"));
}

void EngineWorker::reset() {
    if (!session_)
        return;
    session_->reset();
    clearHistory();
    emit sessionStarted(QStringLiteral("Reset"));
    publish(session_->current(), true);
}

void EngineWorker::savePacking(const QString& path) {
    if (!session_)
        return;
    guarded("Save", [&] {
        writePacking(path.toStdString(), session_->state());
        emit message(QStringLiteral("Saved %1").arg(path));
    });
}

} // namespace jamscope

namespace jamscope {

void EngineWorker::saveSession(const QString& path) {
    if (!session_)
        return;
    guarded("Save session", [&] {
        session_->saveTrajectory(path.toStdString());
        emit message(QStringLiteral("Saved the session to %1").arg(path));
    });
}

void EngineWorker::startSession(const Packing<long double>& packing,
                                const SessionSettings& settings, const QString& title) {
    guarded("Open the state", [&] {
        SessionSettings s = settings;
        s.content = settings_.content;
        startWith(packing, s, title);
    });
}

void EngineWorker::withState(const std::function<void(const Packing<long double>&)>& f) {
    if (session_)
        f(session_->state());
}

} // namespace jamscope
