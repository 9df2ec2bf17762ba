#pragma once
// Synthetic records of known content for the signal tests.
#include "core/common/Units.h"
#include "core/signal/TimeHistory.h"

#include <cmath>
#include <random>

namespace flutter::test {

struct SineSpec {
    double amplitude = 1, phaseRad = 0, offset = 0, driftPerS = 0, noiseSigma = 0;
};

// y(t) = offset + drift t + amplitude sin(2 pi f t + phase) + N(0, sigma), t = n / fs.
inline std::vector<double> synthSine(std::size_t n, double fs, double f, const SineSpec& s,
                                     std::mt19937& rng) {
    std::normal_distribution<double> noise(0, s.noiseSigma > 0 ? s.noiseSigma : 1.0);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = i / fs;
        y[i] = s.offset + s.driftPerS * t +
               s.amplitude * std::sin(2 * units::kPi * f * t + s.phaseRad) +
               (s.noiseSigma > 0 ? noise(rng) : 0.0);
    }
    return y;
}

// A two-channel record ("bending", "torsion", in V) of n frames at fs: 3 Hz sines with a little
// noise, reproducible (seeded).
inline signal::TimeHistory twoChannelRecord(std::size_t n, double fs, bool simulated = false) {
    std::mt19937 rng(11);
    signal::TimeHistory h;
    h.sampleRateHz = fs;
    h.simulated = simulated;
    h.channels = {{"bending", "V", synthSine(n, fs, 3.0, {1.0, 0.2, 0, 0, 0.01}, rng)},
                  {"torsion", "V", synthSine(n, fs, 3.0, {0.5, 1.2, 0, 0, 0.01}, rng)}};
    return h;
}

}  // namespace flutter::test
