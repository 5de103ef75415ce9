#include "MovieEncoder.hpp"
#include "ImageExport.hpp"
#include <QDir>
#include <QProcess>
#include <QStandardPaths>
#include <QStringList>
#include <cmath>
#include <cstdio>
#include <sys/stat.h>
#include <unistd.h>

namespace jamscope {

FfmpegMissing::FfmpegMissing()
    : IoError("ffmpeg was not found on PATH; it writes MP4 and GIF movies (Debian: apt-get install "
              "ffmpeg). A PNG sequence (a folder) needs no ffmpeg") {}

QString findFfmpeg() {
    return QStandardPaths::findExecutable(QStringLiteral("ffmpeg"));
}

void checkFps(double fps) {
    if (!(fps >= 0.1 && fps <= 120))
        throw BadInput("the frame rate must be in [0.1, 120] frames a second, got " +
                       std::to_string(fps));
}

namespace {

QImage toSize(const QImage& frame, QSize size, QImage::Format format) {
    const QImage sized = frame.size() == size
                             ? frame
                             : frame.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    return sized.format() == format ? sized : sized.convertToFormat(format);
}

class FfmpegEncoder final : public MovieEncoder {
public:
    FfmpegEncoder(MovieFormat format, const std::string& path, QSize size, double fps)
        : size_(size) {
        const QString ffmpeg = findFfmpeg();
        if (ffmpeg.isEmpty())
            throw FfmpegMissing();
        if (format == MovieFormat::Mp4 && (size.width() % 2 || size.height() % 2))
            throw BadInput("an MP4 (H.264, yuv420p) needs an even width and height, got " +
                           std::to_string(size.width()) + "x" + std::to_string(size.height()));
        // -xerror: an error writing the output (a full disk) ends ffmpeg with a failure; without
        // it ffmpeg 5 reports the error and exits 0, leaving a truncated movie.
        QStringList args{"-nostdin",
                         "-y",
                         "-xerror",
                         "-loglevel",
                         "error",
                         "-f",
                         "rawvideo",
                         "-pix_fmt",
                         "rgba",
                         "-s",
                         QStringLiteral("%1x%2").arg(size.width()).arg(size.height()),
                         "-framerate",
                         QString::number(fps, 'g', 10),
                         "-i",
                         "pipe:0",
                         "-an"};
        if (format == MovieFormat::Mp4)
            args << "-c:v"
                 << "libx264"
                 << "-pix_fmt"
                 << "yuv420p"
                 << "-crf"
                 << "18"
                 << "-movflags"
                 << "+faststart"
                 << "-f"
                 << "mp4";
        else // one palette for the whole movie, chosen from all its frames
            args << "-filter_complex"
                 << "split[a][b];[a]palettegen[p];[b][p]paletteuse"
                 << "-f"
                 << "gif";
        args << QString::fromStdString(path);
        process_.setStandardOutputFile(QProcess::nullDevice());
        // A process group of its own: a Ctrl-C at the terminal is the caller's to handle (it
        // stops the movie and removes the file), not ffmpeg's.
        process_.setChildProcessModifier([] { ::setpgid(0, 0); });
        process_.start(ffmpeg, args);
        if (!process_.waitForStarted(30000))
            throw IoError("cannot start " + ffmpeg.toStdString() + ": " +
                          process_.errorString().toStdString());
    }

    ~FfmpegEncoder() override {
        if (process_.state() != QProcess::NotRunning) {
            process_.kill();
            process_.waitForFinished(10000);
        }
    }

    void addFrame(const QImage& frame) override {
        const QImage image = toSize(frame, size_, QImage::Format_RGBA8888);
        const qint64 row = qint64(size_.width()) * 4;
        for (int y = 0; y < image.height(); ++y) {
            const char* line = reinterpret_cast<const char*>(image.constScanLine(y));
            if (process_.write(line, row) != row)
                fail("cannot send a frame to ffmpeg");
        }
        // Bounded buffering: wait until ffmpeg has taken the frame.
        while (process_.bytesToWrite() > 0)
            if (!process_.waitForBytesWritten(60000))
                fail("ffmpeg stopped taking frames");
        collectErrors();
        ++frames_;
    }

    void finish() override {
        process_.closeWriteChannel();
        if (!process_.waitForFinished(600000))
            fail("ffmpeg did not finish");
        collectErrors();
        // At -loglevel error anything ffmpeg says is an error, even with exit code 0.
        if (process_.exitStatus() != QProcess::NormalExit || process_.exitCode() != 0 ||
            !errors_.trimmed().isEmpty())
            fail("ffmpeg failed");
    }

private:
    void collectErrors() {
        errors_ += process_.readAllStandardError();
        if (errors_.size() > 8192)
            errors_ = errors_.right(8192);
    }

    [[noreturn]] void fail(const std::string& what) {
        process_.waitForFinished(2000);
        collectErrors();
        std::string message = what;
        if (process_.state() == QProcess::NotRunning)
            message += process_.exitStatus() == QProcess::NormalExit
                           ? " (exit code " + std::to_string(process_.exitCode()) + ")"
                           : " (it crashed)";
        const QString said = QString::fromUtf8(errors_).trimmed();
        if (!said.isEmpty())
            message += ": " + said.toStdString();
        throw IoError(message);
    }

    QSize size_;
    QProcess process_;
    QByteArray errors_;
};

class PngSequenceEncoder final : public MovieEncoder {
public:
    PngSequenceEncoder(const std::string& path, QSize size) : folder_(path), size_(size) {
        if (::mkdir(path.c_str(), 0777) != 0)
            throw IoError("cannot create the folder '" + path + "'");
    }

    void addFrame(const QImage& frame) override {
        char name[32];
        std::snprintf(name, sizeof name, "frame-%05ld.png", frames_);
        render::writePng(folder_ + "/" + name, toSize(frame, size_, QImage::Format_RGB32));
        ++frames_;
    }
    void finish() override {}

private:
    std::string folder_;
    QSize size_;
};

} // namespace

std::unique_ptr<MovieEncoder> MovieEncoder::create(MovieFormat format, const std::string& path,
                                                   QSize size, double fps) {
    checkFps(fps);
    if (size.width() < 16 || size.height() < 16 || size.width() > 7680 || size.height() > 4320)
        throw BadInput("a movie frame must be from 16x16 to 7680x4320 pixels, got " +
                       std::to_string(size.width()) + "x" + std::to_string(size.height()));
    if (format == MovieFormat::PngSequence)
        return std::make_unique<PngSequenceEncoder>(path, size);
    return std::make_unique<FfmpegEncoder>(format, path, size, fps);
}

} // namespace jamscope
