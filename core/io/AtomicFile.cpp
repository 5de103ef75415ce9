#include "io/AtomicFile.hpp"
#include "Error.hpp"
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <unistd.h>

namespace jamscope {

namespace {

std::string reason(int err) {
    return std::strerror(err);
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw IoError("cannot write '" + path + "': " + why);
}

/// Creates a new empty file with a name nobody else can be using. O_EXCL makes the check and the
/// creation one step; mode 0666 (masked by the umask) gives the final file ordinary permissions,
/// unlike mkstemp's 0600.
std::string createTemporary(const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    fs::path dir = target.parent_path();
    // The temporary must live in the target's directory: rename is only atomic within one
    // file system.
    const std::string stem = "." + target.filename().string() + ".tmp-";
    static std::atomic<unsigned> counter{0};
    std::random_device rd;
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string name = stem + std::to_string(::getpid()) + "-" +
                                 std::to_string(counter++) + "-" + std::to_string(rd() % 1000000);
        const std::string tmp = (dir / name).string();
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return tmp;
        }
        if (errno != EEXIST)
            fail(path, reason(errno));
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
    std::filesystem::path dir = std::filesystem::path(path).parent_path();
    if (dir.empty())
        dir = ".";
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

} // namespace

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string& tmpPath)>& writer) {
    if (path.empty())
        throw IoError("cannot write a file with an empty name");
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

} // namespace jamscope
