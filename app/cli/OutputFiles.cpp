#include "OutputFiles.hpp"
#include "Arguments.hpp"
#include "Error.hpp"
#include "MediaFormats.hpp"
#include "io/PackingFile.hpp"
#include <filesystem>
#include <sys/stat.h>

namespace jamscope::cli {

namespace {

namespace fs = std::filesystem;

/// Whether a and b are one file: the same device and inode if both exist (hard and symbolic links
/// included), else the same path once '.', '..' and links in the existing part are resolved.
bool sameFile(const std::string& a, const std::string& b) {
    struct stat sa {
    }, sb{};
    if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    std::error_code ea, eb;
    const fs::path ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
    return !ea && !eb && ca == cb;
}

} // namespace

void OutputFiles::input(const std::string& label, const std::string& path) {
    inputs_.push_back({label, path});
}

void OutputFiles::checkKind(const std::string& option, const std::string& path, Kind kind) const {
    std::error_code ec;
    if (path.empty())
        throw UsageError(command_ + ": " + option + " needs a file name");
    if (fs::is_directory(path, ec) || fs::path(path).filename().empty())
        throw UsageError(command_ + ": " + option + " '" + path +
                         "' is a folder; give a file name in it");
    if (kind == Kind::Events)
        return;
    if (kind == Kind::Picture || kind == Kind::Movie)
        return checkMediaExtension(command_ + ": " + option, path, kind == Kind::Movie);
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
    for (const Named& in : inputs_)
        if (sameFile(path, in.path))
            throw UsageError(command_ + ": " + option + " '" + path + "' is " + in.label +
                             "; writing it would destroy it");
    for (const Named& out : outputs_)
        if (sameFile(path, out.path))
            throw UsageError(command_ + ": " + out.label + " and " + option +
                             " name the same file '" + path + "'; give each output its own");
    outputs_.push_back({option, path});
    batch_.stage(path);
}

} // namespace jamscope::cli
