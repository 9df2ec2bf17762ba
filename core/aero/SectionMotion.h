#pragma once
// Prescribed harmonic motion of a 2-D section (model.md §1): θ(τ) = θ0 + θs sin kτ + θc cos kτ,
// h̄(τ) = h̄0 + h̄s sin kτ + h̄c cos kτ (2-41), h̄ = h/b the quarter-chord deflection (positive up).
namespace flutter::aero {

// Templated on the scalar (double; AdScalar for the harmonic-balance Jacobian,
// core/aero/AutoDiff.h).
template <class T> struct SectionMotionT {
    T theta0 = 0, thetaS = 0, thetaC = 0;  // [rad]
    T h0 = 0, hS = 0, hC = 0;              // h/b
    // Effective angle α = θ − h̄' (2-27e) → (2-42): α0 = θ0, αs = θs + k h̄c, αc = θc − k h̄s.
    T alpha0() const { return theta0; }
    T alphaS(const T& k) const { return T(thetaS + k * hC); }
    T alphaC(const T& k) const { return T(thetaC - k * hS); }
};
using SectionMotion = SectionMotionT<double>;

// Pitch θ = θ0 + θamp sin kτ about the chord point η_p (from mid-chord, + toward the LE;
// the quarter chord is η = +1/4). Derivation: w(y) = (y − y_p) θ, so
// h̄ = w(c/4)/b = (c/4 − η_p c)/(c/2) θ = (1/2 − 2 η_p) θ.
SectionMotion pitchMotion(double theta0, double thetaAmplitude, double pivotEta);
// Pure plunge h̄ = h̄0 + h̄amp sin kτ at θ = θ0.
SectionMotion plungeMotion(double h0, double hAmplitude, double theta0 = 0);

}  // namespace flutter::aero
