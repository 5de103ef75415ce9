#include "OutputFiles.hpp"
#include "Arguments.hpp"
#include "Error.hpp"
#include "MediaFormats.hpp"
#include "io/FileFormat.hpp"
#include "io/PvdFile.hpp"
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

void OutputFiles::checkName(const std::string& option, const std::string& path) const {
    std::error_code ec;
    if (path.empty())
        throw UsageError(command_ + ": " + option + " needs a file name");
    if (fs::is_directory(path, ec) || fs::path(path).filename().empty())
        throw UsageError(command_ + ": " + option + " '" + path +
                         "' is a folder; give a file name in it");
}

void OutputFiles::checkKind(const std::string& option, const std::string& path, Kind kind) const {
    if (kind == Kind::Picture || kind == Kind::Movie)
        return checkMediaExtension(command_ + ": " + option, path, kind == Kind::Movie);
    FileFormat format{};
    try {
        format = fileFormatOf(path);
    } catch (const BadInput& e) {
        throw UsageError(command_ + ": " + option + " " + e.what());
    }
    const std::string what = command_ + ": " + option + " '" + path + "': ";
    switch (kind) {
    case Kind::Picture:
    case Kind::Movie: // checked above: their extensions are not data formats
        return;
    case Kind::Trajectory:
        if (format != FileFormat::H5md)
            throw UsageError(what + "a trajectory is an H5MD file; use .h5, .h5md or .hdf5");
        return;
    case Kind::Events:
        if (format != FileFormat::Json && format != FileFormat::Csv)
            throw UsageError(what + "events are written as JSON (.json) or CSV (.csv)");
        return;
    case Kind::Series:
        if (format == FileFormat::Pvd || format == FileFormat::Csv)
            return;
        [[fallthrough]];
    case Kind::Packing:
        if (!writesPacking(format))
            throw UsageError(what + "a packing is written as .h5 (H5MD), .xyz (extended XYZ), " +
                             ".data (LAMMPS data) or .vtp (VTK for ParaView), not as " +
                             formatName(format) +
                             (format == FileFormat::LammpsDump ? " (read only)" : ""));
        return;
    }
}

void OutputFiles::checkUnique(const std::string& option, const std::string& path) const {
    for (const Named& in : inputs_)
        if (sameFile(path, in.path))
            throw UsageError(command_ + ": " + option + " '" + path + "' is " + in.label +
                             "; writing it would destroy it");
    for (const Named& out : outputs_)
        if (sameFile(path, out.path))
            throw UsageError(command_ + ": " + out.label + " and " + option +
                             " name the same file '" + path + "'; give each output its own");
}

void OutputFiles::add(const std::string& option, const std::string& path, Kind kind) {
    checkName(option, path);
    checkUnique(option, path);
    checkKind(option, path, kind);
    outputs_.push_back({option, path});
    batch_.stage(path);
}

void OutputFiles::addFolder(const std::string& option, const std::string& folder) {
    try {
        checkPvdFolder(folder);
    } catch (const BadInput& e) {
        throw UsageError(command_ + ": " + option + ": " + e.what());
    }
    checkUnique(option, folder);
    outputs_.push_back({option, folder});
    batch_.stageFolder(folder);
}

} // namespace jamscope::cli
