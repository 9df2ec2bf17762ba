#pragma once
#include "core/aero/OneraCoefficients.h"
#include "core/aero/SectionMotion.h"
#include "core/aero/StallFourier.h"
#include "core/aero/StaticCurve.h"

#include <cmath>
#include <complex>
#include <vector>

namespace flutter::aero {

// C(τ) = mean + s sin kτ + c cos kτ + s2 sin 2kτ + c2 cos 2kτ.
template <class T> struct HarmonicsT {
    T mean = 0, s = 0, c = 0, s2 = 0, c2 = 0;
    T at(double k, double tau) const { return atPhase(k * tau); }
    T atPhase(double phase) const {  // phase = kτ
        return T(mean + s * std::sin(phase) + c * std::cos(phase) + s2 * std::sin(2 * phase) +
                 c2 * std::cos(2 * phase));
    }
};
using Harmonics = HarmonicsT<double>;

struct SectionHarmonicOptions {
    bool stall = true;           // include C_z2 (off: linear ONERA only)
    bool secondHarmonic = true;  // keep the 2k terms of ΔC and C_z2
    double reynolds = 0;         // selects the stall law (≤ criticalReynolds: low-Re law)
};

template <class T> struct SectionHarmonicResultT {
    HarmonicsT<T> lift, moment;              // C_L, C_M (about the quarter chord)
    HarmonicsT<T> liftLinear, momentLinear;  // C_z1 parts (2-65)
    StallHarmonicsT<T> dCL, dCM;             // ΔC harmonics (2-50)–(2-55)
    StallStateT<T> liftStall, momentStall;   // evaluated at the mean ΔC_L (model.md §9)
};
using SectionHarmonicResult = SectionHarmonicResultT<double>;

// The single-lag Theodorsen approximation C_z(k) = (λ + i α_z k)/(λ + i k) (2-34), (2-64a,b);
// for λ = 0 it is α_z at every k (the lag equation degenerates to C_zγ' = α_z(...)').
std::complex<double> oneraLiftDeficiency(const OneraLinear& z, double k);
// Transfer of (2-27d) at frequency ω: C_z2 = H ΔC with H(ω) = −r (1 + i e ω)/(r − ω² + i a ω).
std::complex<double> stallTransfer(const StallState& st, double omega);

// Harmonic balance of the ONERA equations for a section in prescribed motion at reduced
// frequency k (2-62)–(2-70), with phasors X = x_c − i x_s, d/dτ ↔ ik (model.md §1):
//   A = α_c − i α_s (2-42);  C_zγ1 = C_z(k) (a0 A + σ i k Θ)  (≡ (2-63b,c), (2-64));
//   C_z1,1 = C_zγ1 + s i k A − k_v k² Θ (2-65b,c); mean C_z1,0 = a0 α0 (2-63a, 2-65a)
//   (α_z a0 α0 when λ = 0, the k → 0 limit of C_z(k) = α_z; Appendix D has a0M = 0 anyway);
//   C_z2: mean −ΔC_z0 (2-67a), first harmonic H(k)(ΔC_c − iΔC_s) (≡ 2-67b,c, 2-68),
//   second harmonic H(2k)(ΔC_2c − iΔC_2s); stall coefficients at the mean ΔC_L.
// σ_L is `onera.sigmaLift(curves.lift.a0())`; a0M comes from the moment curve.
// This is the per-station evaluation the strip theory calls.
SectionHarmonicResult sectionHarmonics(const SectionMotion& motion, double k,
                                       const StaticCurveSet& curves, const OneraCoefficients& onera,
                                       const SectionHarmonicOptions& opt = {});

// Same, with the ΔC pieces prepared once (the strip theory calls this per station per
// Newton iteration; stallPieces() allocates).
struct PreparedCurves {
    explicit PreparedCurves(const StaticCurveSet& set);
    const StaticCurveSet* set;
    std::vector<PolynomialPiece> lift, moment;
};
SectionHarmonicResult sectionHarmonics(const SectionMotion& motion, double k,
                                       const PreparedCurves& curves, const OneraCoefficients& onera,
                                       const SectionHarmonicOptions& opt = {});
// Differentiable version (T = double or AdScalar): the same equations with the
// motion and k as the scalar type; complex arithmetic in real and imaginary parts. Derivatives
// of the stall part combine those of the ΔC harmonics (StallFourier.h), of the stall-state law
// at the mean ΔC_L (OneraCoefficients.h) and of the transfers H(k) and C(k). Exact except where
// a break sits at a swing extreme (StallFourier.h).
template <class T>
SectionHarmonicResultT<T>
sectionHarmonics(const SectionMotionT<T>& motion, const T& k, const PreparedCurves& curves,
                 const OneraCoefficients& onera, const SectionHarmonicOptions& opt = {});

// One cycle of the loop reconstructed from the harmonics: n points at kτ = 2π i/n.
struct LoopSamples {
    std::vector<double> alpha, cl, cm;  // α [rad]
};
LoopSamples reconstructLoop(const SectionMotion& motion, double k, const SectionHarmonicResult& r,
                            int n = 720);

}  // namespace flutter::aero
