#pragma once
// What the Live panel holds while it acquires (LivePanel.cpp builds the widgets,
// LiveRecording.cpp runs the acquisition and the recording).
#include "core/signal/SampleSource.h"
#include "daq/Recorder.h"
#include "db/Acquisition.h"

#include <QElapsedTimer>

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
};

}  // namespace flutter::ui
