#pragma once
// Replay of recorded time histories as a SampleSource: from a CSV file (streamed, never
// loaded whole) or from memory (e.g. a simulated-rig record), either as fast as possible or
// paced in real time (a chunk ending at frame k is delivered at start + k/fs, as a digitiser
// would deliver it). The clock is injectable so that pacing is tested without timing.
#include "core/io/TimeHistoryCsv.h"
#include "core/signal/SampleSource.h"

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>

namespace flutter::signal {

enum class ReplayPacing { AsFastAsPossible, RealTime };

// A cancellation flag that also wakes a waiting thread.
class CancelToken {
public:
    void cancel();
    void reset();
    bool cancelled() const { return flag_.load(); }
    // Waits until `deadline` on the steady clock; false if cancelled before or meanwhile.
    bool waitUntil(std::chrono::steady_clock::time_point deadline);

private:
    std::atomic<bool> flag_{false};
    std::mutex m_;
    std::condition_variable cv_;
};

class ReplayClock {
public:
    virtual ~ReplayClock() = default;
    virtual double now() = 0;  // seconds, arbitrary origin
    // Blocks until now() >= t; false when cancelled first.
    virtual bool waitUntil(double t, CancelToken& token) = 0;
};
// The wall clock (std::chrono::steady_clock).
std::shared_ptr<ReplayClock> steadyReplayClock();

// Shared pacing and cancellation; subclasses supply the frames.
class ReplaySource : public SampleSource {
public:
    void start() override;
    bool readChunk(std::size_t maxFrames, SampleChunk& out) override;
    void cancel() override { token_.cancel(); }
    bool cancelled() const override { return token_.cancelled(); }
    ReplayPacing pacing() const { return pacing_; }

protected:
    ReplaySource(ReplayPacing pacing, std::shared_ptr<ReplayClock> clock);
    virtual void rewind() = 0;
    // Appends up to maxFrames frames to out[c]; returns how many (0 at the end).
    virtual std::size_t fetch(std::size_t maxFrames, std::vector<std::vector<double>>& out) = 0;
    std::string pacingName() const;

private:
    ReplayPacing pacing_;
    std::shared_ptr<ReplayClock> clock_;
    CancelToken token_;
    double startTime_ = 0;
    std::size_t next_ = 0;
    bool started_ = false;
};

class FileReplaySource : public ReplaySource {
public:
    explicit FileReplaySource(std::string path,
                              ReplayPacing pacing = ReplayPacing::AsFastAsPossible,
                              TimeHistoryCsvOptions options = {},
                              std::shared_ptr<ReplayClock> clock = nullptr);
    std::string description() const override;
    std::vector<ChannelInfo> channels() const override;
    double sampleRateHz() const override;
    bool simulated() const override;

protected:
    void rewind() override;
    std::size_t fetch(std::size_t maxFrames, std::vector<std::vector<double>>& out) override;

private:
    std::string path_;
    TimeHistoryCsvOptions options_;
    std::unique_ptr<TimeHistoryCsvReader> reader_;
};

class MemoryReplaySource : public ReplaySource {
public:
    explicit MemoryReplaySource(TimeHistory record,
                                ReplayPacing pacing = ReplayPacing::AsFastAsPossible,
                                std::shared_ptr<ReplayClock> clock = nullptr);
    std::string description() const override;
    std::vector<ChannelInfo> channels() const override;
    double sampleRateHz() const override { return record_.sampleRateHz; }
    bool simulated() const override { return record_.simulated; }

protected:
    void rewind() override { pos_ = 0; }
    std::size_t fetch(std::size_t maxFrames, std::vector<std::vector<double>>& out) override;

private:
    TimeHistory record_;
    std::size_t pos_ = 0;
};

}  // namespace flutter::signal
