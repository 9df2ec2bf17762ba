#pragma once
// The start of a constant-root-angle limit-cycle line at the onset where the steady (possibly
// stalled) branch loses stability (model.md §9: the way to the wash-in layups' low-frequency
// bending flutter), made robust against the kinked harmonic-balance residual.
//
// Why a plain Newton start can fail there: with the piecewise-linear ΔC (Appendix C) the
// describing function of a station whose swing is α_v changes from the attached to the stalled
// slope while its mean crosses the break, over a width of only 2α_v. At small amplitude the HB
// residual is therefore kinked in the mean twist; the onset guess (steady mean at the onset)
// lies on one side, the root may lie on the other (W-1520 at θ_R = 1°: mean tip twist 9.7° at
// the onset, 10.35° on the cycle), and the line search stalls at the kink ("no descent").
//
// The remedy, tried in this order until one converges (each a genuine solution of the same
// residual at the requested amplitude; the model is never altered):
//   1. direct: the onset guess at the requested amplitude, with the onset eigenvector and then
//      the U-g flutter vector as the shape;
//   2. amplitude homotopy from above: the same guess at amplitudes A·2^j (j = 1, 2, …, up to a
//      cap: 0.25 c of tip deflection or 5° of tip twist) until one converges — a larger swing
//      crosses the break decisively and smooths the describing function over 2α_v — then
//      continuation down the amplitude to A with the previous cycle as the guess (ratio 2 per
//      step, reduced to √ratio on a failed step, down to 1.01);
//   3. the steady mean on both sides of the break: guesses whose mean is the steady solution at
//      U·(1 ± δ), δ = 1%, 2%, 4%.
// The result says which route reached it. The onset is searched on a 0.05 U_ref grid from
// 0.3 U_ref and refined at 0.01 U_ref in the bracket (U_ref = U_D, or the flutter speed); when
// the coarse sweep finds none, the whole range is swept at 0.01 U_ref.
#include "core/aeroelastic/HarmonicBalanceSolver.h"
#include "core/aeroelastic/SteadyStability.h"

#include <string>

namespace flutter::aeroelastic {

struct OnsetStart {
    LcoPoint point;     // at the requested amplitude; status says whether it converged and why not
    SteadyOnset onset;  // the steady-branch onset found (found = false: no start at all)
    std::string route;  // "direct", "amplitude homotopy from A_big", "steady mean at U x r", or ""
    int attempts = 0;   // Newton solves tried
};

// ug0: the model's U-g result (its divergence speed scales the onset search, 0.3–1.8 U_D, or
// the flutter speed when there is no divergence; its flutter vector is the second shape).
OnsetStart lcoAtSteadyOnset(const AeroelasticModel& model, AmplitudeParameter parameter,
                            double rootAngle, double amplitude, const UgResult& ug0,
                            const numerics::NewtonOptions& newton = {}, const HbSettings& hb = {});

// The same routes from an onset found elsewhere (FirstInstability.h): its speed, frequency and
// eigenvector (onset.found, velocity, frequencyHz, mode). mean: the steady modal amplitudes at
// the onset, the mean of the guesses of routes 1 and 2 and the start of route 3's steady solves
// (empty: each steady mean solved from rest, as lcoAtSteadyOnset does).
OnsetStart lcoFromOnset(const AeroelasticModel& model, AmplitudeParameter parameter,
                        double rootAngle, double amplitude, const SteadyOnset& onset,
                        const UgResult& ug0, const numerics::NewtonOptions& newton = {},
                        const Eigen::VectorXd& mean = {}, const HbSettings& hb = {});

}  // namespace flutter::aeroelastic
