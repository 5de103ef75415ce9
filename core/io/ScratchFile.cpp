#include "io/ScratchFile.hpp"
#include "Error.hpp"
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <unistd.h>

namespace jamscope {

ScratchFile::ScratchFile(const std::filesystem::path& folder, const std::string& prefix) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path dir = folder.empty() ? fs::temp_directory_path(ec) : folder;
    if (ec)
        throw IoError("cannot find the temporary folder: " + ec.message());
    static std::atomic<unsigned> counter{0};
    std::random_device rd;
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string name = prefix + "-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(counter++) + "-" + std::to_string(rd() % 1000000);
        path_ = dir / name;
        // O_EXCL makes the check for a free name and the creation one step.
        fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd_ >= 0)
            return;
        if (errno != EEXIST)
            fail("cannot create", errno);
    }
    throw IoError("cannot create a unique temporary file in '" + dir.string() + "'");
}

ScratchFile::~ScratchFile() {
    ::close(fd_);
    ::unlink(path_.c_str());
}

void ScratchFile::fail(const std::string& what, int err) const {
    throw IoError(what + " '" + path_.string() + "': " + std::strerror(err));
}

void ScratchFile::write(std::uint64_t offset, std::string_view bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::pwrite(fd_, bytes.data() + done, bytes.size() - done,
                                   static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : ENOSPC;
            (void)::ftruncate(fd_, static_cast<off_t>(offset));
            fail("cannot write", err);
        }
        done += static_cast<std::size_t>(n);
    }
}

std::string ScratchFile::read(std::uint64_t offset, std::size_t size) const {
    std::string bytes(size, '\0');
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n =
            ::pread(fd_, bytes.data() + done, size - done, static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            fail("cannot read", errno);
        if (n == 0)
            throw IoError("cannot read '" + path_.string() + "': it ends at byte " +
                          std::to_string(offset + done) + ", before the " + std::to_string(size) +
                          " bytes asked for at " + std::to_string(offset));
        done += static_cast<std::size_t>(n);
    }
    return bytes;
}

void ScratchFile::truncate(std::uint64_t size) {
    if (::ftruncate(fd_, static_cast<off_t>(size)) != 0)
        fail("cannot shorten", errno);
}

} // namespace jamscope
