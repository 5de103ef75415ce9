#pragma once
// A movie of a run: for each frame of the plan (MoviePlan.hpp: every state once, each state
// reached by a contact change held longer) the packing's scene drawn by the raster drawer
// (ScenePainter.hpp) at the movie's size, with the overlay (strain, step, last change) and
// optionally the plots beside it, fed to the encoder (MovieEncoder.hpp). A state reached by a
// change is drawn with the contacts it added and removed marked and the state before it dashed.
//
// Runs in any thread (QImage and QPainter only; no widget), with progress and cancellation.
#include "MovieEncoder.hpp"
#include "MovieFormat.hpp"
#include "MovieOverlay.hpp"
#include "MoviePlan.hpp"
#include "PackingScene.hpp"
#include "PlotsPainter.hpp"
#include "session/RunFrames.hpp"
#include <QImage>
#include <QSize>
#include <atomic>
#include <functional>
#include <string>

namespace jamscope::render {

struct MovieSettings {
    MovieFormat format = MovieFormat::Mp4;
    QSize size{1280, 720};
    double fps = 30;
    double holdSeconds = 0;      ///< extra time on each state reached by a contact change
    scene::SceneOptions options; ///< what is drawn (as in the view)
    bool overlay = true;         ///< the strain, the step and the last change
    bool plots = false;          ///< the plots beside the packing
};

/// The frames of a run in order, wherever they come from (a file, the app's history).
class MovieSource {
public:
    virtual ~MovieSource() = default;
    virtual long size() const = 0;
    /// Frame k (0 <= k < size()); with the motion field if asked.
    virtual FramePtr frame(long k, bool withMotion) = 0;
    /// The frames reached by a step in which the contacts changed.
    virtual std::vector<long> changeFrames() = 0;
    /// The observables of every frame (for the plots).
    virtual std::vector<FrameObservables> observables() = 0;
};

/// A saved run (RunFrames.hpp) as a movie source.
class RunFramesSource final : public MovieSource {
public:
    explicit RunFramesSource(const RunFrames& run) : run_(run) {}
    long size() const override { return run_.size(); }
    FramePtr frame(long k, bool withMotion) override { return run_.frame(k, withMotion); }
    std::vector<long> changeFrames() override { return run_.changeFrames(); }
    std::vector<FrameObservables> observables() override { return run_.observables(); }

private:
    const RunFrames& run_;
};

/// Frames given by a function (the app's frame history): the changes are the frames that carry
/// events.
class FrameListSource final : public MovieSource {
public:
    FrameListSource(long count, std::function<FramePtr(long)> frameAt)
        : count_(count), frameAt_(std::move(frameAt)) {}
    long size() const override { return count_; }
    FramePtr frame(long k, bool withMotion) override;
    std::vector<long> changeFrames() override;
    std::vector<FrameObservables> observables() override;

private:
    long count_;
    std::function<FramePtr(long)> frameAt_;
};

/// One frame of a movie of this size: the scene, the overlay lines and, if plots is given, the
/// plots (up to frame `current`) in the right two fifths.
QImage movieFrame(QSize size, const scene::SceneInput& input, const QStringList& overlay,
                  const PlotsInput* plots, long current);

struct MovieReport {
    long frames = 0;  ///< written
    long changes = 0; ///< states reached by a contact change
    long holdFrames = 0;
};

/// Writes the movie of source into path (a file, or a folder for a PNG sequence; the caller
/// stages it and puts it in place, io/AtomicFile.hpp). progress(done, total) after each frame.
/// Throws Cancelled when *cancel is set, FfmpegMissing, BadInput, IoError.
MovieReport writeMovie(MovieSource& source, const MovieSettings& settings, const std::string& path,
                       const std::function<void(long done, long total)>& progress = {},
                       const std::atomic<bool>* cancel = nullptr);

} // namespace jamscope::render
