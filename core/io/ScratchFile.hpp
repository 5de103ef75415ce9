#pragma once
// A temporary file for data that does not fit in memory: created empty with a name nobody else is
// using, in a given folder or the system's temporary folder, read and written at byte offsets, and
// removed when the object is destroyed. Readable only by its owner (mode 0600). Every failure (no
// such folder, a full disk, a short read) is an IoError naming the file and the reason.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace jamscope {

class ScratchFile {
public:
    /// Creates prefix-<pid>-<counter>-<random> in folder (temp_directory_path() when empty).
    ScratchFile(const std::filesystem::path& folder, const std::string& prefix);
    ~ScratchFile();
    ScratchFile(const ScratchFile&) = delete;
    ScratchFile& operator=(const ScratchFile&) = delete;

    const std::filesystem::path& path() const { return path_; }
    /// Writes bytes at offset. On failure the file is cut back to offset, so a full disk leaves no
    /// partial record behind and gives its space back.
    void write(std::uint64_t offset, std::string_view bytes);
    /// Exactly size bytes from offset.
    std::string read(std::uint64_t offset, std::size_t size) const;
    /// Shortens the file to size bytes.
    void truncate(std::uint64_t size);

private:
    [[noreturn]] void fail(const std::string& what, int err) const;

    std::filesystem::path path_;
    int fd_ = -1;
};

} // namespace jamscope
