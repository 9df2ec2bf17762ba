#pragma once
// The model's first instability at a root angle (model.md §11, "first instability"): the
// lowest speed at which the time-marching system linearised about the steady branch connected
// to rest has an eigenvalue with a positive real part.
//
// The steady branch is continued in velocity from rest (from minVelocity, with the previous
// solutions as the guess and the step halved where Newton fails); at each point the eigenvalues
// of the linearisation are those of SteadyLinearisation.h — the structure plus every ONERA state
// of every station. Two ways to follow them:
//   - Tracked (default): the n structural roots of det T(s) = 0, seeded at the first speed from
//     the in-vacuo ±iω_n (or from the previous root angle's roots) and continued point to point
//     by Newton's method, and the sign of det T(0) (a real root crossing zero: divergence of
//     the branch). The first onset is then checked with the dense eigenvalues of the
//     finite-difference Jacobian of the time-marching right-hand side just below it: when
//     another eigenvalue (an aerodynamic-state mode) is already unstable there, the search is
//     repeated with the dense eigenvalues.
//   - Dense: the largest real part of every eigenvalue of that Jacobian at every point (the
//     reference; about 10× slower).
// A crossing between two sweep points is refined until the bracket is at most
// velocityTolerance wide (false position with a check on either side, bisection where the
// set of stalled stations changes inside the bracket). An onset is a Hopf point (a complex
// pair crosses: flutter, with its frequency and eigenvector) or a real root (static divergence
// of the branch). Where a Gauss station crosses a stall break inside the final bracket the
// eigenvalues jump instead of crossing smoothly: the onset is reported as non-smooth, at the
// bracket's middle.
//
// Kinds: divergence (real root); otherwise torsion-like or bending-like by the eigenvector's
// torsion share, Σ_torsion K_ii |Q_i|² / Σ K_ii |Q_i|² ≥ ½ or not (the diagonal strain energy of
// the modal part), reported together with heave/(b·twist) = |tip deflection|/(b |tip twist|).
// On [0₂/90]s: torsion-like (≈ 30 Hz) up to θ_R ≈ 6.5°, bending-like (≈ 9.3 Hz, heave/(b·twist)
// ≈ 25) above.
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/numerics/NewtonSolver.h"
#include "core/numerics/SolverStatus.h"

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

namespace flutter::aeroelastic {

enum class InstabilityKind { BendingLike, TorsionLike, Divergence };
// "bending-like", "torsion-like", "divergence" (the CLI's and the report's words).
std::string toString(InstabilityKind kind);

enum class EigenvalueMethod { Tracked, Dense };

struct InstabilityOnset {
    InstabilityKind kind = InstabilityKind::TorsionLike;
    bool hopf = true;         // a complex pair crosses (flutter); false: a real root (divergence)
    bool smooth = true;       // false: the eigenvalues jump where a station crosses a stall break
    double velocity = 0;      // [m/s], within ± velocityTolerance/2
    double frequencyHz = 0;   // of the crossing pair (0 for divergence)
    double torsionShare = 0;  // of the eigenvector (see above)
    double heaveToTwist = 0;  // |tip deflection| / (b |tip twist|) of the eigenvector
    std::complex<double> eigenvalue;  // at the onset [1/s] (real part ≈ 0 when smooth)
    Eigen::VectorXcd mode;            // modal part of the eigenvector, phasor X = q_c − i q_s
    SteadyPoint steady;               // the steady state on the stable side of the final bracket
    EigenvalueMethod method = EigenvalueMethod::Tracked;  // that found it (Dense: the fallback)
    std::string note;  // how it was found, and why it is non-smooth when it is
};

// The torsion share of a modal phasor X: Σ_torsion K_ii |X_i|² / Σ K_ii |X_i|² (the Ritz modes
// of ψ = η count as torsion); ≥ ½ is torsion-like.
double torsionShare(const AeroelasticModel& model, const Eigen::VectorXcd& X);

struct FirstInstabilityOptions {
    EigenvalueMethod method = EigenvalueMethod::Tracked;
    double velocityTolerance = 0.01;  // final bracket width [m/s]
    // Sweep range [m/s]; 0: from 0.15 U_ref to 1.5 U_max, U_ref (U_max) the lower (higher) of the
    // zero-root-angle U-g flutter and divergence speeds.
    double minVelocity = 0, maxVelocity = 0;
    double velocityStep = 0;  // coarse sweep step [m/s]; 0: 0.04 U_ref
    // Continue past the first instability to the first crossing of every tracked root and of
    // det T(0) (the onsets of the other branches); off: stop at the first instability.
    bool allOnsets = false;
    bool verify = true;              // the dense check of the first onset (Tracked only)
    numerics::NewtonOptions newton;  // the steady solves
    UgOptions ug;
    void validate() const;
};

struct FirstInstabilityResult {
    double rootAngle = 0;
    // converged: an onset was found; NoSolution: the branch is stable up to maxVelocity (or up
    // to where its continuation ends, said in reason).
    SolverStatus status;
    std::vector<InstabilityOnset> onsets;  // ascending in speed; front() is the first instability
    double sweptTo = 0;                    // highest speed of the steady branch examined [m/s]
    int evaluations = 0;                   // steady points linearised
    const InstabilityOnset* first() const { return onsets.empty() ? nullptr : &onsets.front(); }
};

// ug0: the model's zero-root-angle U-g result (sets the default range).
FirstInstabilityResult firstInstability(const AeroelasticModel& model, double rootAngle,
                                        const UgResult& ug0,
                                        const FirstInstabilityOptions& options = {},
                                        const ProgressCallback& progress = {});

// The first instability over root angles, the tracked roots at the first speed continued from
// one angle to the next (the next angle's seed) instead of searched afresh.
struct FirstInstabilityBoundary {
    SolverStatus status;  // converged = an onset at every angle
    std::vector<FirstInstabilityResult> points;
    UgResult ug;
};
FirstInstabilityBoundary firstInstabilityBoundary(const AeroelasticModel& model,
                                                  const std::vector<double>& rootAngles,
                                                  const FirstInstabilityOptions& options = {},
                                                  const ProgressCallback& progress = {});

}  // namespace flutter::aeroelastic
