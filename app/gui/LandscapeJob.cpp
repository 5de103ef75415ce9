#include "LandscapeJob.hpp"
#include "Error.hpp"
#include <QMutexLocker>
#include <QtConcurrent/QtConcurrentRun>

namespace jamscope {

LandscapeJob::LandscapeJob(QObject* parent) : QObject(parent) {
    qRegisterMetaType<ErrorKind>();
    pool_.setMaxThreadCount(1);
}

LandscapeJob::~LandscapeJob() {
    cancel_.store(true);
    running_.waitForFinished();
    pool_.waitForDone();
}

LandscapeSnapshot LandscapeJob::takeSnapshot() {
    QMutexLocker lock(&mutex_);
    pending_.store(false);
    shown_ = latest_;
    return shown_;
}

void LandscapeJob::publish(const LandscapeSnapshot& snapshot) {
    // The scene is built here, in the job's thread: the GUI only draws it.
    LandscapeSnapshot s = snapshot;
    s.scene = buildLandscapeScene(s.map, spacing_.load());
    {
        QMutexLocker lock(&mutex_);
        latest_ = std::move(s);
    }
    if (!pending_.exchange(true))
        emit snapshotReady();
}

bool LandscapeJob::launch(const QString& what, const QString& phaseText, Work work) {
    if (busy_)
        return false;
    busy_ = true;
    cancel_.store(false);
    emit busyChanged(true);
    emit phase(phaseText);
    running_ = QtConcurrent::run(&pool_, [this, what, work] {
        std::shared_ptr<LandscapeDocument> document;
        QString error;
        ErrorKind kind = ErrorKind::System;
        try {
            work(cancel_, document);
        } catch (const Cancelled&) {
            // Cancelled before there was anything new to show: the landscape before stays.
        } catch (const BadInput& e) {
            error = QString::fromStdString(e.what());
            kind = ErrorKind::BadInput;
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QStringList stopped;
        if (document)
            for (const std::string& s : document->stopReasons())
                stopped << QString::fromStdString(s);
        QMetaObject::invokeMethod(
            this,
            [this, what, document, error, kind, stopped] {
                if (document)
                    document_ = document;
                complete_ = document_ && document_->complete();
                busy_ = false;
                emit busyChanged(false);
                if (!error.isEmpty())
                    emit failed(error, kind);
                emit finished(what, complete_, stopped);
            },
            Qt::QueuedConnection);
    });
    return true;
}

void LandscapeJob::computeAll(LandscapeDocument& d, int threads, std::atomic<bool>& cancel) {
    try {
        d.compute(
            threads, &cancel, [this](const LandscapeSnapshot& s) { publish(s); },
            snapshotInterval_.load());
    } catch (...) {
        publish(d.snapshot()); // what was finished stays
        throw;
    }
    publish(d.snapshot());
}

bool LandscapeJob::open(const QString& path) {
    return launch("open", tr("Reading %1...").arg(path),
                  [this, path](std::atomic<bool>&, std::shared_ptr<LandscapeDocument>& d) {
                      d = LandscapeDocument::read(path.toStdString());
                      publish(d->snapshot());
                  });
}

bool LandscapeJob::compute(const LandscapeSpec& spec, const Packing<long double>& source,
                           Precision precision, int threads) {
    const QString q = spec.strain == Protocol::Polydispersity ? "η" : "γ";
    const QString text =
        tr("Bringing the packing to φ = %1 and straining it from %2 = %3 to %4 (the columns' "
           "starts)...")
            .arg(spec.below)
            .arg(q)
            .arg(spec.strainAxis.start)
            .arg(spec.strainAxis.last());
    return launch(
        "compute", text, [=](std::atomic<bool>& cancel, std::shared_ptr<LandscapeDocument>& d) {
            d = LandscapeDocument::prepare(spec, source, precision, &cancel);
            publish(d->snapshot());
            QMetaObject::invokeMethod(
                this, [this] { emit phase(tr("Computing the columns...")); }, Qt::QueuedConnection);
            computeAll(*d, threads, cancel);
        });
}

bool LandscapeJob::resume(int threads) {
    if (!document_)
        return false;
    return launch("compute", tr("Computing the columns..."),
                  [this, doc = document_, threads](std::atomic<bool>& cancel,
                                                   std::shared_ptr<LandscapeDocument>& d) {
                      d = doc;
                      computeAll(*d, threads, cancel);
                  });
}

bool LandscapeJob::save(const QString& path) {
    if (!document_)
        return false;
    return launch(
        "save", tr("Writing %1...").arg(path),
        [doc = document_, path](std::atomic<bool>&, std::shared_ptr<LandscapeDocument>& d) {
            d = doc;
            d->write(path.toStdString());
        });
}

} // namespace jamscope
