#pragma once
// One small encoder fed one image per frame (as OVITO's movie writers are): MP4 (H.264) and
// animated GIF by piping raw RGBA frames to the ffmpeg binary through QProcess, as matplotlib's
// FFMpegWriter does (ffmpeg -f rawvideo -pix_fmt rgba -s WxH -framerate F -i pipe:0 ...), with its
// exit status and error output checked; or a PNG sequence, numbered frames in a folder, which
// needs no ffmpeg. The GIF takes its palette from the whole movie (ffmpeg's palettegen, then
// paletteuse).
//
// The encoder writes where it is told (the caller stages the file and puts it in place once it is
// complete, io/AtomicFile.hpp). Usable from any thread (no event loop: QProcess's blocking
// calls).
#include "Error.hpp"
#include "MovieFormat.hpp"
#include <QImage>
#include <QSize>
#include <QString>
#include <memory>
#include <string>

namespace jamscope {

/// ffmpeg is not on PATH: MP4 and GIF cannot be written (a PNG sequence can).
class FfmpegMissing : public IoError {
public:
    FfmpegMissing();
};

/// The ffmpeg binary on PATH, or empty.
QString findFfmpeg();

class MovieEncoder {
public:
    /// An encoder of a movie of frames of `size` pixels at `fps` frames a second into path (a
    /// file; for a PNG sequence a folder that it creates, which must not exist). FfmpegMissing,
    /// BadInput for a size the format cannot take (H.264 needs an even width and height), IoError
    /// if ffmpeg does not start.
    static std::unique_ptr<MovieEncoder> create(MovieFormat format, const std::string& path,
                                                QSize size, double fps);
    virtual ~MovieEncoder() = default;

    /// Adds one frame (converted to the movie's size if it differs). IoError if the encoder
    /// failed (ffmpeg's message).
    virtual void addFrame(const QImage& frame) = 0;
    /// Completes the movie; IoError with ffmpeg's exit status and message if it failed.
    virtual void finish() = 0;
    long frames() const { return frames_; }

protected:
    long frames_ = 0;
};

/// BadInput unless fps is in [0.1, 120].
void checkFps(double fps);

} // namespace jamscope
