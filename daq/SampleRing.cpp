#include "daq/SampleRing.h"

#include "core/common/Error.h"

#include <algorithm>

namespace flutter::daq {

SampleRing::SampleRing(std::size_t channels, std::size_t capacityFrames)
    : channels_(channels), capacity_(capacityFrames) {
    if (channels == 0) throw InputError("ring buffer channels", "0", "must be at least 1");
    if (capacityFrames == 0) throw InputError("ring buffer frames", "0", "must be at least 1");
    data_.assign(channels, std::vector<double>(capacityFrames));
}

std::size_t SampleRing::push(const std::vector<const double*>& data, std::size_t n) {
    if (data.size() != channels_)
        throw InputError("ring buffer push channels", InputError::str(data.size()),
                         "must equal the ring's " + InputError::str(channels_));
    std::size_t kept = 0;
    {
        std::lock_guard<std::mutex> lock(m_);
        kept = std::min(n, capacity_ - size_);
        if (kept > 0) {
            std::size_t slot = (head_ + size_) % capacity_;
            for (std::size_t i = 0; i < kept; ++i, slot = (slot + 1) % capacity_)
                for (std::size_t c = 0; c < channels_; ++c) data_[c][slot] = data[c][i];
            if (!segments_.empty() && !lastPushDropped_)
                segments_.back().frames += kept;
            else
                segments_.push_back({seen_, kept});
            size_ += kept;
            maxFill_ = std::max(maxFill_, size_);
        }
        dropped_ += n - kept;
        seen_ += n;
        if (n > kept)
            lastPushDropped_ = true;
        else if (kept > 0)
            lastPushDropped_ = false;
    }
    if (kept > 0) cv_.notify_all();
    return kept;
}

void SampleRing::finish() {
    {
        std::lock_guard<std::mutex> lock(m_);
        finished_ = true;
    }
    cv_.notify_all();
}

void SampleRing::fail(std::exception_ptr error) {
    {
        std::lock_guard<std::mutex> lock(m_);
        if (!error_) error_ = std::move(error);
        finished_ = true;
    }
    cv_.notify_all();
}

bool SampleRing::pop(std::size_t maxFrames, signal::SampleChunk& out) {
    if (maxFrames == 0) throw InputError("chunk frames", "0", "must be positive");
    out.channels.assign(channels_, {});
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return cancelled_ || size_ > 0 || finished_; });
    if (cancelled_) return false;
    if (size_ == 0) {
        if (error_) std::rethrow_exception(error_);
        return false;
    }
    Segment& seg = segments_.front();
    const std::size_t n = std::min(maxFrames, seg.frames);
    out.firstFrame = static_cast<std::size_t>(seg.firstFrame);
    for (std::size_t c = 0; c < channels_; ++c) {
        out.channels[c].resize(n);
        for (std::size_t i = 0; i < n; ++i) out.channels[c][i] = data_[c][(head_ + i) % capacity_];
    }
    head_ = (head_ + n) % capacity_;
    size_ -= n;
    seg.firstFrame += n;
    seg.frames -= n;
    if (seg.frames == 0) segments_.pop_front();
    return true;
}

void SampleRing::cancel() {
    {
        std::lock_guard<std::mutex> lock(m_);
        cancelled_ = true;
    }
    cv_.notify_all();
}

void SampleRing::reset() {
    std::lock_guard<std::mutex> lock(m_);
    head_ = size_ = maxFill_ = 0;
    segments_.clear();
    seen_ = dropped_ = 0;
    lastPushDropped_ = finished_ = cancelled_ = false;
    error_ = nullptr;
}

std::uint64_t SampleRing::framesSeen() const {
    std::lock_guard<std::mutex> lock(m_);
    return seen_;
}

std::uint64_t SampleRing::droppedFrames() const {
    std::lock_guard<std::mutex> lock(m_);
    return dropped_;
}

std::size_t SampleRing::maxFillFrames() const {
    std::lock_guard<std::mutex> lock(m_);
    return maxFill_;
}

bool SampleRing::cancelled() const {
    std::lock_guard<std::mutex> lock(m_);
    return cancelled_;
}

}  // namespace flutter::daq
