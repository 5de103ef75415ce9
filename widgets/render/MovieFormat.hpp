#pragma once
// The movie formats: MP4 (H.264) and animated GIF through the ffmpeg binary, and a PNG sequence
// (a folder of numbered frames, which needs no ffmpeg).
#include <optional>
#include <string>

namespace jamscope {

enum class MovieFormat { Mp4, Gif, PngSequence };

/// Mp4 for .mp4, Gif for .gif (any case); nullopt for any other name (a folder is given without
/// an extension: PngSequence is the caller's choice).
std::optional<MovieFormat> movieFormatOf(const std::string& path);
/// "MP4", "GIF", "PNG sequence".
std::string movieFormatName(MovieFormat format);

} // namespace jamscope
