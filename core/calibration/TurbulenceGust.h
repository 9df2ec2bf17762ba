#pragma once
// The simulated rig's turbulence: a band-limited random gust angle of attack α_g(t), uniform
// along the span (docs/modal-identification.md, "Simulated turbulence"). Spectral
// representation (Shinozuka & Deodatis 1991, Appl. Mech. Rev. 44(4)): a sum of N cosines
//   α_g(t) = Σ_k σ √(2/N) cos(2π f_k t + φ_k),  f_k = f_lo + (k − 1 + u_k) Δf,  Δf = (f_hi −
//   f_lo)/N,
// with phases φ_k and bin offsets u_k drawn from the seed (the offsets keep the sum from
// repeating after 1/Δf), so the gust is stationary and Gaussian in the limit of many terms, its
// variance σ² (the stated RMS angle squared) spread evenly over [f_lo, f_hi] (a flat, "white in
// band" spectrum: the broadband input an output-only identification assumes) and nothing
// outside it. The sum is evaluated on a grid 20 points per period of f_hi (value and exact
// derivative) and interpolated by cubic Hermite polynomials between grid points: for a band
// limited to f_hi the interpolation error is below 1e-4 σ.
#include "core/aeroelastic/TimeMarching.h"

#include <vector>

namespace flutter::calibration {

struct TurbulenceOptions {
    double rmsAngleRad = 0;  // σ, the RMS gust angle [rad] (> 0 to switch the gust on)
    double minFrequencyHz = 1, maxFrequencyHz = 80;  // the band [Hz]
    int components = 400;                            // N
    unsigned seed = 1;
    void validate() const;  // σ > 0 finite, 0 ≤ f_lo < f_hi, N ≥ 8
};

class TurbulenceGust {
public:
    // The gust over [0, durationS] (a time outside it is clamped to the ends).
    TurbulenceGust(const TurbulenceOptions& options, double durationS);
    aeroelastic::GustSample at(double t) const;  // α_g [rad], dα_g/dt [rad/s]
    // The exact sum at t (the grid's source; for tests).
    aeroelastic::GustSample exact(double t) const;
    aeroelastic::GustSignal signal() const;  // a copy of this gust as a TimeMarchOptions::gust

private:
    std::vector<double> amplitude_, omega_, phase_;
    double dt_ = 0;
    std::vector<double> value_, rate_;
};

}  // namespace flutter::calibration
