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
    const std::lock_guard<std::mutex> lock(mutex_);
    const long next = static_cast<long>(spilled_.size() + resident_.size());
    if (!frame || frame->index != next)
        throw std::invalid_argument("FrameHistory::append: expected frame " + std::to_string(next));
    const std::size_t bytes = frameBytes(*frame);
    resident_.push_back({std::move(frame), bytes});
    residentBytes_ += bytes;
    spillOverBudget();
}

void FrameHistory::spillOverBudget() {
    while (residentBytes_ > residentLimit() && resident_.size() > 1 && spillOldest()) {
    }
}

bool FrameHistory::spillOldest() {
    if (!spillError_.empty())
        return false;
    const Resident& oldest = resident_.front();
    try {
        if (!file_)
            file_ = std::make_unique<ScratchFile>(folder_, "jamscope-history");
        const std::string image = frameImage(*oldest.frame);
        const std::uint64_t offset =
            spilled_.empty() ? 0 : spilled_.back().offset + spilled_.back().length;
        file_->write(offset, image);
        spilled_.push_back({offset, image.size(), checksum(image)});
    } catch (const std::exception& e) {
        spillError_ = e.what();
        return false;
    }
    residentBytes_ -= oldest.bytes;
    resident_.pop_front();
    return true;
}

void FrameHistory::truncate(long count) {
    const std::lock_guard<std::mutex> lock(mutex_);
    count = std::max(0L, count);
    const long spilled = static_cast<long>(spilled_.size());
    if (count >= spilled + static_cast<long>(resident_.size()))
        return;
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
    if (count < spilled) {
        spilled_.resize(static_cast<std::size_t>(count));
        // Best effort: the next spill overwrites the cut records anyway.
        try {
            file_->truncate(spilled_.empty() ? 0 : spilled_.back().offset + spilled_.back().length);
        } catch (const IoError&) {
        }
    }
}

void FrameHistory::clear() {
    const std::lock_guard<std::mutex> lock(mutex_);
    resident_.clear();
    residentBytes_ = 0;
    cache_.clear();
    cacheBytes_ = 0;
    spilled_.clear();
    file_.reset();
    spillError_.clear();
}

long FrameHistory::size() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<long>(spilled_.size() + resident_.size());
}

FramePtr FrameHistory::at(long index) const {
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
    FramePtr frame = readBack(index);
    remember(index, frame);
    return frame;
}

FramePtr FrameHistory::readBack(long index) const {
    const Record& r = spilled_[static_cast<std::size_t>(index)];
    Frame f;
    try {
        const std::string image = file_->read(r.offset, r.length);
        if (checksum(image) != r.checksum)
            throw IoError("the record was changed on disk (checksum mismatch)");
        f = readFrameImage(image);
        if (f.index != index)
            throw IoError("the record holds frame " + std::to_string(f.index));
    } catch (const std::exception& e) {
        throw IoError("cannot read frame " + std::to_string(index) + " back from '" +
                      file_->path().string() + "': " + e.what());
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
    const std::lock_guard<std::mutex> lock(mutex_);
    budget_ = bytes;
    trimCache(cacheLimit());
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

} // namespace jamscope
