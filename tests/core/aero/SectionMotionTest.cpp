#include "core/aero/SectionMotion.h"
#include "core/aero/SectionTimeMarching.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;

namespace {
// A motion with every component set, so that no term of (2-41)/(2-42) can hide.
SectionMotion generalMotion() {
    SectionMotion m;
    m.theta0 = 0.05;
    m.thetaS = 0.08;
    m.thetaC = -0.03;
    m.h0 = 0.2;
    m.hS = -0.15;
    m.hC = 0.07;
    return m;
}

// Fourth-order central differences of f at t with step d: error d⁴ f⁽⁵⁾/30 (first) and
// d⁴ f⁽⁶⁾/90 (second derivative) plus round-off ε|f|/d and ε|f|/d².
double firstDifference(const std::function<double(double)>& f, double t, double d) {
    return (f(t - 2 * d) - 8 * f(t - d) + 8 * f(t + d) - f(t + 2 * d)) / (12 * d);
}
double secondDifference(const std::function<double(double)>& f, double t, double d) {
    return (-f(t - 2 * d) + 16 * f(t - d) - 30 * f(t) + 16 * f(t + d) - f(t + 2 * d)) /
           (12 * d * d);
}
}  // namespace

TEST(SectionMotion, HarmonicMotionDerivativesAreThoseOfTheMotionItself) {
    // θ' and θ'' (and h̄', h̄'') reported by the prescribed motion against central differences
    // of its own θ(τ) and h̄(τ). With k = 0.3, amplitudes ≤ 0.2 and d = 0.05 the truncation error
    // is ≤ d⁴ k⁵ 0.2 / 30 ≈ 1e-10 for the first and d⁴ k⁶ 0.2 / 90 ≈ 1e-11 for the second
    // derivative (tolerances 10× that); round-off ≈ 1e-16/d² = 4e-14.
    const double k = 0.3, d = 0.05;
    const auto motion = harmonicMotion(generalMotion(), k);
    const std::function<double(double)> theta = [&](double t) { return motion(t).theta; };
    const std::function<double(double)> h = [&](double t) { return motion(t).h; };
    for (double tau : {0.0, 1.3, 7.7, 15.0, 20.9}) {
        const MotionSample x = motion(tau);
        EXPECT_NEAR(x.thetaDot, firstDifference(theta, tau, d), 1e-9) << tau;
        EXPECT_NEAR(x.thetaDDot, secondDifference(theta, tau, d), 1e-10) << tau;
        EXPECT_NEAR(x.hDot, firstDifference(h, tau, d), 1e-9) << tau;
        EXPECT_NEAR(x.hDDot, secondDifference(h, tau, d), 1e-10) << tau;
    }
    // At kτ = 0 and kτ = π/2 the closed forms reduce to single terms of (2-41).
    const SectionMotion m = generalMotion();
    const MotionSample at0 = motion(0.0), atQuarter = motion(0.5 * kPi / k);
    EXPECT_NEAR(at0.theta, m.theta0 + m.thetaC, 1e-15);
    EXPECT_NEAR(at0.thetaDot, k * m.thetaS, 1e-15);
    EXPECT_NEAR(at0.thetaDDot, -k * k * m.thetaC, 1e-15);
    EXPECT_NEAR(atQuarter.h, m.h0 + m.hS, 1e-15);
    EXPECT_NEAR(atQuarter.hDot, -k * m.hC, 1e-15);
    EXPECT_NEAR(atQuarter.hDDot, -k * k * m.hS, 1e-15);
}

TEST(SectionMotion, EffectiveAngleHarmonicsAreThetaMinusPlungeRate) {
    // (2-27e) α = θ − h̄' sampled in time against (2-42): α0 = θ0, αs = θs + k h̄c,
    // αc = θc − k h̄s, and α' = θ' − h̄'' against the derivative of (2-42).
    const SectionMotion m = generalMotion();
    for (double k : {0.05, 0.1, 0.25, 0.6}) {
        const auto motion = harmonicMotion(m, k);
        for (double tau : {0.0, 2.0, 11.0, 31.0}) {
            const StationKinematics q = motion(tau).kinematics();
            const double s = std::sin(k * tau), c = std::cos(k * tau);
            EXPECT_NEAR(q.alpha, m.alpha0() + m.alphaS(k) * s + m.alphaC(k) * c, 1e-15);
            EXPECT_NEAR(q.alphaDot, k * (m.alphaS(k) * c - m.alphaC(k) * s), 1e-15);
        }
    }
}

TEST(SectionMotion, PitchAboutAPivotMovesTheQuarterChordRigidly) {
    // Rigid rotation θ about y_p = η_p c (y from mid-chord, + toward the leading edge):
    // w(y) = (y − y_p) θ, so the quarter chord (y = c/4) moves w = (c/4 − η_p c) θ and
    // h̄ = w/b with b = c/2. Chord 1 m; checked for the pivots the lab uses and the chord ends.
    const double c = 1.0, b = c / 2, th0 = degToRad(3), amp = degToRad(5);
    for (double eta : {-0.5, -0.2, 0.0, 0.25, 0.5}) {
        const SectionMotion m = pitchMotion(th0, amp, eta);
        const double lever = (c / 4 - eta * c) / b;
        EXPECT_NEAR(m.h0, lever * th0, 1e-16) << eta;
        EXPECT_NEAR(m.hS, lever * amp, 1e-16) << eta;
        EXPECT_EQ(m.hC, 0.0);
        EXPECT_EQ(m.thetaC, 0.0);
    }
    // About the quarter chord the section does not plunge there: α ≡ θ at every k.
    const SectionMotion q = pitchMotion(th0, amp, 0.25);
    EXPECT_EQ(q.alphaS(0.4), amp);
    EXPECT_EQ(q.alphaC(0.4), 0.0);
    // Pure plunge h̄ = h̄0 + h̄a sin kτ: α = θ0 − k h̄a cos kτ.
    const SectionMotion p = plungeMotion(0.1, 0.3, th0);
    EXPECT_EQ(p.alpha0(), th0);
    EXPECT_NEAR(p.alphaC(0.2), -0.2 * 0.3, 1e-16);
    EXPECT_EQ(p.alphaS(0.2), 0.0);
}

TEST(SectionMotion, BadInputNamesTheField) {
    try {
        pitchMotion(0.0, 0.1, 0.7);
        FAIL() << "a pivot off the chord was accepted";
    } catch (const flutter::InputError& e) {
        EXPECT_EQ(e.field(), "pivot_eta");
        EXPECT_EQ(e.value(), "0.7");
    }
    try {
        plungeMotion(0.0, std::nan(""));
        FAIL() << "a non-finite amplitude was accepted";
    } catch (const flutter::InputError& e) {
        EXPECT_EQ(e.field(), "h_amplitude");
    }
    EXPECT_THROW(pitchMotion(INFINITY, 0.1, 0.25), flutter::InputError);
}
