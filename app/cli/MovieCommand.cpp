#include "Arguments.hpp"
#include "Commands.hpp"
#include "FileExtension.hpp"
#include "MediaFormats.hpp"
#include "MovieWriter.hpp"
#include "OutputFiles.hpp"
#include "PictureOptions.hpp"
#include "Progress.hpp"
#include "session/RunFrames.hpp"
#include <filesystem>
#include <iostream>
#include <optional>

namespace jamscope::cli {

namespace {

const char* help =
    R"(Usage: jamscope-cli movie TRAJ.h5 -o OUT.mp4|OUT.gif|FOLDER [--fps F] [--size WxH]
                          [--hold-events S] [--plots] [--no-overlay]
                          [--color uniform|size|pressure|contacts] [--contacts] [--arrows]
                          [--images]

A movie of the trajectory in TRAJ.h5 (from 'strain -o' or the app's Save session), one frame per
state, drawn as 'render' draws one: MP4 (H.264) or an animated GIF through the ffmpeg binary, or
a PNG sequence (frame-00000.png, ...) in FOLDER, a new folder (this needs no ffmpeg). Each state
reached by a contact change shows the contacts added and removed and the state before it
dashed; --hold-events S holds it S seconds longer, so that a class can see the change. The
overlay at the top left says the strain, the step and the last change.

--fps F           frames a second (default 30, in [0.1, 120])
--size WxH        the frame size in pixels (default 1280x720; even sides for MP4)
--hold-events S   extra seconds on each state reached by a contact change (default 0, up to 60)
--plots           the energy, stress, modulus and z - z_iso beside the packing
--no-overlay      no text over the frames
)";

std::string percent(long done, long total) {
    return std::to_string(total > 0 ? 100 * done / total : 100) + "%";
}

} // namespace

int movieCommand(const std::vector<std::string>& args) {
    std::vector<std::string> flags = pictureFlags;
    flags.insert(flags.end(), {"plots", "no-overlay", "help", "h"});
    Arguments a("movie", args, flags);
    if (a.flag("help") || a.flag("h")) {
        std::cout << help << pictureOptionsHelp;
        return Ok;
    }
    const auto out = a.text("o");
    render::MovieSettings settings;
    settings.fps = a.real("fps", Range::closed(0.1, 120)).value_or(30);
    settings.size = sizeOption(a, "size", QSize(1280, 720), 7680);
    settings.holdSeconds = a.real("hold-events", Range::closed(0, 60)).value_or(0);
    settings.plots = a.flag("plots");
    settings.overlay = !a.flag("no-overlay");
    settings.options = sceneOptions(a);
    a.finish();
    if (a.positional().size() != 1 || !out)
        throw UsageError("movie: give one trajectory TRAJ.h5 and -o OUT.mp4|OUT.gif|FOLDER (see "
                         "--help)");
    const std::string in = a.positional()[0];
    const std::optional<MovieFormat> format = movieFormatOf(*out);
    settings.format = format.value_or(MovieFormat::PngSequence);
    if (!format && !extensionOf(*out).empty())
        checkMediaExtension("movie: -o", *out, true); // throws: neither a movie nor a folder
    if (settings.format == MovieFormat::Mp4 &&
        (settings.size.width() % 2 || settings.size.height() % 2))
        throw UsageError("movie: --size of an MP4 needs an even width and height (H.264), got " +
                         std::to_string(settings.size.width()) + "x" +
                         std::to_string(settings.size.height()));
    // Every output is checked before the work: a movie file as render's pictures are, a PNG
    // sequence a new folder.
    OutputFiles outputs("movie");
    OutputBatch folder;
    outputs.input("the input TRAJ", in);
    if (format) {
        outputs.add("-o", *out, OutputFiles::Kind::Movie);
    } else {
        std::error_code ec;
        if (std::filesystem::exists(*out, ec))
            throw UsageError("movie: -o '" + *out +
                             "' exists; a PNG sequence is written into a new folder");
        folder.stageFolder(*out);
    }
    if (settings.format != MovieFormat::PngSequence && findFfmpeg().isEmpty())
        throw FfmpegMissing();

    const auto run = RunFrames::open(in);
    Interrupt::install();
    const PaintingContext context;
    render::RunFramesSource source(*run);
    Progress progress;
    long tenth = -1;
    const auto report = [&](long done, long total) {
        const long now = total > 0 ? 10 * done / total : 10;
        progress.status("movie: frame " + std::to_string(done) + " of " + std::to_string(total) +
                            " (" + percent(done, total) + ")",
                        now != tenth);
        tenth = now;
    };
    render::MovieReport written;
    const auto write = [&](const std::string& file) {
        try {
            written = render::writeMovie(source, settings, file, report, Interrupt::flag());
        } catch (const IoError&) {
            if (Interrupt::flag()->load())
                throw Cancelled("interrupted");
            throw;
        }
    };
    if (format)
        outputs.write(*out, write);
    else
        folder.write(*out, write);
    progress.finish();
    if (format)
        outputs.commit();
    else
        folder.commit();
    std::cout << "movie: wrote " << *out << " (" << movieFormatName(settings.format) << ", "
              << settings.size.width() << "x" << settings.size.height() << " at "
              << numberText(settings.fps) << " fps): " << written.frames << " frames, "
              << run->size() << " states, " << written.changes << " contact changes"
              << (written.holdFrames > 0
                      ? " held " + std::to_string(written.holdFrames) + " frames each"
                      : std::string())
              << '\n';
    return Ok;
}

} // namespace jamscope::cli
