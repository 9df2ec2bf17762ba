#pragma once
// The Live panel's damping estimate of the run being recorded (docs/acquisition.md, "Damping
// estimate and flutter margin"): the frames are fed, as they arrive, to an output-only
// identifier (core/signal/ModalIdentification.h OutputOnlyIdentifier, SSI-cov with a jackknife
// over segments) on a worker thread of its own, never the GUI thread's.
//
// The record is cut into segments of kSegmentS for the jackknife. The first identification is
// made once kSegments of them have arrived (20 s: the length of the demo turbulence series'
// runs, which the series analysis identifies in the same 8 segments of 2.5 s), then again at
// the end of every further segment. On the first 20 s of a run the estimate is therefore the
// series analysis' own (identifyOutputOnly of that record with the same bands).
//
// The bands of the modes are the series analysis' (db/SeriesMargin.h identificationOptions):
// from the model's linearised roots at the run's speed and the series' root angle.
#include "core/aeroelastic/AeroelasticConfig.h"
#include "core/aeroelastic/LinearisedModes.h"
#include "core/laminate/Material.h"
#include "core/signal/ModalIdentification.h"
#include "core/signal/SampleSource.h"
#include "core/structure/Specimen.h"

#include <QString>

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace flutter::ui {

struct LiveModalSetup {
    double sampleRateHz = 0;
    int bendingIndex = 0, torsionIndex = 1;  // of the channels in the chunks appended
    double velocity = 0, rootAngleRad = 0;   // the run's speed [m/s], the series' angle [rad]
    // The model whose roots at `velocity` set the bands (built on the worker thread); without a
    // specimen the estimate says why in `noModel`.
    std::optional<structure::Specimen> specimen;
    laminate::MaterialLibrary materials;
    aeroelastic::AeroelasticConfig config;
    std::string noModel;
    double segmentS = 2.5;  // jackknife segment [s]
    int segments = 8;       // segments before the first identification
};

struct LiveModalSnapshot {
    double receivedS = 0, enoughS = 0;  // record received, record needed for an estimate [s]
    int identifications = 0;            // made so far
    std::string setupError;             // why there are no bands (no estimate at all)
    std::vector<aeroelastic::LinearisedMode> model;     // the model's roots at the run's speed
    std::optional<signal::ModalIdentification> latest;  // the last identification
    double identifiedAtS = 0;                           // the record it analysed [s]
    int identifiedSegments = 0;                         // of segmentS, in that record
};

class LiveModalEstimator {
public:
    explicit LiveModalEstimator(LiveModalSetup setup);
    ~LiveModalEstimator();  // stops the worker (an identification under way is finished)
    LiveModalEstimator(const LiveModalEstimator&) = delete;
    LiveModalEstimator& operator=(const LiveModalEstimator&) = delete;

    void append(signal::SampleChunk chunk);  // queued; returns at once
    LiveModalSnapshot snapshot() const;
    bool idle() const;  // every appended frame processed and no identification under way
    double enoughS() const { return setup_.segmentS * setup_.segments; }

private:
    struct Engine;
    void work();
    void prepare(Engine& e);
    void feed(Engine& e, const signal::SampleChunk& k);

    LiveModalSetup setup_;
    mutable std::mutex m_;
    std::condition_variable wake_;
    std::vector<signal::SampleChunk> queue_;
    bool stop_ = false, busy_ = true;  // busy until the worker has set up its bands
    LiveModalSnapshot snap_;
    std::thread worker_;
};

// The estimate in words: the torsion-like (1T) and bending-like (1B) modes' frequency and
// damping ratio with their intervals, "collecting (x s of y s)" before enough has arrived, or
// "not identified: <reason>".
QString dampingText(const LiveModalSnapshot& s);

}  // namespace flutter::ui
