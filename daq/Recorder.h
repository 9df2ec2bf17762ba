#pragma once
// Recording a SampleSource for `flutterlab acquire` and the Live panel. Unlike
// signal::recordFromSource (which throws Cancelled and keeps nothing), record() keeps what
// arrived before a cancel (Ctrl+C, the Stop button) and says so (interrupted), hands every
// chunk to a sink as it arrives (the chunked storage writes it inside the run's lifetime; the
// scope shows it), and accounts for gaps (a chunk whose firstFrame jumps: frames dropped by a
// full ring buffer in between).
//
// LiveRecorder runs record() on its own thread and keeps the last few seconds per channel for
// a scope that repaints at its own pace (window(), cheap, never blocks the acquisition for
// longer than a copy).
#include "core/signal/SampleSource.h"

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace flutter::daq {

struct RecordOptions {
    std::size_t maxFrames = 0;  // 0: until the source ends or is cancelled
    std::size_t chunkFrames = 4096;
    // Each chunk as it arrives (the storage writes it, the scope shows it); an exception
    // from it ends the recording and propagates.
    std::function<void(const signal::SampleChunk&)> onChunk = nullptr;
    bool keepHistory = true;  // false: chunks go to onChunk only (history keeps no samples)
    // Called right after source.start(): start() clears an earlier cancel(), so a stop asked
    // for before it (Ctrl+C, the Stop button) must be asked again here.
    std::function<void()> onStarted = nullptr;
};

struct Recording {
    signal::TimeHistory history;  // channels, rate, simulated flag and notes of the source
    bool interrupted = false;     // cancelled before the end: history holds what came before
    std::uint64_t frames = 0;     // frames recorded
    std::uint64_t gaps = 0;       // places where frames are missing
    std::uint64_t missingFrames = 0;
    double wallSeconds = 0;  // time from start() to the end of the recording
};

// Starts the source and records it. Errors of the source or the sink propagate (the chunks
// before them have been handed to onChunk).
Recording record(signal::SampleSource& source, const RecordOptions& options = {});

// The scope's view: the last `seconds` of every channel (oldest first) and the counters.
struct ScopeWindow {
    double sampleRateHz = 0;
    std::uint64_t firstFrame = 0;  // frame index of samples[c][0]
    std::vector<std::vector<double>> samples;
    std::uint64_t frames = 0, missingFrames = 0;
    bool running = false;
};

class LiveRecorder {
public:
    // Takes the source (constructed, not started) and records it on its own thread.
    LiveRecorder(std::unique_ptr<signal::SampleSource> source, RecordOptions options,
                 double windowSeconds = 10.0);
    ~LiveRecorder();  // stops and joins
    void start();     // once
    void stop();      // cancel the source; the recording ends as interrupted (keeps its data)
    bool running() const { return running_; }
    bool finished() const { return finished_; }
    ScopeWindow window() const;
    // The newest `seconds` (at most the window) as a time history with the source's channel
    // names, units and simulated flag: what the live readouts reduce about once a second
    // (signal::reduceTimeHistory).
    signal::TimeHistory recent(double seconds) const;
    // After the end (waits for it): the recording, or rethrows the error that ended it.
    Recording result();
    signal::SampleSource& source() { return *source_; }

private:
    void append(const signal::SampleChunk& chunk);

    std::unique_ptr<signal::SampleSource> source_;
    std::vector<signal::ChannelInfo> channels_;
    RecordOptions options_;
    std::size_t windowFrames_;
    std::thread thread_;
    std::atomic<bool> running_{false}, finished_{false}, stopRequested_{false};
    mutable std::mutex m_;
    std::vector<std::vector<double>> window_;  // circular, windowFrames_ long per channel
    std::uint64_t frames_ = 0, missing_ = 0, nextFrame_ = 0;
    Recording result_;
    std::exception_ptr error_;
};

}  // namespace flutter::daq
