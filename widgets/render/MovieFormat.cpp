#include "MovieFormat.hpp"
#include "FileExtension.hpp"

namespace jamscope {

std::optional<MovieFormat> movieFormatOf(const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext == "mp4")
        return MovieFormat::Mp4;
    if (ext == "gif")
        return MovieFormat::Gif;
    return std::nullopt;
}

std::string movieFormatName(MovieFormat format) {
    switch (format) {
    case MovieFormat::Mp4:
        return "MP4";
    case MovieFormat::Gif:
        return "GIF";
    case MovieFormat::PngSequence:
        return "PNG sequence";
    }
    return "movie";
}

} // namespace jamscope
