#include "Engine.hpp"
#include <limits>

namespace jamscope {

Engine::Engine(QObject* parent) : QObject(parent), worker_(new EngineWorker) {
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    thread_.setObjectName(QStringLiteral("jamscope-engine"));
    thread_.start();
}

Engine::~Engine() {
    worker_->pause();
    thread_.quit();
    thread_.wait();
}

// Each command is queued to the worker's thread: commands run in the order given, one at a time.
void Engine::loadPacking(const QString& path) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, path] { w->loadPacking(path); }, Qt::QueuedConnection);
}
void Engine::loadPreset(const QString& name) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, name] { w->loadPreset(name); }, Qt::QueuedConnection);
}
void Engine::generate(const GenerateRequest& request) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, request] { w->generate(request); }, Qt::QueuedConnection);
}
void Engine::configure(const SessionSettings& settings) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, settings] { w->configure(settings); }, Qt::QueuedConnection);
}
void Engine::choose(const ControlChoices& choices) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, choices] { w->choose(choices); }, Qt::QueuedConnection);
}
void Engine::step() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->step(); }, Qt::QueuedConnection);
}
void Engine::run(double target) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, target] { w->run(target); }, Qt::QueuedConnection);
}
void Engine::stepBack() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->stepBack(); }, Qt::QueuedConnection);
}
void Engine::reverse() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->reverse(); }, Qt::QueuedConnection);
}
void Engine::reset() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->reset(); }, Qt::QueuedConnection);
}
void Engine::savePacking(const QString& path) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, path] { w->savePacking(path); }, Qt::QueuedConnection);
}

void Engine::saveSession(const QString& path) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, path] { w->saveSession(path); }, Qt::QueuedConnection);
}

void Engine::startSession(const Packing<long double>& packing, const SessionSettings& settings,
                          const QString& title) {
    QMetaObject::invokeMethod(
        worker_,
        [w = worker_, packing, settings, title] { w->startSession(packing, settings, title); },
        Qt::QueuedConnection);
}

void Engine::withState(const std::function<void(const Packing<long double>&)>& f) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, f] { w->withState(f); }, Qt::QueuedConnection);
}

} // namespace jamscope
