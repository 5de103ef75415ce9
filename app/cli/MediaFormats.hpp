#pragma once
// The extensions of the pictures and movies the CLI writes: render's .png, .svg, .pdf and movie's
// .mp4, .gif (a movie given as a folder is a PNG sequence).
#include <string>

namespace jamscope::cli {

/// UsageError ("WHAT 'PATH': ...") unless path ends in an extension of a picture (or a movie).
void checkMediaExtension(const std::string& what, const std::string& path, bool movie);

} // namespace jamscope::cli
