#include "MovieWriter.hpp"
#include "ImageExport.hpp"
#include "ScenePainter.hpp"
#include "SceneView.hpp"
#include <QPainter>
#include <optional>

namespace jamscope::render {

FramePtr FrameListSource::frame(long k, bool) {
    // The history's frames carry the motion field when the session computed it.
    const FramePtr f = frameAt_(k);
    if (!f)
        throw IoError("frame " + std::to_string(k) + " of the session cannot be read");
    return f;
}

std::vector<long> FrameListSource::changeFrames() {
    std::vector<long> out;
    for (long k = 1; k < count_; ++k)
        if (!frame(k, false)->events.empty())
            out.push_back(k);
    return out;
}

std::vector<FrameObservables> FrameListSource::observables() {
    std::vector<FrameObservables> out;
    for (long k = 0; k < count_; ++k)
        out.push_back(observablesOf(*frame(k, false)));
    return out;
}

QImage movieFrame(QSize size, const scene::SceneInput& input, const QStringList& overlay,
                  const PlotsInput* plots, long current) {
    ImageRequest request;
    request.size = size;
    return renderImage(request, [&](QPainter& p, QSizeF area) {
        const QSizeF packingArea(plots ? 0.6 * area.width() : area.width(), area.height());
        const scene::PackingScene s = scene::buildScene(input);
        const double aspect = packingArea.width() / packingArea.height();
        paintScene(p, s, scene::fitView(s, aspect), packingArea);
        if (plots) {
            const QRectF right(packingArea.width(), 0, area.width() - packingArea.width(),
                               area.height());
            p.fillRect(right, Qt::white);
            paintPlots(p, *plots, current,
                       right.adjusted(0.02 * right.width(), 0.02 * right.height(),
                                      -0.02 * right.width(), 0),
                       textPixels(packingArea) * 0.85);
        }
        paintOverlay(p, overlay, packingArea);
    });
}

namespace {

void checkCancel(const std::atomic<bool>* cancel) {
    if (cancel && cancel->load())
        throw Cancelled("movie cancelled");
}

} // namespace

MovieReport writeMovie(MovieSource& source, const MovieSettings& settings, const std::string& path,
                       const std::function<void(long, long)>& progress,
                       const std::atomic<bool>* cancel) {
    checkFps(settings.fps);
    if (!(settings.holdSeconds >= 0 && settings.holdSeconds <= 60))
        throw BadInput("the hold around an event must be in [0, 60] seconds, got " +
                       std::to_string(settings.holdSeconds));
    const long states = source.size();
    if (states < 1)
        throw BadInput("the run has no frames");
    const std::vector<long> changes = source.changeFrames();
    const MoviePlan plan = planMovie(states, changes, settings.holdSeconds, settings.fps);
    std::optional<PlotsInput> plots;
    if (settings.plots) {
        plots.emplace();
        plots->points = source.observables();
        plots->changes = changes;
    }
    auto encoder = MovieEncoder::create(settings.format, path, settings.size, settings.fps);
    const long total = static_cast<long>(plan.frames.size());
    FramePtr frame, previous;
    long shown = -1;
    std::optional<LastChange> last;
    QImage image;
    for (long n = 0; n < total; ++n) {
        checkCancel(cancel);
        const MovieFrame& m = plan.frames[n];
        if (m.state != shown) {
            previous = frame;
            frame = source.frame(m.state, settings.options.motion);
            if (plots && n == 0) {
                plots->protocol = frame->protocol;
                plots->ensemble = frame->ensemble;
                plots->strainName = frame->strainName;
            }
            scene::SceneInput in;
            in.frame = frame;
            in.options = settings.options;
            if (m.change && previous) {
                in.previous = previous;
                in.overlay = previous; // the state before the change, dashed
                const scene::ContactDifference d = scene::contactDifference(*previous, *frame);
                if (frame->events.empty())
                    in.changed = d;
                last = LastChange{
                    m.state, static_cast<int>(d.added.size()), static_cast<int>(d.removed.size()),
                    frame->events.empty() ? std::nullopt
                                          : std::optional<ContactChange>(frame->events.back())};
            }
            const QStringList lines =
                settings.overlay ? overlayLines(*frame, m.state, states - 1, last) : QStringList();
            image = movieFrame(settings.size, in, lines, plots ? &*plots : nullptr, m.state);
            shown = m.state;
        }
        encoder->addFrame(image);
        if (progress)
            progress(n + 1, total);
    }
    checkCancel(cancel);
    encoder->finish();
    return {encoder->frames(), static_cast<long>(changes.size()), plan.holdFrames};
}

} // namespace jamscope::render
