#include "io/AtomicFile.hpp"
#include "Error.hpp"
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace jamscope {

namespace {

namespace fs = std::filesystem;

std::string reason(int err) {
    return std::strerror(err);
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw IoError("cannot write '" + path + "': " + why);
}

fs::path folderOf(const std::string& path) {
    const fs::path dir = fs::path(path).parent_path();
    return dir.empty() ? fs::path(".") : dir;
}

/// The start of every temporary's name for the target path: `.NAME.tmp-`.
std::string temporaryStem(const std::string& path) {
    return "." + fs::path(path).filename().string() + ".tmp-";
}

/// A name for a temporary of path that no other process (the PID) or thread (the counter) uses.
std::string temporaryName(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    static thread_local std::random_device rd;
    return temporaryStem(path) + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
           "-" + std::to_string(rd() % 1000000);
}

/// The PID in a temporary's name `.NAME.tmp-PID-...`, or 0 if entry is not a temporary of NAME.
long temporaryOwner(const std::string& entry, const std::string& stem) {
    if (entry.compare(0, stem.size(), stem) != 0)
        return 0;
    std::size_t k = stem.size();
    long pid = 0;
    // Nine digits at most: PIDs are below 2^22 on Linux, and no overflow.
    while (k < entry.size() && k < stem.size() + 9 &&
           std::isdigit(static_cast<unsigned char>(entry[k])))
        pid = 10 * pid + (entry[k++] - '0');
    return k > stem.size() && k < entry.size() && entry[k] == '-' ? pid : 0;
}

/// Whether no process with this PID exists (kill with signal 0 only checks; EPERM means it exists
/// but belongs to someone else).
bool processGone(long pid) {
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

/// What keeps the folder of path from taking a new file, for the error message.
std::string folderProblem(const std::string& path, int err) {
    const std::string dir = folderOf(path).string();
    switch (err) {
    case ENOENT:
        return "the folder '" + dir + "' does not exist (" + reason(err) + ")";
    case ENOTDIR:
        return "'" + dir + "' is not a folder (" + reason(err) + ")";
    case EACCES:
    case EPERM:
    case EROFS:
        return "the folder '" + dir + "' is not writable (" + reason(err) + ")";
    default:
        return reason(err);
    }
}

/// Creates a new empty file with a name nobody else can be using. O_EXCL makes the check and the
/// creation one step; mode 0666 (masked by the umask) gives the final file ordinary permissions,
/// unlike mkstemp's 0600.
std::string createTemporary(const std::string& path) {
    // The temporary must live in the target's directory: rename is only atomic within one
    // file system.
    const fs::path dir = folderOf(path);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string tmp = (dir / temporaryName(path)).string();
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return tmp;
        }
        if (errno != EEXIST)
            fail(path, folderProblem(path, errno));
    }
    fail(path, "could not create a unique temporary file");
}

/// Flushes the file's data to the disk, so that the rename cannot expose an empty or short file
/// after a power failure. Returns 0 or an errno value.
int syncFile(const std::string& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return errno;
    int err = ::fsync(fd) == 0 ? 0 : errno;
    if (::close(fd) != 0 && err == 0)
        err = errno;
    return err;
}

/// Makes the rename itself durable. Best effort: the new file is already in place, and some
/// file systems refuse fsync on directories.
void syncDirectory(const std::string& path) {
    const fs::path dir = folderOf(path);
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        (void)::fsync(fd);
        ::close(fd);
    }
}

/// Writes all of contents to file, reporting errno of the first failure (write, flush, close).
void writeBytes(const std::string& file, std::string_view contents) {
    std::FILE* f = std::fopen(file.c_str(), "wb");
    if (!f)
        throw IoError(reason(errno));
    const std::size_t written = std::fwrite(contents.data(), 1, contents.size(), f);
    int err = written == contents.size() ? 0 : errno;
    // A buffered write can fail only at the flush, a delayed-allocation one only at the close.
    if (std::fflush(f) != 0 && err == 0)
        err = errno;
    if (std::fclose(f) != 0 && err == 0)
        err = errno;
    if (err != 0)
        throw IoError(reason(err));
    if (written != contents.size())
        throw IoError("short write");
}

/// Whether path cannot name a file: a name ending in '/', or an existing folder.
bool namesFolder(const std::string& path) {
    std::error_code ec;
    return fs::path(path).filename().empty() || fs::is_directory(path, ec);
}

} // namespace

void removeStaleTemporaries(const std::string& path) {
    const std::string stem = temporaryStem(path);
    std::vector<fs::path> stale;
    std::error_code ec;
    for (fs::directory_iterator it(folderOf(path), ec), end; !ec && it != end; it.increment(ec)) {
        const long pid = temporaryOwner(it->path().filename().string(), stem);
        if (pid > 0 && pid != ::getpid() && processGone(pid))
            stale.push_back(it->path());
    }
    for (const fs::path& p : stale)
        fs::remove_all(p, ec); // a file or a staging folder; symbolic links are not followed
}

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string& tmpPath)>& writer) {
    if (path.empty())
        throw IoError("cannot write a file with an empty name");
    if (namesFolder(path))
        fail(path, "it is a folder");
    removeStaleTemporaries(path);
    const std::string tmp = createTemporary(path);
    try {
        try {
            writer(tmp);
        } catch (const BadInput&) {
            throw;
        } catch (const std::exception& e) {
            fail(path, e.what());
        } catch (...) {
            fail(path, "unknown error");
        }
        if (const int err = syncFile(tmp))
            fail(path, reason(err));
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            fail(path, reason(errno));
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    syncDirectory(path);
}

void writeFileAtomically(const std::string& path, std::string_view contents) {
    writeAtomically(path, [&](const std::string& tmp) { writeBytes(tmp, contents); });
}

OutputBatch::~OutputBatch() {
    std::error_code ec;
    for (const Staged& s : staged_)
        fs::remove_all(s.folder, ec);
}

void OutputBatch::stage(const std::string& path) {
    if (path.empty())
        throw BadInput("an output file name is empty");
    if (namesFolder(path))
        throw BadInput("'" + path + "' is a folder; give a file name");
    reserve(path, false);
}

void OutputBatch::stageFolder(const std::string& path) {
    std::error_code ec;
    if (path.empty() || fs::path(path).filename().empty())
        throw BadInput("an output folder name is empty");
    if (fs::exists(path, ec) && !fs::is_directory(path, ec))
        throw BadInput("'" + path + "' is a file; the output folder cannot replace it");
    reserve(path, true);
}

void OutputBatch::reserve(const std::string& path, bool isFolder) {
    removeStaleTemporaries(path);
    const fs::path dir = folderOf(path);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path folder = dir / temporaryName(path);
        if (::mkdir(folder.c_str(), 0700) == 0) {
            staged_.push_back(
                {path, folder.string(), (folder / fs::path(path).filename()).string(), isFolder});
            return;
        }
        if (errno != EEXIST)
            fail(path, folderProblem(path, errno));
    }
    fail(path, "could not create a unique staging folder");
}

void OutputBatch::write(const std::string& path,
                        const std::function<void(const std::string& file)>& writer) {
    const auto s = std::find_if(staged_.begin(), staged_.end(),
                                [&](const Staged& e) { return e.target == path; });
    if (s == staged_.end())
        throw std::logic_error("OutputBatch::write: '" + path + "' was not staged");
    try {
        writer(s->file);
    } catch (const IoError& e) {
        // The writer names the staged file; the user knows the target.
        std::string message = e.what();
        for (std::size_t at; (at = message.find(s->file)) != std::string::npos;)
            message.replace(at, s->file.size(), path);
        throw IoError(message);
    }
}

void OutputBatch::commit() {
    while (!staged_.empty()) {
        const Staged& s = staged_.front();
        std::error_code ec;
        if (s.isFolder && fs::is_directory(s.target, ec)) {
            // A folder cannot be renamed over a full one: the old one moves into the staging
            // folder first (and is removed with it), and comes back if the new one cannot move.
            const std::string old = (fs::path(s.folder) / ".replaced").string();
            if (std::rename(s.target.c_str(), old.c_str()) != 0)
                fail(s.target, reason(errno));
            if (std::rename(s.file.c_str(), s.target.c_str()) != 0) {
                const int err = errno;
                std::rename(old.c_str(), s.target.c_str());
                fail(s.target, reason(err));
            }
        } else if (std::rename(s.file.c_str(), s.target.c_str()) != 0) {
            fail(s.target, reason(errno));
        }
        syncDirectory(s.target);
        fs::remove_all(s.folder, ec);
        staged_.erase(staged_.begin());
    }
}

} // namespace jamscope
