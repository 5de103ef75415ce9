#include "MovieJob.hpp"
#include "Error.hpp"
#include "MovieFormat.hpp"
#include "io/AtomicFile.hpp"
#include "session/RunFrames.hpp"
#include <filesystem>

namespace jamscope {

namespace {

/// A saved run and the movie source reading it.
class SavedRunSource final : public render::MovieSource {
public:
    explicit SavedRunSource(std::unique_ptr<RunFrames> run)
        : run_(std::move(run)), source_(*run_) {}
    long size() const override { return source_.size(); }
    FramePtr frame(long k, bool withMotion) override { return source_.frame(k, withMotion); }
    std::vector<long> changeFrames() override { return source_.changeFrames(); }
    std::vector<FrameObservables> observables() override { return source_.observables(); }

private:
    std::unique_ptr<RunFrames> run_;
    render::RunFramesSource source_;
};

/// The format of path: its extension's, a PNG sequence without one; BadInput for another.
MovieFormat formatOf(const std::string& path) {
    if (const std::optional<MovieFormat> f = movieFormatOf(path))
        return *f;
    if (!std::filesystem::path(path).extension().empty())
        throw BadInput("'" + path +
                       "': a movie is written as .mp4 (H.264) or .gif, or as a PNG sequence into "
                       "a new folder named without an extension");
    return MovieFormat::PngSequence;
}

} // namespace

MovieJob::SourceMaker MovieJob::savedRun(const QString& path) {
    return [file = path.toStdString()]() -> std::unique_ptr<render::MovieSource> {
        return std::make_unique<SavedRunSource>(RunFrames::open(file));
    };
}

MovieJob::MovieJob(SourceMaker source, render::MovieSettings settings, QString path,
                   QObject* parent)
    : QObject(parent), source_(std::move(source)), settings_(settings), path_(std::move(path)) {}

MovieJob::~MovieJob() {
    cancel();
    if (thread_)
        thread_->wait();
}

bool MovieJob::isRunning() const {
    return thread_ && thread_->isRunning();
}

void MovieJob::start() {
    if (thread_)
        return;
    thread_.reset(QThread::create([this] { run(); }));
    thread_->start();
}

void MovieJob::run() {
    const std::string path = path_.toStdString();
    long frames = 0;
    QString error;
    try {
        settings_.format = formatOf(path);
        std::error_code ec;
        OutputBatch batch;
        if (settings_.format == MovieFormat::PngSequence) {
            if (std::filesystem::exists(path, ec))
                throw BadInput("'" + path +
                               "' exists; a PNG sequence is written into a new folder");
            batch.stageFolder(path);
        } else {
            batch.stage(path);
        }
        const std::unique_ptr<render::MovieSource> source = source_();
        batch.write(path, [&](const std::string& file) {
            frames = render::writeMovie(
                         *source, settings_, file,
                         [this](long done, long total) { emit progress(done, total); }, &cancel_)
                         .frames;
        });
        batch.commit();
    } catch (const Cancelled&) {
        error = QStringLiteral("cancelled");
    } catch (const std::exception& e) {
        // A write cut short by Cancel reports the broken pipe, not the cause.
        error = cancel_.load() ? QStringLiteral("cancelled") : QString::fromStdString(e.what());
    }
    emit finished(error, frames);
}

} // namespace jamscope
