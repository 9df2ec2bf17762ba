#pragma once
// What the Live panel holds while it acquires (LivePanel.cpp builds the widgets,
// LiveRecording.cpp runs the acquisition and the recording).
#include "core/signal/SampleSource.h"
#include "daq/Recorder.h"
#include "db/Acquisition.h"
#include "ui/live/LiveMargin.h"
#include "ui/live/LiveModalEstimate.h"

#include <QElapsedTimer>
#include <QFutureWatcher>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace flutter::ui {

struct LivePanel::State {
    std::unique_ptr<daq::LiveRecorder> recorder;
    std::vector<signal::ChannelInfo> channels;
    double rateHz = 0;
    bool simulated = false;
    bool starting = false;      // Start is making the source on a worker thread
    double thresholdV = 0.004;  // [V] the simulated rig's 20 output-noise SDs, else its own
    std::optional<db::CalibrationInForce> calibration;  // of the specimen, for the scope
    std::optional<double> zeroBending, zeroTorsion;     // the Zero button's wind-off means
    int bendingIndex = 0, torsionIndex = 1;
    // Recording: chunks handed over by the acquisition thread, written by the GUI thread.
    std::atomic<bool> recording{false};
    std::mutex pendingMutex;
    std::vector<signal::SampleChunk> pending;
    std::unique_ptr<db::RecordingWriter> writer;
    lab::WindTunnelRun run;
    signal::TimeHistory recorded;
    QElapsedTimer sinceReadout;
    // The run's damping estimate (its own worker thread) and the series' onset (a QtConcurrent
    // job with its own connection); `onsetAgain`: a run completed while the job was running.
    std::unique_ptr<LiveModalEstimator> estimator;
    QFutureWatcher<SeriesOnset>* onsetJob = nullptr;
    bool onsetAgain = false;
    std::int64_t onsetSeries = 0;
    std::optional<SeriesOnset> onset;
};

}  // namespace flutter::ui
