#pragma once
// Synthetic records of known modes for the modal identification tests and benchmark.
//
// Each mode r (natural frequency f_r, damping ratio ζ_r) is the complex first-order process
//   z_{k+1} = μ_r z_k + ε_k,   μ_r = exp(λ_r Δt),   λ_r = −ζ_r ω_r + i ω_r √(1 − ζ_r²),
// ε circular complex Gaussian of variance 1 − |μ_r|² (so E|z|² = 1, started stationary), and
// channel c records y_c = Σ_r a_r Re(φ_cr z_r) + N(0, σ_c²). The sampled process has exactly
// the poles μ_r, and its correlations E[y_{k+i} y_kᵀ] = Σ_r ½ a_r² Re(φ_r φ_rᴴ μ_r^i) are
// exactly modal for i ≥ 0, so the true f and ζ are the λ_r above, at any sampling rate. The
// free decay is y_c(t_k) = Σ_r a_r Re(φ_cr e^{iψ_r} μ_r^k) + N(0, σ_c²).
#include "core/common/Units.h"
#include "core/signal/TimeHistory.h"

#include <complex>
#include <random>
#include <vector>

namespace flutter::test {

struct SyntheticMode {
    double frequencyHz = 0, dampingRatio = 0;
    double amplitude = 1;                     // a_r
    std::vector<std::complex<double>> shape;  // φ_r per channel
};

struct SyntheticRecord {
    double sampleRateHz = 2000, durationS = 10;
    std::vector<SyntheticMode> modes;
    // Noise SD of each channel as a fraction of that channel's noise-free RMS.
    double relativeNoise = 0.1;
    std::vector<std::string> channels{"bending", "torsion"};
};

inline std::complex<double> continuousPole(const SyntheticMode& m) {
    const double w = 2 * units::kPi * m.frequencyHz, z = m.dampingRatio;
    return {-z * w, w * std::sqrt(1 - z * z)};
}

// Noise-free channel RMS of the stationary response: Σ_r ½ a_r² |φ_cr|².
inline double stationaryRms(const SyntheticRecord& s, std::size_t c) {
    double v = 0;
    for (const auto& m : s.modes) v += 0.5 * m.amplitude * m.amplitude * std::norm(m.shape[c]);
    return std::sqrt(v);
}

inline signal::TimeHistory makeHistory(const SyntheticRecord& s,
                                       const std::vector<std::vector<double>>& y) {
    signal::TimeHistory h;
    h.sampleRateHz = s.sampleRateHz;
    h.simulated = true;
    for (std::size_t c = 0; c < s.channels.size(); ++c)
        h.channels.push_back({s.channels[c], "V", y[c]});
    return h;
}

// Turbulence-driven (stationary) record.
inline signal::TimeHistory stationaryRecord(const SyntheticRecord& s, std::mt19937& rng) {
    const std::size_t n = std::size_t(std::llround(s.durationS * s.sampleRateHz));
    const std::size_t l = s.channels.size();
    const double dt = 1.0 / s.sampleRateHz;
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<std::vector<double>> y(l, std::vector<double>(n, 0.0));
    for (const auto& m : s.modes) {
        const std::complex<double> mu = std::exp(continuousPole(m) * dt);
        const double sd = std::sqrt((1 - std::norm(mu)) / 2);
        std::complex<double> z(g(rng) / std::sqrt(2.0), g(rng) / std::sqrt(2.0));
        for (std::size_t k = 0; k < n; ++k) {
            for (std::size_t c = 0; c < l; ++c) y[c][k] += m.amplitude * std::real(m.shape[c] * z);
            z = mu * z + std::complex<double>(sd * g(rng), sd * g(rng));
        }
    }
    for (std::size_t c = 0; c < l; ++c) {
        const double sigma = s.relativeNoise * stationaryRms(s, c);
        for (double& v : y[c]) v += sigma * g(rng);
    }
    return makeHistory(s, y);
}

// Free decay from t = 0, initial phases ψ_r = 0.7 r; the noise is relative to the RMS of the
// first second of the decay.
inline signal::TimeHistory freeDecayRecord(const SyntheticRecord& s, std::mt19937& rng,
                                           double offset = 0.0) {
    const std::size_t n = std::size_t(std::llround(s.durationS * s.sampleRateHz));
    const std::size_t l = s.channels.size();
    const double dt = 1.0 / s.sampleRateHz;
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<std::vector<double>> y(l, std::vector<double>(n, offset));
    for (std::size_t r = 0; r < s.modes.size(); ++r) {
        const auto& m = s.modes[r];
        const std::complex<double> mu = std::exp(continuousPole(m) * dt);
        std::complex<double> z = std::polar(1.0, 0.7 * double(r));
        for (std::size_t k = 0; k < n; ++k, z *= mu)
            for (std::size_t c = 0; c < l; ++c) y[c][k] += m.amplitude * std::real(m.shape[c] * z);
    }
    const std::size_t first = std::min(n, std::size_t(s.sampleRateHz));
    for (std::size_t c = 0; c < l; ++c) {
        double ms = 0;
        for (std::size_t k = 0; k < first; ++k) ms += (y[c][k] - offset) * (y[c][k] - offset);
        const double sigma = s.relativeNoise * std::sqrt(ms / double(first));
        for (double& v : y[c]) v += sigma * g(rng);
    }
    return makeHistory(s, y);
}

// The lab's pair: 1st bending 9.3 Hz (mostly the bending bridge), 1st torsion 30.5 Hz (mostly
// the torsion bridge), complex shapes (non-proportional aerodynamic damping).
inline SyntheticRecord wingPair(double zetaBending, double zetaTorsion, double durationS,
                                double rateHz = 2000, double relativeNoise = 0.1) {
    SyntheticRecord s;
    s.sampleRateHz = rateHz;
    s.durationS = durationS;
    s.relativeNoise = relativeNoise;
    s.modes = {{9.3, zetaBending, 1.0, {{1.0, 0.0}, {0.25, 0.05}}},
               {30.5, zetaTorsion, 0.6, {{-0.3, 0.1}, {1.0, 0.0}}}};
    return s;
}

}  // namespace flutter::test
