#include "core/calibration/TurbulenceGust.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace flutter::calibration {

void TurbulenceOptions::validate() const {
    requirePositive("turbulence RMS angle", rmsAngleRad);
    requireFinite("turbulence RMS angle", rmsAngleRad);
    if (!(minFrequencyHz >= 0) || !std::isfinite(minFrequencyHz))
        throw InputError("turbulence band lower edge", InputError::str(minFrequencyHz) + " Hz",
                         "must be >= 0");
    if (!(maxFrequencyHz > minFrequencyHz) || !std::isfinite(maxFrequencyHz))
        throw InputError("turbulence band upper edge", InputError::str(maxFrequencyHz) + " Hz",
                         "must exceed the lower edge (" + InputError::str(minFrequencyHz) + " Hz)");
    if (components < 8)
        throw InputError("turbulence components", std::to_string(components), "must be >= 8");
}

TurbulenceGust::TurbulenceGust(const TurbulenceOptions& o, double durationS) {
    o.validate();
    requirePositive("turbulence duration", durationS);
    // Uniform draws in [0, 1) from the raw 64-bit engine (the same on every standard library).
    std::mt19937_64 rng(0x9e3779b97f4a7c15ull ^ o.seed);
    auto uniform = [&] { return double(rng() >> 11) * 0x1.0p-53; };
    const int n = o.components;
    const double df = (o.maxFrequencyHz - o.minFrequencyHz) / n;
    const double a = o.rmsAngleRad * std::sqrt(2.0 / n);
    for (int k = 0; k < n; ++k) {
        amplitude_.push_back(a);
        omega_.push_back(2 * units::kPi * (o.minFrequencyHz + (k + uniform()) * df));
        phase_.push_back(2 * units::kPi * uniform());
    }
    dt_ = 1.0 / (20 * o.maxFrequencyHz);
    const auto points = static_cast<size_t>(std::ceil(durationS / dt_)) + 2;
    value_.resize(points);
    rate_.resize(points);
    for (size_t i = 0; i < points; ++i) {
        const auto g = exact(i * dt_);
        value_[i] = g.alpha;
        rate_[i] = g.rate;
    }
}

aeroelastic::GustSample TurbulenceGust::exact(double t) const {
    aeroelastic::GustSample g;
    for (size_t k = 0; k < omega_.size(); ++k) {
        const double p = omega_[k] * t + phase_[k];
        g.alpha += amplitude_[k] * std::cos(p);
        g.rate -= amplitude_[k] * omega_[k] * std::sin(p);
    }
    return g;
}

aeroelastic::GustSample TurbulenceGust::at(double t) const {
    const double x = std::clamp(t / dt_, 0.0, double(value_.size() - 1) - 1e-9);
    const auto i = static_cast<size_t>(x);
    const double s = x - i, h = dt_;
    // Cubic Hermite on [t_i, t_i+1] from the values and derivatives at both ends.
    const double y0 = value_[i], y1 = value_[i + 1], d0 = rate_[i] * h, d1 = rate_[i + 1] * h;
    const double s2 = s * s, s3 = s2 * s;
    aeroelastic::GustSample g;
    g.alpha = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * d0 + (-2 * s3 + 3 * s2) * y1 +
              (s3 - s2) * d1;
    g.rate = ((6 * s2 - 6 * s) * y0 + (3 * s2 - 4 * s + 1) * d0 + (-6 * s2 + 6 * s) * y1 +
              (3 * s2 - 2 * s) * d1) /
             h;
    return g;
}

aeroelastic::GustSignal TurbulenceGust::signal() const {
    auto self = std::make_shared<const TurbulenceGust>(*this);
    return [self](double t) { return self->at(t); };
}

}  // namespace flutter::calibration
