#include "MediaFormats.hpp"
#include "Arguments.hpp"
#include "ImageExport.hpp"
#include "MovieFormat.hpp"

namespace jamscope::cli {

void checkMediaExtension(const std::string& what, const std::string& path, bool movie) {
    if (movie ? movieFormatOf(path).has_value() : render::imageFormatOf(path).has_value())
        return;
    throw UsageError(what + " '" + path + "': " +
                     (movie ? "a movie is written as .mp4 (H.264) or .gif, or as a PNG sequence "
                              "into a folder given without an extension"
                            : "a picture is written as .png, .svg or .pdf"));
}

} // namespace jamscope::cli
