#pragma once
// H-harmonic balance of the ONERA states of a 2-D section in prescribed periodic motion, by the
// alternating frequency–time method (the wing's AFT, core/aeroelastic/MultiHarmonicResidual.h,
// applied to one station): α = θ − h̄', α' = θ' − h̄'' (2-27e) from the motion's harmonics; the
// lag states C_zγ in closed form per harmonic (2-27c); the stall states C_z2 (2-27d) as mean +
// H harmonics, the equation sampled at N phases with a, r, e at the instantaneous ΔC_L(α(τ))
// (as the time marching does, model.md §11) or frozen, and projected onto the harmonics
// (Galerkin); C_z = s_z α' + k_vz θ'' + C_zγ + C_z2 (2-27a,b). As H grows the loop converges
// to the time-marched settled cycle (SectionTimeMarching.h); at H = 1 with the coefficients
// frozen at the mean ΔC_L it is the thesis' closed forms (SectionHarmonicBalance.h) to the
// sampling's accuracy. docs/validation-aero.md measures both.
#include "core/aero/OneraCoefficients.h"
#include "core/aero/SectionHarmonicBalance.h"
#include "core/aero/SectionMotion.h"
#include "core/aero/SectionTimeMarching.h"
#include "core/aero/StaticCurve.h"

#include <Eigen/Core>
#include <limits>

namespace flutter::aero {

struct SectionAftOptions {
    int harmonics = 3;  // H, 1..kMaxHarmonics
    int samples = 0;    // N ≥ 4H + 1; 0: the power of two ≥ 32H (kinks alias at O(1/N))
    bool stall = true;  // include C_z2 (off: linear ONERA only)
    StallCoefficients coefficients = StallCoefficients::Instantaneous;
    // Frozen only: the ΔC_L at which a, r, e are taken; NaN: the sampled cycle mean of ΔC_L.
    double frozenDCL = std::numeric_limits<double>::quiet_NaN();
    double reynolds = 0;  // selects the stall law (≤ criticalReynolds: low-Re law)
    static constexpr int kMaxHarmonics = 15;
    void validate() const;  // throws InputError naming the field
    int sampleCount() const;
};

// Coefficient vectors: 2H + 1 entries, mean, sin kτ, cos kτ, sin 2kτ, cos 2kτ, ….
struct SectionAftResult {
    int harmonics = 0, samples = 0;
    Eigen::VectorXd alpha;                   // α [rad]
    Eigen::VectorXd lift, moment;            // C_L, C_M (about the quarter chord)
    Eigen::VectorXd liftLag, momentLag;      // C_zγ
    Eigen::VectorXd liftStall, momentStall;  // C_z2
    double meanDCL = 0;                      // sampled cycle mean of ΔC_L
};

SectionAftResult sectionAftHarmonics(const SectionMotion& motion, double k,
                                     const StaticCurveSet& curves, const OneraCoefficients& onera,
                                     const SectionAftOptions& opt = {});

// One cycle of the loop synthesised from the harmonics: n points at kτ = 2π i/n (the phases of
// marchHarmonicLoop's last cycle).
LoopSamples synthesiseLoop(const SectionAftResult& r, int n = 720);

}  // namespace flutter::aero
