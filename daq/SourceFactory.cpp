#include "daq/SourceFactory.h"

#include "core/common/Error.h"
#include "core/signal/ReplaySource.h"
#include "daq/RealTimeSource.h"
#include "daq/SigrokSource.h"

namespace flutter::daq {

namespace {
std::unique_ptr<signal::SampleSource> sigrokSource(const SourceRequest& r) {
    SigrokSourceOptions o;
    o.device = r.spec.device;
    o.sampleRateHz = r.sampleRateHz;
    o.durationS = r.durationS;
    o.channels = r.map;
    if (o.channels.empty()) {
        const auto found = scanSigrok(o.device);
        if (found.empty())
            throw SigrokError("finding a device with " + o.device,
                              "the " + o.device.substr(0, o.device.find(':')) +
                                  " driver found none");
        o.channels = defaultChannelMap(found.front());
    }
    return std::make_unique<SigrokSource>(std::move(o));
}

std::unique_ptr<signal::SampleSource> rigSource(const SourceRequest& r) {
    if (!r.rig)
        throw InputError("source", "simulated", "needs the specimen's simulated rig (a database)");
    auto run = r.rig->run;
    if (r.sampleRateHz > 0) run.sampleRateHz = r.sampleRateHz;
    if (r.durationS > 0) run.durationS = r.durationS;
    requirePositive("simulated rig sample rate [Hz]", run.sampleRateHz);
    requirePositive("simulated rig duration [s]", run.durationS);
    return std::make_unique<SimulatedRigSource>(r.rig->response, r.rig->instrument, run);
}
}  // namespace

std::unique_ptr<signal::SampleSource> makeSource(const SourceRequest& r) {
    if (r.spec.kind != SourceKind::Sigrok && !r.map.empty())
        throw InputError("channel map", channelMapText(r.map),
                         "only a sigrok device's channels are mapped; source " + r.spec.text() +
                             " names its own (bending, torsion)");
    switch (r.spec.kind) {
    case SourceKind::Simulated: return rigSource(r);
    case SourceKind::File:
        if (r.sampleRateHz > 0)
            throw InputError("sample rate [Hz]", InputError::str(r.sampleRateHz),
                             "a file's rate is its own (source " + r.spec.text() + ")");
        return std::make_unique<signal::FileReplaySource>(r.spec.path,
                                                          signal::ReplayPacing::RealTime);
    default: return sigrokSource(r);
    }
}

const calibration::SimulatedRun* simulatedRunOf(const signal::SampleSource& source) {
    const auto* rig = dynamic_cast<const SimulatedRigSource*>(&source);
    return rig ? &rig->simulatedRun() : nullptr;
}

}  // namespace flutter::daq
