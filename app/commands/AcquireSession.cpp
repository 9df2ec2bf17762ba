#include "app/commands/AcquireSession.h"

#ifdef FLUTTERLAB_HAVE_DAQ

#include "core/common/Error.h"
#include "core/lab/LabVocabulary.h"
#include "daq/SigrokSource.h"

#include <pthread.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace flutter::app {

InterruptWatch::InterruptWatch() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    sigaddset(&set_, SIGUSR1);  // the destructor's wake-up
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
    thread_ = std::thread([this] {
        for (;;) {
            int sig = 0;
            if (sigwait(&set_, &sig) != 0) continue;
            if (done_) return;
            if (sig == SIGUSR1) continue;
            interrupted_ = true;
            std::lock_guard<std::mutex> l(m_);
            if (source_) source_->cancel();
        }
    });
}

InterruptWatch::~InterruptWatch() {
    done_ = true;
    pthread_kill(thread_.native_handle(), SIGUSR1);
    thread_.join();
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

void InterruptWatch::watch(signal::SampleSource* source) {
    std::lock_guard<std::mutex> l(m_);
    source_ = source;
    if (source_ && interrupted_) source_->cancel();
}

void InterruptWatch::recheck() {
    std::lock_guard<std::mutex> l(m_);
    if (source_ && interrupted_) source_->cancel();
}

namespace {

// The mean of each channel over `seconds` of the source (a wind-off zero).
std::vector<double> zeroOf(signal::SampleSource& src, double seconds, InterruptWatch& watch) {
    daq::RecordOptions o;
    o.maxFrames = static_cast<std::size_t>(std::llround(seconds * src.sampleRateHz()));
    o.onStarted = [&] { watch.recheck(); };
    const auto rec = daq::record(src, o);
    std::vector<double> means;
    for (const auto& ch : rec.history.channels)
        means.push_back(ch.samples.empty()
                            ? 0.0
                            : std::accumulate(ch.samples.begin(), ch.samples.end(), 0.0) /
                                  double(ch.samples.size()));
    return means;
}

int channelIndex(const signal::SampleSource& src, const std::string& name) {
    const auto ch = src.channels();
    for (std::size_t i = 0; i < ch.size(); ++i)
        if (ch[i].name == name) return static_cast<int>(i);
    return -1;
}

void setZeros(lab::WindTunnelRun& run, const signal::SampleSource& src,
              const std::vector<double>& z, bool before) {
    const int b = channelIndex(src, "bending"), t = channelIndex(src, "torsion");
    if (z.empty()) return;
    (before ? run.zeroBendingBefore : run.zeroBendingAfter) = z[b];
    (before ? run.zeroTorsionBefore : run.zeroTorsionAfter) = z[t];
}

// The source's channels must be the reduction's bending and torsion, in one output unit.
lab::OutputUnit checkChannels(const signal::SampleSource& src) {
    std::string names, unit;
    for (const auto& ch : src.channels()) {
        names += (names.empty() ? "" : ",") + ch.name;
        if (!unit.empty() && ch.unit != unit)
            throw InputError("channel " + ch.name + " unit", ch.unit, "must be " + unit);
        unit = ch.unit;
    }
    if (channelIndex(src, "bending") < 0 || channelIndex(src, "torsion") < 0)
        throw InputError("recorded channels", names, "must include bending and torsion");
    if (unit == "V") return lab::OutputUnit::Volt;
    if (unit == "mV/V") return lab::OutputUnit::MilliVoltPerVolt;
    throw InputError("channel unit", unit, "must be V or mV/V (a bridge output)");
}

struct Recorded {
    daq::Recording rec;
    std::string failure;
};

// The main record, every chunk written into the run as it arrives; a failure of the source
// keeps what was written and is returned (the run is then marked aborted with it).
Recorded recordInto(db::Connection& c, signal::SampleSource& src, const lab::WindTunnelRun& run,
                    const AcquireRequest& r, InterruptWatch& watch, AcquireResult& out) {
    const double rate = src.sampleRateHz();
    const auto flush = static_cast<std::size_t>(std::max(1.0, std::round(r.flushS * rate)));
    db::RecordingWriter writer(c, run.id, src.channels(), rate, flush);
    daq::RecordOptions o;
    if (r.source.spec.kind != daq::SourceKind::Simulated && r.source.durationS > 0)
        o.maxFrames = static_cast<std::size_t>(std::llround(r.source.durationS * rate));
    o.onChunk = [&](const signal::SampleChunk& k) { writer.append(k); };
    o.onStarted = [&] { watch.recheck(); };
    Recorded d;
    try {
        d.rec = daq::record(src, o);
    } catch (const std::exception& e) {
        d.failure = e.what();
    }
    writer.flush();
    out.frames = writer.frames();
    out.chunks = writer.chunks();
    return d;
}

// The run after the record: interrupted or failed (aborted, kept as recorded), else complete
// and reduced through the calibration in force when there is one.
void finish(db::Connection& c, lab::WindTunnelRun run, const Recorded& d, AcquireResult& out) {
    run.notes = "recorded by flutterlab acquire from " + out.description + ": " +
                std::to_string(out.frames) + " frames at " + InputError::str(out.sampleRateHz) +
                " Hz" +
                (out.gaps ? ", " + std::to_string(out.missingFrames) + " frames missing in " +
                                std::to_string(out.gaps) + " gap(s)"
                          : "");
    const std::string reason = out.interrupted ? "interrupted" : d.failure;
    auto f = db::finishRecordedRun(c, run, d.rec.history, *out.thresholdV, reason);
    out.reduced = std::move(f.reduced);
    out.isReduced = f.isReduced;
    out.notReduced = f.notReduced;
}

}  // namespace

AcquireResult acquire(db::Connection& c, const AcquireRequest& r, InterruptWatch& watch) {
    AcquireResult out;
    auto req = r.source;
    if (req.spec.kind == daq::SourceKind::Sigrok) req.durationS = 0;  // record() counts frames
    auto src = daq::makeSource(req);  // every refusal of the source before anything is written
    const lab::OutputUnit unit = checkChannels(*src);
    out.description = src->description();
    out.sampleRateHz = src->sampleRateHz();
    out.thresholdV = r.threshold > 0 ? r.threshold : kDefaultThresholdV;
    db::RecordedRunSpec spec;
    spec.specimen = r.specimen;
    spec.series = r.series;
    spec.runId = r.runId;
    spec.velocity = r.velocity;
    spec.rootAngleRad = r.rootAngleRad;
    spec.outputUnit = unit;
    spec.simulated = src->simulated();
    auto run = db::beginRecordedRun(c, spec);
    watch.watch(src.get());
    if (const auto* rig = daq::simulatedRunOf(*src)) {  // the rig's own wind-off readings
        run.zeroBendingBefore = rig->run.zeroBendingBefore;
        run.zeroTorsionBefore = rig->run.zeroTorsionBefore;
        run.zeroBendingAfter = rig->run.zeroBendingAfter;
        run.zeroTorsionAfter = rig->run.zeroTorsionAfter;
    }
    Recorded d;
    try {  // a device failing in a zero phase ends the run as one failing in the record
        if (!daq::simulatedRunOf(*src) && r.zeroBeforeS > 0)
            setZeros(run, *src, zeroOf(*src, r.zeroBeforeS, watch), true);
    } catch (const std::exception& e) {
        d.failure = e.what();
    }
    if (!watch.interrupted() && d.failure.empty()) d = recordInto(c, *src, run, r, watch, out);
    out.interrupted = watch.interrupted() || d.rec.interrupted;
    try {
        if (!out.interrupted && d.failure.empty() && r.zeroAfterS > 0 && !daq::simulatedRunOf(*src))
            setZeros(run, *src, zeroOf(*src, r.zeroAfterS, watch), false);
    } catch (const std::exception& e) {
        d.failure = e.what();
    }
    out.interrupted = out.interrupted || watch.interrupted();
    out.gaps = d.rec.gaps;
    out.missingFrames = d.rec.missingFrames;
    out.wallSeconds = d.rec.wallSeconds;
    if (const auto* s = dynamic_cast<const daq::SigrokSource*>(src.get()))
        out.droppedFrames = s->droppedFrames();
    watch.watch(nullptr);
    out.failure = d.failure;
    finish(c, run, d, out);
    return out;
}

}  // namespace flutter::app

#endif
