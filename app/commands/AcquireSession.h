#pragma once
// `flutterlab acquire` (docs/cli.md, "acquire"; docs/acquisition.md): one recorded run, from the
// choice of source to the reduced run. The command parses the words, AcquireSession does the
// work, so the order is one place: every refusal of the source before anything is written; the
// run stored `running` (a new one, or the given one); wind-off zeros; the record written chunk
// by chunk into the run's time histories; then the run completed and reduced through the
// calibration in force, or, stopped by Ctrl+C, kept as recorded and marked interrupted.
#include "core/signal/SampleSource.h"
#include "db/Acquisition.h"
#include "db/Connection.h"

#ifdef FLUTTERLAB_HAVE_DAQ
#include "daq/Recorder.h"
#include "daq/SourceFactory.h"
#endif

#include <atomic>
#include <csignal>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace flutter::app {

#ifdef FLUTTERLAB_HAVE_DAQ

struct AcquireRequest {
    daq::SourceRequest source;
    std::string specimen, series;  // series "" = the default name
    std::int64_t runId = 0;        // 0 = a new run
    double velocity = 0, rootAngleRad = 0;
    double zeroBeforeS = 0, zeroAfterS = 0;
    double threshold = -1;  // <= 0: kDefaultThresholdV
    double flushS = 0.5;    // a chunk is written at least every flushS of data
};

// The steady/unsteady amplitude threshold of a recorded run when none is given [output units]:
// the simulated rig's 20 output-noise standard deviations (4 mV).
inline constexpr double kDefaultThresholdV = 0.004;

// Ctrl+C (SIGINT) and SIGTERM while recording: blocked in every thread from construction on and
// taken by a thread of its own (sigwait), which cancels the source being recorded
// (SampleSource::cancel is thread-safe, not async-signal-safe). Construct it before any
// other thread exists (libsigrok's), so that none of them receives the signal.
class InterruptWatch {
public:
    InterruptWatch();
    ~InterruptWatch();
    void watch(signal::SampleSource* source);  // cancels it at once when already interrupted
    void recheck();                            // after source.start(): start() clears a cancel
    bool interrupted() const { return interrupted_; }

private:
    sigset_t set_{}, old_{};
    std::thread thread_;
    std::atomic<bool> interrupted_{false}, done_{false};
    std::mutex m_;
    signal::SampleSource* source_ = nullptr;
};

struct AcquireResult {
    db::ReducedRun reduced;  // reduced.run is the stored run (reduction empty when not reduced)
    bool isReduced = false, interrupted = false;
    std::string notReduced;  // why the run was not converted through a calibration
    std::string failure;     // the error that ended the recording ("" = none)
    std::string description;
    std::int64_t frames = 0, chunks = 0;
    std::uint64_t gaps = 0, missingFrames = 0, droppedFrames = 0;
    double wallSeconds = 0, sampleRateHz = 0;
    std::optional<double> thresholdV;
};

AcquireResult acquire(db::Connection& c, const AcquireRequest& r, InterruptWatch& watch);

#endif

}  // namespace flutter::app
