#include "session/FrameHistory.hpp"
#include "Error.hpp"
#include "io/FrameImage.hpp"
#include "io/ScratchFile.hpp"
#include <algorithm>
#include <stdexcept>
#include <string_view>

namespace jamscope {

namespace {

/// FNV-1a, 64 bits: catches a record that was overwritten or cut short behind our back.
std::uint64_t checksum(std::string_view bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    return h;
}

} // namespace

FrameHistory::FrameHistory(std::size_t budgetBytes, std::filesystem::path spillFolder)
    : budget_(budgetBytes), folder_(std::move(spillFolder)) {}

FrameHistory::~FrameHistory() = default;

void FrameHistory::append(FramePtr frame) {
    const std::lock_guard<std::mutex> change(change_);
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        const long next = static_cast<long>(spilled_.size() + resident_.size());
        if (!frame || frame->index != next)
            throw std::invalid_argument("FrameHistory::append: expected frame " +
                                        std::to_string(next));
        const std::size_t bytes = frameBytes(*frame);
        resident_.push_back({std::move(frame), bytes});
        residentBytes_ += bytes;
    }
    spillOverBudget();
}

bool FrameHistory::nextSpill(SpillJob& job) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!spillError_.empty() || residentBytes_ <= residentLimit() || resident_.size() <= 1)
        return false;
    job.frame = resident_.front().frame;
    job.offset = spilled_.empty() ? 0 : spilled_.back().offset + spilled_.back().length;
    job.file = file_;
    job.folder = folder_;
    return true;
}

void FrameHistory::spillOverBudget() {
    // The oldest frame stays readable in memory while its record is built and written without
    // the lock; only then does it move to the spilled side. Nothing else changes the history
    // meanwhile (change_ is held).
    SpillJob job;
    while (nextSpill(job)) {
        Record record;
        try {
            if (!job.file) {
                job.file = std::make_shared<ScratchFile>(job.folder, "jamscope-history");
                const std::lock_guard<std::mutex> lock(mutex_);
                file_ = job.file;
            }
            std::function<void(long)> hook;
            {
                const std::lock_guard<std::mutex> lock(mutex_);
                hook = spillHook_;
            }
            if (hook)
                hook(job.frame->index);
            const std::string image = frameImage(*job.frame);
            job.file->write(job.offset, image);
            record = {job.offset, image.size(), checksum(image)};
        } catch (const std::exception& e) {
            const std::lock_guard<std::mutex> lock(mutex_);
            spillError_ = e.what();
            return;
        }
        const std::lock_guard<std::mutex> lock(mutex_);
        spilled_.push_back(record);
        residentBytes_ -= resident_.front().bytes;
        resident_.pop_front();
    }
}

void FrameHistory::truncate(long count) {
    const std::lock_guard<std::mutex> change(change_);
    std::shared_ptr<ScratchFile> file;
    std::uint64_t fileSize = 0;
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        count = std::max(0L, count);
        const long spilled = static_cast<long>(spilled_.size());
        if (count >= spilled + static_cast<long>(resident_.size()))
            return;
        ++generation_;
        cache_.erase(std::remove_if(cache_.begin(), cache_.end(),
                                    [&](const Cached& c) { return c.index >= count; }),
                     cache_.end());
        cacheBytes_ = 0;
        for (const Cached& c : cache_)
            cacheBytes_ += c.bytes;
        const std::size_t keep = static_cast<std::size_t>(std::max(0L, count - spilled));
        while (resident_.size() > keep) {
            residentBytes_ -= resident_.back().bytes;
            resident_.pop_back();
        }
        if (count >= spilled)
            return;
        spilled_.resize(static_cast<std::size_t>(count));
        file = file_;
        fileSize = spilled_.empty() ? 0 : spilled_.back().offset + spilled_.back().length;
    }
    // Best effort: the next spill overwrites the cut records anyway.
    try {
        file->truncate(fileSize);
    } catch (const IoError&) {
    }
}

void FrameHistory::clear() {
    const std::lock_guard<std::mutex> change(change_);
    std::shared_ptr<ScratchFile> file; // removed here, out of the lock (unless a reader has it)
    const std::lock_guard<std::mutex> lock(mutex_);
    ++generation_;
    resident_.clear();
    residentBytes_ = 0;
    cache_.clear();
    cacheBytes_ = 0;
    spilled_.clear();
    file = std::move(file_);
    spillError_.clear();
}

long FrameHistory::size() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<long>(spilled_.size() + resident_.size());
}

FramePtr FrameHistory::at(long index) const {
    for (;;) {
        Record record;
        std::shared_ptr<ScratchFile> file;
        long generation = 0;
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            const long spilled = static_cast<long>(spilled_.size());
            if (index < 0 || index >= spilled + static_cast<long>(resident_.size()))
                return {};
            if (index >= spilled)
                return resident_[static_cast<std::size_t>(index - spilled)].frame;
            const auto hit = std::find_if(cache_.begin(), cache_.end(),
                                          [&](const Cached& c) { return c.index == index; });
            if (hit != cache_.end()) {
                Cached c = *hit;
                cache_.erase(hit);
                cache_.push_back(std::move(c));
                return cache_.back().frame;
            }
            record = spilled_[static_cast<std::size_t>(index)];
            file = file_;
            generation = generation_;
        }
        // Read without the lock. A truncate() meanwhile may have cut this record and a spill
        // overwritten it: then look again.
        FramePtr frame;
        try {
            frame = readBack(*file, record, index);
        } catch (const IoError&) {
            const std::lock_guard<std::mutex> lock(mutex_);
            if (generation_ == generation)
                throw;
            continue;
        }
        const std::lock_guard<std::mutex> lock(mutex_);
        if (generation_ != generation)
            continue;
        remember(index, frame);
        return frame;
    }
}

FramePtr FrameHistory::readBack(const ScratchFile& file, const Record& r, long index) {
    Frame f;
    try {
        const std::string image = file.read(r.offset, r.length);
        if (checksum(image) != r.checksum)
            throw IoError("the record was changed on disk (checksum mismatch)");
        f = readFrameImage(image);
        if (f.index != index)
            throw IoError("the record holds frame " + std::to_string(f.index));
    } catch (const std::exception& e) {
        throw IoError("cannot read frame " + std::to_string(index) + " back from '" +
                      file.path().string() + "': " + e.what());
    }
    return std::make_shared<const Frame>(std::move(f));
}

void FrameHistory::remember(long index, const FramePtr& frame) const {
    const std::size_t bytes = frameBytes(*frame);
    if (bytes > cacheLimit())
        return;
    trimCache(cacheLimit() - bytes);
    while (cache_.size() >= cacheFrames) {
        cacheBytes_ -= cache_.front().bytes;
        cache_.pop_front();
    }
    cache_.push_back({index, frame, bytes});
    cacheBytes_ += bytes;
}

void FrameHistory::trimCache(std::size_t limit) const {
    while (cacheBytes_ > limit) {
        cacheBytes_ -= cache_.front().bytes;
        cache_.pop_front();
    }
}

void FrameHistory::setBudget(std::size_t bytes) {
    const std::lock_guard<std::mutex> change(change_);
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        budget_ = bytes;
        trimCache(cacheLimit());
    }
    spillOverBudget();
}

std::size_t FrameHistory::budget() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return budget_;
}

void FrameHistory::setSpillFolder(std::filesystem::path folder) {
    const std::lock_guard<std::mutex> lock(mutex_);
    folder_ = std::move(folder);
}

std::size_t FrameHistory::memoryBytes() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return residentBytes_ + cacheBytes_;
}

long FrameHistory::spilledCount() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<long>(spilled_.size());
}

std::string FrameHistory::spillError() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return spillError_;
}

std::filesystem::path FrameHistory::spillPath() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return file_ ? file_->path() : std::filesystem::path();
}

void FrameHistory::setSpillHook(std::function<void(long)> hook) {
    const std::lock_guard<std::mutex> lock(mutex_);
    spillHook_ = std::move(hook);
}

} // namespace jamscope
