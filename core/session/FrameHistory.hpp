#pragma once
// The frames of a session in order, index 0 .. size() - 1: the timeline the app scrubs through,
// kept within a memory budget. A frame at N = 1024 is about 200 kB, so a long run cannot keep them
// all: when the frames in memory exceed the budget, the oldest are written to a spill file and
// dropped from memory, and the newest stay (the last one always, however large). at() reads a
// spilled frame back, equal field by field to the one appended, and keeps the few most recently
// read in a small cache.
//
// Memory: frameBytes() of the frames in memory plus those in the cache stays within the budget
// (unless the last frame alone exceeds it): the cache gets at most an eighth of it (and at most
// cacheFrames frames), the frames in memory the rest. A frame handed out by at() is shared: a
// caller that keeps it keeps it alive outside the budget. Spilling a frame of N = 1024 takes about
// 2 ms on the appending thread, reading one back about 1.5 ms.
//
// The spill file is a ScratchFile (in the system's temporary folder or the folder given), removed
// by clear() and by the destructor. It is a sequence of records, one per spilled frame in index
// order, each the bytes of a self-contained HDF5 file holding that frame (io/FrameImage.hpp has
// its layout); an index in memory keeps every record's offset, length and checksum (FNV-1a), which
// a read checks. A record is built in memory and written with plain checked writes, so HDF5 never
// sees a failed write: HDF5 1.10 crashes at exit after a failed H5Fclose on a full disk (see
// io/H5mdCommon.hpp), which rules out letting it write a file on disk here.
//
// Failure: if the spill file cannot be created or written, nothing is lost: the frames stay in
// memory (over the budget), spilling stops until clear(), and spillError() says why. A record that
// cannot be read back makes at() throw an IoError.
//
// Thread-safe: one thread may change the history (append, truncate, clear, setBudget; they are
// serialized by a mutex of their own) while others read it. Readers never wait on disk I/O they
// did not ask for: the spill file is written, and read back, outside the mutex that guards the
// frames, so that size() and at() of a frame in memory return at once while a frame is being
// spilled. A frame being spilled stays in memory (and readable) until its record is written. The
// HDF5 calls (io/FrameImage) hold one process-wide mutex of their own.
#include "session/Frame.hpp"
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace jamscope {

class ScratchFile;

class FrameHistory {
public:
    static constexpr std::size_t defaultBudget = std::size_t(256) << 20;
    static constexpr std::size_t cacheFrames = 8;

    /// spillFolder empty: the system's temporary folder.
    explicit FrameHistory(std::size_t budgetBytes = defaultBudget,
                          std::filesystem::path spillFolder = {});
    ~FrameHistory();
    FrameHistory(const FrameHistory&) = delete;
    FrameHistory& operator=(const FrameHistory&) = delete;

    /// Adds the next frame; std::invalid_argument unless frame->index == size().
    void append(FramePtr frame);
    /// Keeps the first count frames (after a step back the history is cut, then grows again).
    void truncate(long count);
    /// Forgets every frame, removes the spill file and clears spillError().
    void clear();

    long size() const;
    /// The frame, from memory or read back; null out of range. IoError if a read back fails.
    FramePtr at(long index) const;

    /// Spills at once if the frames in memory exceed the new budget.
    void setBudget(std::size_t bytes);
    std::size_t budget() const;
    /// Takes effect when the next spill file is created (after clear(), or at the first spill).
    void setSpillFolder(std::filesystem::path folder);

    /// frameBytes() of the frames in memory and in the cache.
    std::size_t memoryBytes() const;
    /// Frames held only in the spill file (0 .. spilledCount() - 1).
    long spilledCount() const;
    /// Why spilling stopped ("" while it works).
    std::string spillError() const;
    /// The spill file ("" before the first spill).
    std::filesystem::path spillPath() const;
    /// Called on the changing thread before each frame is written to the spill file, with the
    /// frame's index and no lock held: to watch the spilling, or (tests) to stand for a slow disk.
    void setSpillHook(std::function<void(long index)> hook);

private:
    struct Resident {
        FramePtr frame;
        std::size_t bytes = 0;
    };
    struct Record {
        std::uint64_t offset = 0;
        std::size_t length = 0;
        std::uint64_t checksum = 0;
    };
    struct Cached {
        long index = 0;
        FramePtr frame;
        std::size_t bytes = 0;
    };

    /// What a spill needs to know, taken under the lock.
    struct SpillJob {
        FramePtr frame;
        std::uint64_t offset = 0;
        std::shared_ptr<ScratchFile> file;
        std::filesystem::path folder;
    };

    std::size_t residentLimit() const { return budget_ - cacheLimit(); }
    std::size_t cacheLimit() const { return budget_ / 8; }
    // Called with change_ held and mutex_ not held.
    void spillOverBudget();
    bool nextSpill(SpillJob& job) const;
    static FramePtr readBack(const ScratchFile& file, const Record& record, long index);
    void remember(long index, const FramePtr& frame) const;
    void trimCache(std::size_t limit) const;

    std::mutex change_;        ///< serializes the changes (held while spilling)
    mutable std::mutex mutex_; ///< guards everything below, never held during I/O
    std::size_t budget_;
    std::filesystem::path folder_;
    std::shared_ptr<ScratchFile> file_; ///< created by the first spill; a reader may share it
    long generation_ = 0;               ///< counts truncate() and clear(): records may change
    std::function<void(long)> spillHook_;
    std::vector<Record> spilled_;   ///< frames 0 .. spilled_.size() - 1
    std::deque<Resident> resident_; ///< the frames after them, in memory
    std::size_t residentBytes_ = 0;
    mutable std::deque<Cached> cache_; ///< spilled frames read back, most recent last
    mutable std::size_t cacheBytes_ = 0;
    std::string spillError_;
};

} // namespace jamscope
