#pragma once
// The bounded buffer between an acquisition thread (a driver's callback, which must never
// block: the instrument keeps sampling) and the reader (SampleSource::readChunk). Frames that
// arrive while the buffer is full are dropped and counted, never waited for: a non-zero
// droppedFrames() means the recording has a gap, and the reader sees where — a chunk never
// spans a gap, and SampleChunk::firstFrame counts every frame the device produced, so a jump
// in firstFrame is the gap.
#include "core/signal/SampleSource.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <vector>

namespace flutter::daq {

class SampleRing {
public:
    SampleRing(std::size_t channels, std::size_t capacityFrames);

    // Producer side. Appends n frames (channel c's samples at data[c][0..n)); returns how many
    // were kept (the rest are dropped and counted).
    std::size_t push(const std::vector<const double*>& data, std::size_t n);
    // No more frames will come (end of the stream), or the stream failed: the reader gets the
    // frames still buffered, then false (end) or the exception (failure).
    void finish();
    void fail(std::exception_ptr error);

    // Reader side. Waits until at least one frame is buffered, the stream has ended or
    // cancel() was called; moves up to maxFrames frames (not across a gap) into out.
    // Returns false at the end (buffer drained) or once cancelled; rethrows a failure.
    bool pop(std::size_t maxFrames, signal::SampleChunk& out);
    void cancel();  // thread-safe; a waiting pop returns false at once
    void reset();   // empty, counters zero, not finished, not cancelled

    std::size_t channels() const { return channels_; }
    std::size_t capacityFrames() const { return capacity_; }
    std::uint64_t framesSeen() const;     // every frame pushed, kept or dropped
    std::uint64_t droppedFrames() const;  // frames dropped because the buffer was full
    std::size_t maxFillFrames() const;    // the highest fill level seen (headroom check)
    bool cancelled() const;

private:
    struct Segment {
        std::uint64_t firstFrame;  // device frame index of the segment's first frame
        std::size_t frames;
    };
    const std::size_t channels_, capacity_;
    std::vector<std::vector<double>> data_;  // data_[c] circular, capacity_ long
    std::size_t head_ = 0, size_ = 0;        // oldest frame's slot, frames buffered
    std::deque<Segment> segments_;           // contiguous runs in the buffer, oldest first
    std::uint64_t seen_ = 0, dropped_ = 0;
    std::size_t maxFill_ = 0;
    bool lastPushDropped_ = false, finished_ = false, cancelled_ = false;
    std::exception_ptr error_;
    mutable std::mutex m_;
    std::condition_variable cv_;
};

}  // namespace flutter::daq
