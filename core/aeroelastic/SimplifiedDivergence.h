#pragma once
// Simplified nonlinear divergence (model.md §10, thesis (2-74)–(2-80), Figure 5): one linear
// spanwise torsion mode α(x) = α_R + (x/l) q2, lift C_Lα α before stall and held at C_Lα α_s
// after it, torsion energy V = GJ q2²/(2l). With Q̃ = ½ρU² A e l C_Lα/(3GJ) (2-79) the
// equilibrium dV/dq2 = Q2 reads q2 = 3Q̃ ∫₀¹ ξ min(α_R + ξ q2, α_s) dξ, which gives
//   before stall (tip below α_s):  q2 = (3/2) Q̃ α_R / (1 − Q̃)                      (2-78a)
//   after (x_s = l(α_s − α_R)/q2 < l): q2³ − (3/2) Q̃ α_s q2² + (1/2) Q̃ (α_s − α_R)³ = 0 (2-78b)
// Erratum: model.md and the scan print (2-78a) as q2 = (3/2) Q̃/(1 − Q̃); the α_R factor follows
// from ∫₀¹ ξ(α_R + ξ q2) dξ = α_R/2 + q2/3 (and q2 must vanish with α_R below Q̃ = 1).
// Negative stall (the tip beyond −α_s) is the same with α_s → −α_s. Stability: the
// equilibrium is stable when d/dq2 [q2 − 3Q̃ ∫ξ C(α) dξ] > 0, i.e. 1 − Q̃ > 0 before stall and
// 1 − Q̃ (α_s − α_R)³/q2³ > 0 after. Large q2: q2 → (3/2) Q̃ α_s (2-80).
#include <vector>

namespace flutter::aeroelastic {

struct SimplifiedDivergenceRoot {
    double q2 = 0;         // tip twist [rad]
    bool stalled = false;  // part of the span beyond ±α_s
    bool stable = false;
};

// All equilibria at Q̃ ≥ 0, root angle α_R and stall angle α_s > |α_R| [rad], sorted by q2.
std::vector<SimplifiedDivergenceRoot> simplifiedDivergenceRoots(double qTilde, double rootAngle,
                                                                double stallAngle);

// The Figure 5 curves: for each root angle, the roots over a Q̃ grid.
struct SimplifiedDivergenceCurve {
    double rootAngle = 0;
    std::vector<double> qTilde;
    std::vector<std::vector<SimplifiedDivergenceRoot>> roots;  // per Q̃
};
std::vector<SimplifiedDivergenceCurve>
simplifiedDivergenceCurves(const std::vector<double>& rootAngles, double stallAngle,
                           double qMax = 3.0, int points = 61);

}  // namespace flutter::aeroelastic
