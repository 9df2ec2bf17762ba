#pragma once
#include "core/aero/AutoDiff.h"
#include "core/aero/StaticCurve.h"

#include <vector>

namespace flutter::aero {

// One polynomial piece of a function of α: f(α) = Σ_j coeffs[j] (α − anchor)^j on [lo, hi]
// (lo may be −∞, hi +∞). Any piecewise polynomial (ΔC of a static curve with its negative
// side from oddness, the profile drag) is a list of these.
struct PolynomialPiece {
    double lo, hi, anchor;
    std::vector<double> coeffs;
};

// ΔC of a static curve as pieces over the whole α axis: region i gives [α_i, α_{i+1}) with
// the region's coefficients, and by oddness [−α_{i+1}, −α_i] with anchor −α_i and
// coefficients −(−1)^j a_ij (ΔC(α) = −Σ a_ij (−α − α_i)^j there).
std::vector<PolynomialPiece> stallPieces(const StaticCurve& curve);
// The profile drag Σ c_j |α|^j as two pieces (even in α).
std::vector<PolynomialPiece> dragPieces(const DragModel& drag);

// Harmonics of f(α0 + α_v sin φ) in φ (model.md §7, (2-47)–(2-54)):
// f = mean + first·sin φ + second·cos 2φ + (sin 3φ, cos 4φ, ...). f is a function of sin φ,
// so there is no cos φ or sin 2φ term. Closed forms: per piece, b_m (2-51) with
// α − anchor = (α0 − anchor) + α_v sin φ, I_m = ∫ sin^m φ dφ between the break phases
// φ = asin((α_break − α0)/α_v) clipped to ±π/2 (2-44b,c), by the recursion (2-52), (2-53);
// mean = (1/π) Σ b_m I_m (2-50), first = (2/π) Σ b_m I_{m+1} (2-54), and, since
// cos 2φ = 1 − 2 sin²φ and f(φ) = f(π − φ), second = (2/π) Σ b_m (I_m − 2 I_{m+2}).
//
// Differentiation (the templated overloads, T = double or AdScalar): the closed
// forms are differentiated as written, the break phases φ_i(α0, α_v) included. By Leibniz'
// rule the break phases' own derivatives enter only through f(break⁻) − f(break⁺), which is
// zero for a continuous curve (2-29b) — so the derivative is exact and smooth except where a
// break lies exactly at the swing's extreme α0 ± α_v (a kink: one-sided derivatives there, and
// dφ/dα = 1/√(1 − x²) grows without bound as the break approaches the extreme, so relative
// accuracy degrades like ε/√(1 − x²) close to it).
template <class T> struct PhaseHarmonicsT { T mean = 0, first = 0, second = 0; };
using PhaseHarmonics = PhaseHarmonicsT<double>;
PhaseHarmonics phaseHarmonics(const std::vector<PolynomialPiece>& pieces, double alpha0,
                              double alphaV);
template <class T>
PhaseHarmonicsT<T> phaseHarmonics(const std::vector<PolynomialPiece>& pieces, const T& alpha0,
                                  const T& alphaV);

// The same in the motion's own time: α(τ) = α0 + α_s sin kτ + α_c cos kτ (2-42a) =
// α0 + α_v sin(kτ + ξ), cos ξ = α_s/α_v, sin ξ = α_c/α_v (2-43). Then (2-55)
// ΔC_s = ΔC_v α_s/α_v, ΔC_c = ΔC_v α_c/α_v, and from cos 2φ = cos 2ξ cos 2kτ − sin 2ξ sin 2kτ
// the second harmonic ΔC_2s = −ΔC_2 sin 2ξ, ΔC_2c = ΔC_2 cos 2ξ.
template <class T> struct StallHarmonicsT {
    T mean = 0;        // ΔC_z0
    T v = 0;           // ΔC_zv (first harmonic amplitude along sin φ)
    T s = 0, c = 0;    // ΔC_zs, ΔC_zc
    T s2 = 0, c2 = 0;  // second harmonic sin 2kτ, cos 2kτ
};
using StallHarmonics = StallHarmonicsT<double>;
StallHarmonics stallHarmonics(const std::vector<PolynomialPiece>& pieces, double alpha0,
                              double alphaS, double alphaC);
// Differentiable version (α_v = √(α_s² + α_c²) must be > 0 for derivatives to exist).
template <class T>
StallHarmonicsT<T> stallHarmonics(const std::vector<PolynomialPiece>& pieces, const T& alpha0,
                                  const T& alphaS, const T& alphaC);
StallHarmonics stallHarmonics(const StaticCurve& curve, double alpha0, double alphaS,
                              double alphaC);

}  // namespace flutter::aero
