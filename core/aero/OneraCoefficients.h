#pragma once
#include "core/aero/AutoDiff.h"

#include <string>
#include <vector>

namespace flutter::aero {

enum class Coefficient { Lift, Moment };

// The linear part of the ONERA equations for one coefficient z (2-27b), (2-27c):
// C_z1 = s α' + k_v θ'' + C_zγ;  C_zγ' + λ C_zγ = λ (a0 α + σ θ') + α_z (a0 α' + σ θ'').
// a0 comes from the static curve in use, not from here.
struct OneraLinear {
    double s = 0, kv = 0, lambda = 0, alpha = 0, sigma = 0;
};

// Stall-state law (Appendix D): a = a0 + a2 ΔC_L², √r = r0 + r2 ΔC_L², e = e0 + e2 ΔC_L².
struct StallLaw {
    double a0 = 0, a2 = 0, r0 = 0, r2 = 0, e0 = 0, e2 = 0;
};

// The stall-state coefficients of (2-27d): C2'' + a C2' + r C2 = −r [ΔC + e dΔC/dτ],
// a = 2 d w, r = w² (1 + d²); d = a/√(4r − a²), w = a/(2d) (underdamped when 4r > a²).
// Templated on the scalar (double or AdScalar) so that the harmonic-balance
// Jacobian can differentiate through the law (a, r, e are polynomials in ΔC_L; d, w as above).
template <class T> struct StallStateT { T a = 0, r = 0, e = 0, d = 0, w = 0; };
using StallState = StallStateT<double>;
StallState stallStateFrom(const StallLaw& law, double dCL);
template <class T> StallStateT<T> stallStateFrom(const StallLaw& law, const T& dCL);

// Where an identified coefficient set comes from: the frames it was fitted to and the flow
// conditions they span (reduced frequency k = ωb/U). Built-in sets state none (known = false).
struct OneraProvenance {
    bool known = false;
    std::vector<std::string> frames;
    double machMin = 0, machMax = 0;
    double kMin = 0, kMax = 0;
};

struct OneraCoefficients {
    std::string name;
    std::string description;
    OneraLinear lift, moment;
    // Laws for Re ≤ criticalReynolds (low) and above (high), per coefficient. Appendix D uses
    // the lift's law for the moment too; an identified set may fit its own moment law.
    StallLaw liftLowRe, liftHighRe, momentLowRe, momentHighRe;
    double criticalReynolds = 340000;
    // If > 0, σ_L follows the static curve's a0L (Appendix D: σ_L = a0L); callers use
    // `sigmaLift(a0L)`. An identified set stores σ_L itself (sigmaLiftFollowsA0 = false).
    bool sigmaLiftFollowsA0 = true;
    OneraProvenance provenance;  // the frames an identified set was fitted to

    const OneraLinear& linear(Coefficient z) const {
        return z == Coefficient::Lift ? lift : moment;
    }
    double sigmaLift(double a0L) const { return sigmaLiftFollowsA0 ? a0L : lift.sigma; }
    const StallLaw& law(double reynolds, Coefficient z = Coefficient::Lift) const;
    // Stall-state coefficients from the lift deviation ΔC_L (both coefficients use ΔC_L).
    StallState stallState(double dCL, double reynolds, Coefficient z = Coefficient::Lift) const;
};

// Dunn (1989) Appendix D / model.md §6: s_L = 0.09 /deg (in /rad), k_vL = π/2, λ_L = 0.15,
// α_L = 0.55, σ_L = a0L; s_M = −π/4, k_vM = −3π/16, λ_M = 0, α_M = 1, σ_M = −π/4; laws low Re
// (0.25, 0.4; 0.2, 0.23; 0, −2.7), high Re (0.25, 0.1; 0.2, 0.10; 0, −0.6). No provenance.
OneraCoefficients appendixD();

// Whether a flow condition (M, k) lies within the conditions a set was identified from: inside
// when machMin (1 − margin) ≤ M ≤ machMax (1 + margin), and the same for k. The default margin
// of 5% covers the rounding of one nominal tunnel setting in the frames' stated values (k =
// 0.099–0.104 for a nominal 0.1). A set without provenance is never reported outside (nothing
// is known about it; `known` says so).
struct ProvenanceCheck {
    bool known = false;
    bool machOutside = false, kOutside = false;
    bool outside() const { return machOutside || kOutside; }
    std::string message;  // empty unless outside: names the set, the value and the range
};
ProvenanceCheck checkProvenance(const OneraCoefficients& set, double mach, double k,
                                double relativeMargin = 0.05);

}  // namespace flutter::aero
