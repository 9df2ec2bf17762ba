#pragma once
// One place that turns the words of `flutterlab acquire` and of the Live panel (SourceSpec, the
// channel map, the rate and the duration) into a constructed SampleSource, so that the CLI and
// the GUI record alike. The simulated rig needs what only the database knows (the specimen's
// response model and instrument): the caller passes them in (db::rigSource), daq stays
// independent of db.
#include "core/calibration/SimulatedRig.h"
#include "core/signal/SampleSource.h"
#include "daq/SourceSpec.h"

#include <memory>
#include <optional>
#include <vector>

namespace flutter::daq {

// The simulated rig of a specimen at one run's conditions.
struct RigInputs {
    calibration::ResponseModel response;
    calibration::SimulatedInstrument instrument;
    calibration::RunRigOptions run;  // velocity, root angle, duration, rate, seed
};

struct SourceRequest {
    SourceSpec spec;
    std::vector<ChannelMapping> map;  // sigrok only; empty = defaultChannelMap
    double sampleRateHz = 0;          // sigrok: 0 = the device's own; simulated: required
    double durationS = 0;             // > 0: the stream ends after it (the file: its length)
    std::optional<RigInputs> rig;     // required for SourceKind::Simulated
};

// Constructs (does not start) the source; every refusal (InputError, SigrokError) before
// anything is recorded: a map or rate given to a source that has none of its own, a missing
// rig, and everything SigrokSource and FileReplaySource refuse.
std::unique_ptr<signal::SampleSource> makeSource(const SourceRequest& request);

// The rig's own run record when `source` is a SimulatedRigSource (its wind-off zeros), else
// nullptr.
const calibration::SimulatedRun* simulatedRunOf(const signal::SampleSource& source);

}  // namespace flutter::daq
