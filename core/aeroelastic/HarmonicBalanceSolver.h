#pragma once
// Newton–Raphson solution of the harmonic-balance limit cycle (model.md §9) and its result:
// converged or why not, iterations, residual, the cycle's tip outputs, and a warning when the
// iteration landed on the far high-speed, low-frequency branch the thesis warns of (§4.5.2).
#include "core/aeroelastic/HarmonicBalanceResidual.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/numerics/NewtonSolver.h"
#include "core/numerics/SolverStatus.h"

#include <optional>
#include <string>

namespace flutter::aeroelastic {

struct Harmonic3 {
    double mean = 0, sin = 0, cos = 0;
    double amplitude() const;
};

// One harmonic h of a tip output: x_sh sin hkτ + x_ch cos hkτ.
struct SinCos {
    double sin = 0, cos = 0;
};

struct LcoPoint {
    HarmonicState state;
    double frequencyHz = 0;
    Harmonic3 tipDeflection,
        tipTwist;  // [m], [rad] (linear twist; atan is not applied to harmonics)
    // Every harmonic h = 1..H of the tip outputs (the first repeats tipX.sin, tipX.cos), and
    // the cycle's peak measures (max + min)/2, (max − min)/2 of the tip twist over one period
    // (the time marching's measureTail; with one harmonic they are the mean and hypot(sin, cos)).
    std::vector<SinCos> tipDeflectionHarmonics, tipTwistHarmonics;
    double tipTwistPeakMean = 0, tipTwistPeakAmplitude = 0;
    SolverStatus status;
    bool farBranch = false;  // see flagFarBranch
    std::string note;
    std::optional<bool> stable;  // from Floquet multipliers when computed
};

// Solves from the guess state (the fixed sine/cosine of the problem override the guess').
LcoPoint solveLco(const HarmonicBalanceProblem& problem, const HarmonicState& guess,
                  const numerics::NewtonOptions& options = {});

// The tip outputs of a harmonic state.
void fillTipOutputs(const AeroelasticModel& model, LcoPoint& p);

// Guess from a U-g flutter point: k, U of the point, the flutter eigenvector scaled so the
// fixed mode's sine equals the amplitude (its phasor −i q_s), and the steady deflection at
// (U, θ_R) as the mean.
HarmonicState guessFromUg(const AeroelasticModel& model, const FlutterPoint& flutter,
                          AmplitudeParameter parameter, double amplitude, double rootAngle);

// Guess from a modal phasor shape X (any scale) at reduced frequency k and speed U: scaled so
// the fixed mode's sine is the amplitude, mean = the steady deflection at (U, θ_R) (zero when
// it does not converge). guessFromUg uses it with the U-g flutter vector.
HarmonicState guessFromShape(const AeroelasticModel& model, const Eigen::VectorXcd& shape, double k,
                             double velocity, AmplitudeParameter parameter, double amplitude,
                             double rootAngle);

// Compares a converged cycle with the U-g flutter points: when its k is below half the nearest
// U-g flutter point's k and its velocity 30% above it, the cycle is on the far high-speed
// low-frequency branch (§4.5.2); the point is flagged and the note says so.
void flagFarBranch(LcoPoint& p, const UgResult& ug);

}  // namespace flutter::aeroelastic
