#pragma once
// Least-squares sine fit of a uniformly sampled record y_n, t_n = n / fs (t = 0 at the first
// sample), with the model (docs/calibration.md, "Reduction")
//   y(t) = C + D (t - T/2) + R sin(omega t + phi)
//        = C + D tc + A cos(omega tc) + B sin(omega tc),   tc = t - T/2, T = (N - 1)/fs,
// fitted in the centred time tc (which decorrelates omega from the phase) by Gauss-Newton on
// (C, D, A, B, omega) with step halving; R = hypot(A, B), and the phase at t = 0 is
//   phi = atan2(A, B) - omega T/2.
// Standard errors from s^2 (J^T J)^-1, s^2 = SSE/(N - 5), propagated to R and phi by their
// gradients. The drift term D is optional (fitDrift = false fits C + A cos + B sin).
#include "core/numerics/SolverStatus.h"

#include <vector>

namespace flutter::signal {

struct SineFitOptions {
    bool fitDrift = true;
    int maxIterations = 50;
    double frequencyTolerance = 1e-12;  // relative change of omega at convergence
};

struct SineFit {
    double frequencyHz = 0, amplitude = 0, phaseRad = 0;  // R and phi of R sin(omega t + phi)
    double offset = 0, drift = 0;                         // C (value at mid-record) and D [unit/s]
    double frequencySE = 0, amplitudeSE = 0, phaseSE = 0;
    double residualRms = 0;  // sqrt(SSE / N)
    SolverStatus status;
};

// Nonlinear fit from an initial frequency (e.g. the interpolated FFT peak).
SineFit fitSine(const std::vector<double>& y, double sampleRateHz, double initialFrequencyHz,
                const SineFitOptions& options = {});
// Linear fit at a fixed frequency (the frequency is not a parameter; frequencySE = 0).
SineFit fitSineAtFrequency(const std::vector<double>& y, double sampleRateHz, double frequencyHz,
                           const SineFitOptions& options = {});

// Wraps an angle to (-pi, pi].
double wrapPhase(double rad);

}  // namespace flutter::signal
