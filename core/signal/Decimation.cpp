#include "core/signal/Decimation.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>

namespace flutter::signal {

namespace {

constexpr double kRollOff = 0.5;
constexpr int kHalfSymbols = 8;

// SRRC impulse response at t = n / D symbol periods (not normalised).
double srrc(double t) {
    const double b = kRollOff, pi = units::kPi;
    if (std::fabs(t) < 1e-12) return 1.0 + b * (4.0 / pi - 1.0);
    if (std::fabs(std::fabs(t) - 1.0 / (4.0 * b)) < 1e-12)
        return b / std::sqrt(2.0) *
               ((1.0 + 2.0 / pi) * std::sin(pi / (4.0 * b)) +
                (1.0 - 2.0 / pi) * std::cos(pi / (4.0 * b)));
    return (std::sin(pi * t * (1.0 - b)) + 4.0 * b * t * std::cos(pi * t * (1.0 + b))) /
           (pi * t * (1.0 - (4.0 * b * t) * (4.0 * b * t)));
}

}  // namespace

int decimationFactor(double sampleRateHz, double maxFrequencyHz) {
    requirePositive("sample rate [Hz]", sampleRateHz);
    if (!(maxFrequencyHz > 0)) return 1;
    const double d = std::floor(sampleRateHz / (4.0 * maxFrequencyHz));
    return d < 1 ? 1 : static_cast<int>(std::min(d, 1e6));
}

std::vector<double> decimationFilter(int factor) {
    if (factor < 1)
        throw InputError("decimation factor", InputError::str(factor), "must be at least 1");
    if (factor == 1) return {1.0};
    const int m = kHalfSymbols * factor;
    std::vector<double> h(std::size_t(2 * m + 1));
    double sum = 0;
    for (int n = -m; n <= m; ++n) sum += h[std::size_t(n + m)] = srrc(double(n) / factor);
    for (double& v : h) v /= sum;
    return h;
}

std::size_t Decimator::outputCount(std::size_t n, int factor) {
    const std::size_t span = factor == 1 ? 1 : std::size_t(2 * kHalfSymbols * factor + 1);
    return n < span ? 0 : (n - span) / std::size_t(factor) + 1;
}

Decimator::Decimator(int factor, std::size_t channels)
    : factor_(factor), halfLength_(factor == 1 ? 0 : kHalfSymbols * factor), channels_(channels),
      taps_(decimationFilter(factor)) {
    if (channels == 0) throw InputError("decimator channels", "0", "need at least one");
    ring_.assign(2 * taps_.size() * channels_, 0.0);
}

bool Decimator::push(const double* frame, std::vector<double>& out) {
    const std::size_t span = taps_.size();
    // Each frame is written twice, span slots apart, so that the last span frames always lie
    // contiguously in ring_ (per channel: channel-major halves).
    const std::size_t slot = received_ % span;
    for (std::size_t c = 0; c < channels_; ++c) {
        double* lane = &ring_[c * 2 * span];
        lane[slot] = lane[slot + span] = frame[c];
    }
    ++received_;
    // The newest frame is input sample received_ - 1; an output is centred M samples earlier,
    // at M + kD, once the whole support has arrived.
    if (received_ < span) return false;
    const std::size_t centre = received_ - 1 - std::size_t(halfLength_);
    if ((centre - std::size_t(halfLength_)) % std::size_t(factor_) != 0) return false;
    out.assign(channels_, 0.0);
    const std::size_t oldest = received_ % span;  // slot of input sample received_ - span
    for (std::size_t c = 0; c < channels_; ++c) {
        const double* x = &ring_[c * 2 * span + oldest];
        double s = 0;
        for (std::size_t j = 0; j < span; ++j) s += taps_[j] * x[j];
        out[c] = s;
    }
    return true;
}

std::vector<std::vector<double>> decimate(const std::vector<std::vector<double>>& channels,
                                          int factor) {
    if (channels.empty()) return {};
    const std::size_t n = channels.front().size(), nc = channels.size();
    const std::vector<double> h = decimationFilter(factor);
    const std::size_t outN = Decimator::outputCount(n, factor);
    std::vector<std::vector<double>> out(nc, std::vector<double>(outN, 0.0));
    for (std::size_t c = 0; c < nc; ++c) {
        const double* x = channels[c].data();
        for (std::size_t k = 0; k < outN; ++k) {
            const double* xs = x + k * std::size_t(factor);  // support starts at kD
            double s = 0;
            for (std::size_t j = 0; j < h.size(); ++j) s += h[j] * xs[j];
            out[c][k] = s;
        }
    }
    return out;
}

}  // namespace flutter::signal
