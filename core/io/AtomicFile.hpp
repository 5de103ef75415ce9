#pragma once
// All-or-nothing file output (DESIGN.md section 4: no partial output file is ever left behind).
// A writer fills a temporary file next to the target; only when it has succeeded and the data is
// on disk does the temporary replace the target in one rename. A crash, an exception or a full disk
// therefore leaves either the old target or the complete new one, never a torn file.
//
// Temporaries are named `.NAME.tmp-PID-...` beside the target NAME. A process killed while it
// writes (SIGKILL, a power loss) cannot remove its own; the next write of the same target removes
// those whose PID no longer runs.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace jamscope {

/// Calls writer(tmpPath) with a fresh, empty temporary file in the directory of path (unique name,
/// created with the usual permissions), fsyncs it and renames it over path.
///
/// On any failure the temporary is removed and the target is left untouched. A BadInput thrown by
/// the writer passes through unchanged (the content was wrong, not the system); every other
/// failure, including a writer's exception, becomes an IoError naming path and the reason.
void writeAtomically(const std::string& path,
                     const std::function<void(const std::string& tmpPath)>& writer);

/// The common case: the whole file is prepared in memory, then written atomically. Writing the
/// bytes ourselves also keeps libraries away from the disk, so no library ever has to recover
/// from a failed write (see H5mdFile.cpp).
void writeFileAtomically(const std::string& path, std::string_view contents);

/// Removes the temporaries of path (files or staging folders named `.NAME.tmp-PID-...` in its
/// folder) whose process PID no longer exists. Best effort: what cannot be removed stays. Called by
/// every write of path; exposed for tests and for callers that stage their own files.
void removeStaleTemporaries(const std::string& path);

/// All or nothing across several files (a trajectory, its events and the last state): each target
/// gets a staging folder beside it when it is staged, before any work, so that a folder that
/// cannot take the file is found at once; the files are written into their staging folders, and
/// commit() moves them all over their targets once every one of them is complete. Until then no
/// target is touched; an object destroyed without commit() removes all it staged.
class OutputBatch {
public:
    OutputBatch() = default;
    OutputBatch(const OutputBatch&) = delete;
    OutputBatch& operator=(const OutputBatch&) = delete;
    ~OutputBatch();

    /// Reserves path: IoError naming it if its folder is missing or cannot take a new file,
    /// BadInput if path is itself a folder.
    void stage(const std::string& path);
    /// Reserves path for a folder that the writer creates and fills (the frames of a series). An
    /// existing folder at path is replaced by commit(), its old content removed: the caller
    /// checks first that it may be. BadInput if path is an existing file.
    void stageFolder(const std::string& path);

    /// Calls writer with where to write the staged file path: a path with the same file name (so
    /// the same extension) inside its staging folder. An IoError of the writer is reported under
    /// path's name; BadInput passes through.
    void write(const std::string& path, const std::function<void(const std::string& file)>& writer);

    /// Moves every staged file over its target, in the order staged, and removes the staging
    /// folders. IoError if a staged file was not written or cannot be moved (the targets moved
    /// before it stay replaced: renames within one folder do not fail for want of space, so this
    /// happens only if the folder changes under the run).
    void commit();

private:
    struct Staged {
        std::string target, folder, file;
        bool isFolder = false;
    };
    void reserve(const std::string& path, bool isFolder);
    std::vector<Staged> staged_;
};

} // namespace jamscope
