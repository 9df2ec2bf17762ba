#pragma once
// Anti-alias low-pass and decimation by an integer factor D for the modal identification
// (docs/modal-identification.md, "Decimation"): the modes of interest lie far below the
// recording rate (1st bending ≈ 9 Hz, 1st torsion ≈ 30 Hz at 2 kHz), where the poles of the
// sampled system crowd at z = 1 and the Hankel matrices would need hundreds of block rows.
//
// The filter is a square-root raised cosine (SRRC) of roll-off β = 1/2 with the symbol period
// T = D samples, truncated to |n| ≤ 8D (zero phase, no window) and scaled to unit DC gain:
//   h(t) ∝ [sin(π t(1−β)) + 4β t cos(π t(1+β))] / [π t (1 − (4β t)²)],   t = n/D,
// so that |H(f)|² is a raised cosine about fs'/2 = fs/(2D): flat to (1−β) fs'/2 = fs'/4, zero
// beyond (1+β) fs'/2. |H|² being a Nyquist spectrum, white measurement noise stays white after
// decimation (the filtered noise's correlation vanishes at multiples of D, to ~2e-4 of its
// variance with the truncation), and content above 3 fs'/4 is suppressed by ≥ 34 dB (68 dB in
// the correlations), so nothing aliases into [0, fs'/4]. A linear filter leaves the system's
// poles where they are: z^D per pole of the original rate.
#include <cstddef>
#include <vector>

namespace flutter::signal {

// The factor D ≥ 1 that keeps maxFrequencyHz in the flat band: the largest D with
// fs/D ≥ 4 maxFrequencyHz (1 when maxFrequencyHz ≤ 0 or ≥ fs/4).
int decimationFactor(double sampleRateHz, double maxFrequencyHz);

// The SRRC taps h_{-M..M}, M = 8D (a single tap 1 for D = 1).
std::vector<double> decimationFilter(int factor);

// Streaming filter-and-decimate of several channels. Output k is the filtered value at input
// sample M + kD, produced once input samples up to M + kD + M have arrived (so only outputs
// whose filter support lies wholly inside the record: no start-up transients).
class Decimator {
public:
    Decimator(int factor, std::size_t channels);
    int factor() const { return factor_; }
    int halfLength() const { return halfLength_; }  // M: input samples lost at each end
    // Appends one input frame (one value per channel); returns true and sets `out` (one value
    // per channel) when an output sample is complete.
    bool push(const double* frame, std::vector<double>& out);
    // Number of complete outputs a record of n input samples gives.
    static std::size_t outputCount(std::size_t n, int factor);

private:
    int factor_, halfLength_;
    std::size_t channels_;
    std::vector<double> taps_;
    std::vector<double> ring_;  // per channel the last 2M + 1 frames, each stored twice
    std::size_t received_ = 0;
};

// The whole record at once: out[c] holds outputCount(n, D) samples of channel c.
std::vector<std::vector<double>> decimate(const std::vector<std::vector<double>>& channels,
                                          int factor);

}  // namespace flutter::signal
