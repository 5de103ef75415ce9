#pragma once
// The files one command writes, checked before any work and written all or nothing (issue 11,
// items 13 and 18). Each output must be a file name (not a folder) with an extension its kind
// knows, in a folder that takes new files, and must name neither an input nor another output, also
// through a symbolic or hard link. The outputs are staged beside their targets at once and put in
// place together by commit() (io/AtomicFile.hpp, OutputBatch); a command that fails or is killed
// before that leaves every old file as it was.
#include "io/AtomicFile.hpp"
#include <functional>
#include <string>
#include <vector>

namespace jamscope::cli {

class OutputFiles {
public:
    /// What an output holds, which fixes the extensions it may have (io/FileFormat.hpp):
    /// Packing: .h5, .xyz, .data, .vtp (and their aliases); Trajectory: .h5 (H5MD);
    /// Events: .json or .csv; Series (what a trajectory converts to): a Packing format, .pvd or
    /// .csv; Picture: .png, .svg or .pdf; Movie: .mp4 or .gif (MediaFormats.hpp).
    enum class Kind { Packing, Trajectory, Events, Series, Picture, Movie };

    explicit OutputFiles(std::string command) : command_(std::move(command)) {}

    /// A file the command reads (label: what it is, e.g. "the input IN"); no output may name it.
    void input(const std::string& label, const std::string& path);
    /// Checks the output given by option (e.g. "-o", "--events") and reserves it. UsageError for
    /// a bad name, IoError if its folder cannot take it.
    void add(const std::string& option, const std::string& path, Kind kind);
    /// Reserves a folder that the command creates and fills (the frames of a .pvd series); an
    /// earlier series' folder is replaced. UsageError if folder holds anything else.
    void addFolder(const std::string& option, const std::string& folder);
    /// Writes the output path by writer(file): file is where it waits for commit().
    void write(const std::string& path,
               const std::function<void(const std::string& file)>& writer) {
        batch_.write(path, writer);
    }
    /// Puts every output in place.
    void commit() { batch_.commit(); }

private:
    struct Named {
        std::string label, path;
    };
    void checkName(const std::string& option, const std::string& path) const;
    void checkKind(const std::string& option, const std::string& path, Kind kind) const;
    void checkUnique(const std::string& option, const std::string& path) const;

    std::string command_;
    std::vector<Named> inputs_, outputs_;
    OutputBatch batch_;
};

} // namespace jamscope::cli
