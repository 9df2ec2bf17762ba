#pragma once
// A stream of multichannel samples: the one interface the acquisition code depends on.
// Implementations: FileReplaySource and MemoryReplaySource (ReplaySource.h); a hardware
// driver (e.g. Comedi, packaged in Debian as libcomedi) implements the same five calls in its
// own file and nothing else changes. The simulated rig produces a TimeHistory and replays it
// through MemoryReplaySource, whose simulated() is then true.
#include "core/numerics/SolverStatus.h"
#include "core/signal/TimeHistory.h"

#include <cstddef>
#include <string>
#include <vector>

namespace flutter::signal {

struct ChannelInfo {
    std::string name;  // "bending", "torsion", ...
    std::string unit;  // "V", ...
};

struct SampleChunk {
    std::size_t firstFrame = 0;                 // index of the chunk's first frame since start()
    std::vector<std::vector<double>> channels;  // channels[c][i], all the same length
    std::size_t frames() const { return channels.empty() ? 0 : channels.front().size(); }
};

class SampleSource {
public:
    virtual ~SampleSource() = default;
    virtual std::string description() const = 0;  // for logs and the run record
    virtual std::vector<ChannelInfo> channels() const = 0;
    virtual double sampleRateHz() const = 0;
    virtual bool simulated() const { return false; }
    // Begins (or restarts) the stream at frame 0 and clears a previous cancel().
    virtual void start() = 0;
    // Replaces `out` with the next 1..maxFrames frames, blocking until they have been
    // acquired; returns false with an empty chunk at the end of the stream or once cancelled.
    virtual bool readChunk(std::size_t maxFrames, SampleChunk& out) = 0;
    // Thread-safe; a readChunk blocked in another thread returns false promptly.
    virtual void cancel() = 0;
    virtual bool cancelled() const = 0;
};

// Starts the source and records it into a TimeHistory until the end of the stream or
// maxFrames (0 = no limit), chunkFrames at a time. progress(fraction, message) after each
// chunk (fraction = frames/maxFrames, or 0 when unlimited); throws Cancelled when it returns
// false or when the source was cancelled before its end.
TimeHistory recordFromSource(SampleSource& source, std::size_t maxFrames = 0,
                             std::size_t chunkFrames = 1024,
                             const ProgressCallback& progress = nullptr);

}  // namespace flutter::signal
