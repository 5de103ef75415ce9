#include "OutputFiles.hpp"
#include "Arguments.hpp"
#include "Error.hpp"
#include "io/PackingFile.hpp"
#include <filesystem>

namespace jamscope::cli {

namespace {

namespace fs = std::filesystem;

} // namespace

void OutputFiles::checkKind(const std::string& option, const std::string& path, Kind kind) const {
    std::error_code ec;
    if (path.empty())
        throw UsageError(command_ + ": " + option + " needs a file name");
    if (fs::is_directory(path, ec) || fs::path(path).filename().empty())
        throw UsageError(command_ + ": " + option + " '" + path +
                         "' is a folder; give a file name in it");
    if (kind == Kind::Events)
        return;
    PackingFormat format{};
    try {
        format = packingFormatOf(path);
    } catch (const BadInput& e) {
        throw UsageError(command_ + ": " + option + " " + e.what());
    }
    if (kind == Kind::Trajectory && format != PackingFormat::H5md)
        throw UsageError(command_ + ": " + option + " '" + path +
                         "': a trajectory is an H5MD file; use .h5, .h5md or .hdf5");
}

void OutputFiles::add(const std::string& option, const std::string& path, Kind kind) {
    checkKind(option, path, kind);
    batch_.stage(path);
}

} // namespace jamscope::cli
