#pragma once
#include "core/numerics/GaussLegendre.h"

namespace flutter::structure {

// The NACA 00tt styrofoam fairing bonded on both faces of the plate (model.md §4, (2-19)).
// η = y/c ∈ [-1/2, 1/2] (positive toward the LE); u = 1/2 - η is the chord fraction from the LE.
//   z_s(η) = 5 t_max [0.2969√u - 0.1260u - 0.3516u² + 0.2843u³ - 0.1015u⁴]   (half-thickness)
// (erratum: the scan prints "126" and "t_max/20"). The foam fills ±t_GE/2 .. ±z_s where
// z_s > t_GE/2; near the leading and trailing edges the section is thinner than the plate and
// there is no foam (the seed's closed forms ρ_s c (0.685 t_max - t_GE) let it go negative
// there; we clamp it at zero, a difference of order 1e-3 of the foam mass).
//
// Chord integrals use the substitution u = s², du = 2s ds, which turns √u into s: every foam
// integrand (t, t³, times polynomials in η) is then a polynomial in s and Gauss–Legendre in s is
// exact for it between the two points where z_s = t_GE/2.
class NacaFairing {
public:
    // tMax = (t/c)·c [m]; plateThickness = t_GE [m] (0 for the bare section).
    NacaFairing(double tMax, double plateThickness);

    double halfThickness(double eta) const;  // z_s [m]
    double thickness(double eta) const { return 2 * halfThickness(eta); }
    // Foam layer thickness t(η) - t_GE where positive, else 0.
    double foamThickness(double eta) const;

    // η-interval [etaTE, etaLE] on which z_s ≥ t_GE/2 (the whole chord when t_GE = 0).
    double foamTrailingEdge() const { return etaTe_; }
    double foamLeadingEdge() const { return etaLe_; }

    // Gauss rule in η over the foam interval built in s = √u (points ordered TE → LE);
    // ∫ F(η) dη ≈ Σ w_k F(η_k), exact when F is a polynomial in s = √u of degree ≤ 2n - 2
    // (t and t·η² are of degree ≤ 12, t³ of degree 24: 12 points give them to ~1e-12).
    GaussRule chordRule(int n) const;

    double tMax() const { return tMax_; }
    double plateThickness() const { return tGe_; }

private:
    double tMax_, tGe_;
    double etaTe_ = -0.5, etaLe_ = 0.5;
};

}  // namespace flutter::structure
