#include "core/signal/Reduction.h"

#include "core/common/Error.h"
#include "core/signal/SineFit.h"

#include <cmath>
#include <limits>

namespace flutter::signal {

const ChannelReduction* RunReduction::channel(const std::string& name) const {
    for (const auto& c : channels)
        if (c.name == name) return &c;
    return nullptr;
}

std::map<std::string, double> windOffZeros(const TimeHistory& h) {
    h.validate();
    std::map<std::string, double> z;
    for (const auto& c : h.channels) {
        double s = 0;
        for (double v : c.samples) s += v;
        z[c.name] = c.samples.empty() ? 0.0 : s / c.samples.size();
    }
    return z;
}

namespace {

// Checks the options against the record; returns the reference channel's index.
int checkReductionInput(const TimeHistory& h, const ReductionOptions& o) {
    if (!(o.amplitudeThreshold >= 0) || !std::isfinite(o.amplitudeThreshold))
        throw InputError("amplitude threshold", InputError::str(o.amplitudeThreshold),
                         "must be stated (a finite value >= 0, in the channels' units)");
    for (const auto& [name, v] : o.channelThresholds) {
        if (h.channelIndex(name) < 0)
            throw InputError("amplitude threshold channel", name, "is not in the record");
        if (!(v >= 0) || !std::isfinite(v))
            throw InputError("amplitude threshold " + name, InputError::str(v),
                             "must be finite and >= 0");
    }
    for (const auto& [name, v] : o.windOffZeros) {
        if (h.channelIndex(name) < 0)
            throw InputError("wind-off zero channel", name, "is not in the record");
        requireFinite("wind-off zero " + name, v);
    }
    if (h.frames() < 16)
        throw InputError("time history length", InputError::str(h.frames()),
                         "needs at least 16 samples");
    const int ref = o.referenceChannel.empty() ? 0 : h.channelIndex(o.referenceChannel);
    if (ref < 0) throw InputError("reference channel", o.referenceChannel, "is not in the record");
    return ref;
}

// The common frequency from the reference channel: the sine fit started at the FFT peak, or the
// peak itself (resolution-limited) when the fit fails or moves away from it. Returns the
// reference channel's fit at that frequency.
SineFit fitReferenceFrequency(const TimeHistory& h, const ReductionOptions& o,
                              const SineFitOptions& so, RunReduction& r) {
    const double fs = h.sampleRateHz;
    const auto& yref = h.channels[r.referenceChannel].samples;
    const SpectralPeak peak =
        findSpectralPeak(yref, fs, o.window, o.minFrequencyHz, o.maxFrequencyHz);
    SineFit refFit = fitSine(yref, fs, peak.frequencyHz, so);
    r.fitStatus = refFit.status;
    // A fit that wandered more than two bins from the peak found a different minimum: keep the
    // peak frequency and say so.
    const double bin = fs / yref.size();
    if (!refFit.status.converged || std::fabs(refFit.frequencyHz - peak.frequencyHz) > 2 * bin) {
        r.fitStatus.converged = false;
        if (refFit.status.converged)
            r.fitStatus.stop(SolverReason::WrongBranch,
                             "sine fit moved more than two bins from the FFT peak");
        refFit = fitSineAtFrequency(yref, fs, peak.frequencyHz, so);
        r.frequencyHz = peak.frequencyHz;
        r.frequencySE = bin;  // resolution-limited
    } else {
        r.frequencyHz = refFit.frequencyHz;
        r.frequencySE = refFit.frequencySE;
    }
    return refFit;
}

// One channel: mean, RMS, wind-off zero, own spectral peak, and the sine fit f at the common
// frequency against its amplitude threshold.
ChannelReduction reduceChannel(const Channel& ch, double fs, const SineFit& f,
                               const ReductionOptions& o) {
    ChannelReduction cr;
    cr.name = ch.name;
    cr.unit = ch.unit;
    double s = 0;
    for (double v : ch.samples) s += v;
    cr.mean = s / ch.samples.size();
    double ss = 0;
    for (double v : ch.samples) ss += (v - cr.mean) * (v - cr.mean);
    cr.rms = std::sqrt(ss / ch.samples.size());
    auto z = o.windOffZeros.find(ch.name);
    cr.zero = z == o.windOffZeros.end() ? 0.0 : z->second;
    cr.zeroedMean = cr.mean - cr.zero;
    cr.peakFrequencyHz =
        findSpectralPeak(ch.samples, fs, o.window, o.minFrequencyHz, o.maxFrequencyHz).frequencyHz;
    cr.amplitude = f.amplitude;
    cr.amplitudeSE = f.amplitudeSE;
    cr.phaseRad = f.phaseRad;
    cr.phaseSE = f.phaseSE;
    cr.residualRms = f.residualRms;
    auto t = o.channelThresholds.find(ch.name);
    cr.threshold = t == o.channelThresholds.end() ? o.amplitudeThreshold : t->second;
    cr.oscillating = cr.amplitude > cr.threshold;
    return cr;
}

}  // namespace

RunReduction reduceTimeHistory(const TimeHistory& h, const ReductionOptions& o) {
    h.validate();
    const int ref = checkReductionInput(h, o);

    RunReduction r;
    r.referenceChannel = ref;
    r.durationS = h.durationS();
    const double fs = h.sampleRateHz;
    SineFitOptions so;
    so.fitDrift = o.fitDrift;

    const SineFit refFit = fitReferenceFrequency(h, o, so, r);
    r.cycles = r.frequencyHz * r.durationS;
    if (r.cycles < 2 && r.fitStatus.converged)
        r.fitStatus.reason += "; fewer than two cycles in the record";

    for (std::size_t c = 0; c < h.channels.size(); ++c) {
        const Channel& ch = h.channels[c];
        const SineFit f = static_cast<int>(c) == ref
                              ? refFit
                              : fitSineAtFrequency(ch.samples, fs, r.frequencyHz, so);
        r.channels.push_back(reduceChannel(ch, fs, f, o));
        if (r.channels.back().oscillating) r.steady = false;
    }
    const double refPhase = r.channels[ref].phaseRad;
    const double refAmplitude = r.channels[ref].amplitude;
    for (auto& cr : r.channels) {
        cr.relativePhaseRad = wrapPhase(cr.phaseRad - refPhase);
        cr.amplitudeRatio = refAmplitude > 0 ? cr.amplitude / refAmplitude
                                             : std::numeric_limits<double>::quiet_NaN();
    }
    return r;
}

}  // namespace flutter::signal
