#pragma once
// A recorded or simulated time history released in real time, as a digitiser releases its
// samples: the frames are handed out in blocks (blockS, like a DAQ's buffer interrupts), and
// a block ending at frame k becomes available when the clock reaches start + k / fs. readChunk
// returns every released frame not yet read (up to maxFrames) and blocks only while none is
// released, so a reader that falls behind catches up in larger chunks — nothing is dropped.
//
// Timing jitter: each readChunk that had to wait measures how late it woke after the release
// time it waited for (the operating system's scheduling latency; pacing() has the figures).
// The clock is injectable (ReplaySource.h's ReplayClock) so that the release schedule itself is
// tested on virtual time; docs/acquisition.md states the jitter on this machine's wall clock.
#include "core/calibration/SimulatedRig.h"
#include "core/signal/ReplaySource.h"

#include <memory>
#include <mutex>

namespace flutter::daq {

struct RealTimeOptions {
    double blockS = 0.01;                        // release granularity [s] (>= one frame)
    std::shared_ptr<signal::ReplayClock> clock;  // null: the wall clock (steady_clock)
};

// Lateness of the waits (wake time - release time) [s], over the readChunk calls that waited.
struct PacingStats {
    std::size_t waits = 0;  // readChunk calls that blocked until a release
    double meanLatenessS = 0, rmsLatenessS = 0, maxLatenessS = 0, minLatenessS = 0;
    double sdLatenessS = 0;  // the jitter: standard deviation of the lateness
    std::size_t chunks = 0;  // chunks handed out
};

class RealTimeSource : public signal::SampleSource {
public:
    RealTimeSource(signal::TimeHistory record, std::string description,
                   RealTimeOptions options = {});

    std::string description() const override;
    std::vector<signal::ChannelInfo> channels() const override;
    double sampleRateHz() const override { return record_.sampleRateHz; }
    bool simulated() const override { return record_.simulated; }
    void start() override;
    bool readChunk(std::size_t maxFrames, signal::SampleChunk& out) override;
    void cancel() override { token_.cancel(); }
    bool cancelled() const override { return token_.cancelled(); }

    std::size_t blockFrames() const { return block_; }
    std::size_t totalFrames() const { return record_.frames(); }
    const signal::TimeHistory& record() const { return record_; }
    PacingStats pacing() const;

private:
    // Frames released by time t (whole blocks; all of them once the last block is due).
    std::size_t releasedAt(double t) const;

    signal::TimeHistory record_;
    std::string description_;
    std::shared_ptr<signal::ReplayClock> clock_;
    std::size_t block_ = 1;
    signal::CancelToken token_;
    double start_ = 0;
    std::size_t next_ = 0;
    bool started_ = false;
    mutable std::mutex statsMutex_;
    PacingStats stats_;
    double sumLate_ = 0, sumLate2_ = 0;
};

// The simulated rig (core/calibration/SimulatedRig.h) as a live instrument: the run's bridge
// outputs (channels "bending", "torsion" [V], simulated = true) synthesised up front for the
// whole duration, then released in real time. An aborted run (static divergence, a response
// that did not converge) ends early, where the rig stopped it.
class SimulatedRigSource : public RealTimeSource {
public:
    SimulatedRigSource(const calibration::ResponseModel& response,
                       const calibration::SimulatedInstrument& instrument,
                       const calibration::RunRigOptions& run, RealTimeOptions options = {});
    // The rig's run record: wind-off zeros before/after, aborted state, the response model.
    const calibration::SimulatedRun& simulatedRun() const { return run_; }

private:
    SimulatedRigSource(calibration::SimulatedRun run, RealTimeOptions options);
    calibration::SimulatedRun run_;
};

}  // namespace flutter::daq
