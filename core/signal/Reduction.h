#pragma once
// Reduction of a wind-tunnel run's time history to the run's fields (docs/calibration.md):
// per channel the mean (less the wind-off zero), and at the oscillation frequency the
// amplitude and phase; the frequency comes from the reference channel: FFT peak (windowed,
// interpolated) -> nonlinear least-squares sine fit (SineFit.h). Each channel's amplitude and
// phase are then fitted at that common frequency, and phases are given relative to the
// reference channel. The run is "unsteady" (oscillating) when any channel's amplitude exceeds
// its stated threshold, otherwise "steady" (a static-deflection point; only the means count).
// Values stay in the channels' recorded units; calibration/StaticCalibration.h converts them.
#include "core/numerics/SolverStatus.h"
#include "core/signal/Spectrum.h"
#include "core/signal/TimeHistory.h"

#include <map>
#include <string>
#include <vector>

namespace flutter::signal {

struct ReductionOptions {
    std::string referenceChannel;    // "" = the first channel
    double amplitudeThreshold = -1;  // required: oscillation threshold (channel units)
    std::map<std::string, double> channelThresholds;  // per-channel overrides
    std::map<std::string, double> windOffZeros;       // per-channel zero subtracted from the mean
    Window window = Window::Hann;
    bool fitDrift = true;
    double minFrequencyHz = 0;  // band searched for the FFT peak
    double maxFrequencyHz = 0;  // <= 0: Nyquist
};

struct ChannelReduction {
    std::string name, unit;
    double mean = 0;                        // record mean
    double zero = 0;                        // wind-off zero subtracted
    double zeroedMean = 0;                  // mean - zero
    double rms = 0;                         // RMS about the mean
    double peakFrequencyHz = 0;             // this channel's own interpolated FFT peak
    double amplitude = 0, amplitudeSE = 0;  // at the common frequency: y ~ R sin(omega t + phi)
    double phaseRad = 0, phaseSE = 0;       // phi at the record's first sample
    double relativePhaseRad = 0;            // phi - phi_ref, in (-pi, pi]: > 0 leads the reference
    double amplitudeRatio = 0;              // amplitude / reference amplitude (NaN if that is 0)
    double residualRms = 0;
    double threshold = 0;
    bool oscillating = false;  // amplitude > threshold
};

struct RunReduction {
    double frequencyHz = 0, frequencySE = 0;  // common oscillation frequency
    int referenceChannel = 0;
    bool steady = true;
    double durationS = 0;
    double cycles = 0;       // frequency * duration
    SolverStatus fitStatus;  // of the reference channel's nonlinear sine fit
    std::vector<ChannelReduction> channels;
    const ChannelReduction* channel(const std::string& name) const;
};

RunReduction reduceTimeHistory(const TimeHistory& h, const ReductionOptions& options);

// Wind-off zeros: the channel means of a wind-off record, keyed by channel name.
std::map<std::string, double> windOffZeros(const TimeHistory& windOff);

}  // namespace flutter::signal
