#pragma once
// A two-degree-of-freedom typical section (plunge h positive down, pitch θ nose up, per unit
// span) with quasi-steady aerodynamics (Hodges & Pierce, "Introduction to Structural Dynamics
// and Aeroelasticity", §5.3: lift at the quarter chord from the three-quarter-chord downwash,
// and the quarter-chord pitch-rate moment), for independent checks of the flutter margin:
//   L     = 2π ρ U b [ḣ + U θ + b(½ − a) θ̇],
//   M_ea  = −π ρ b³ U θ̇ + b(½ + a) L,
//   [m S; S I] ẍ + [k_h 0; 0 k_θ] x = [−L; M_ea],  x = (h, θ),
// S = m x_θ b, I = m r² b², elastic axis a semi-chords aft of mid-chord. Aerodynamic damping
// ∝ ρU and stiffness ∝ ρU² = 2q, no structural damping: the characteristic quartic's
// coefficients make the flutter-margin parameter exactly quadratic in q.
#include "core/common/Units.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>

namespace flutter::test {

struct TypicalSection {
    double b = 0.1, a = -0.2, xTheta = 0.2, r2 = 0.25;      // [m], -, -, -
    double massRatio = 50;                                  // m / (π ρ b²)
    double bendingHz = 9.3, torsionHz = 30.5, rho = 1.226;  // uncoupled, in vacuo
    double mass() const { return massRatio * units::kPi * rho * b * b; }

    Eigen::Matrix2d massMatrix() const {
        const double m = mass(), s = m * xTheta * b, i = m * r2 * b * b;
        Eigen::Matrix2d mm;
        mm << m, s, s, i;
        return mm;
    }
    Eigen::Matrix2d damping(double q) const {
        const double u = std::sqrt(2 * q / rho), ru = rho * u;
        Eigen::Matrix2d c;
        c << 2 * units::kPi * ru * b, 2 * units::kPi * ru * b * b * (0.5 - a),
            -2 * units::kPi * ru * b * b * (0.5 + a),
            units::kPi * ru * b * b * b * (0.5 + 2 * a * a);
        return c;
    }
    Eigen::Matrix2d stiffness(double q) const {
        const double m = mass(), i = m * r2 * b * b;
        const double wh = 2 * units::kPi * bendingHz, wt = 2 * units::kPi * torsionHz;
        Eigen::Matrix2d k;
        k << m * wh * wh, 2 * q * 2 * units::kPi * b, 0,
            i * wt * wt - 2 * q * 2 * units::kPi * b * b * (0.5 + a);
        return k;
    }
    // First-order form ż = A z, z = (h, θ, ḣ, θ̇).
    Eigen::Matrix4d stateMatrix(double q) const {
        const Eigen::Matrix2d mi = massMatrix().inverse();
        Eigen::Matrix4d s = Eigen::Matrix4d::Zero();
        s.topRightCorner<2, 2>().setIdentity();
        s.bottomLeftCorner<2, 2>() = -mi * stiffness(q);
        s.bottomRightCorner<2, 2>() = -mi * damping(q);
        return s;
    }
    Eigen::Vector4cd eigenvalues(double q) const {
        return Eigen::EigenSolver<Eigen::Matrix4d>(stateMatrix(q), false).eigenvalues();
    }
    double largestRealPart(double q) const { return eigenvalues(q).real().maxCoeff(); }
    // Flutter dynamic pressure by bisection on the largest real part in (qLow, qHigh).
    double flutterDynamicPressure(double qLow, double qHigh) const {
        for (int k = 0; k < 200; ++k) {
            const double mid = 0.5 * (qLow + qHigh);
            (largestRealPart(mid) < 0 ? qLow : qHigh) = mid;
        }
        return 0.5 * (qLow + qHigh);
    }
};

}  // namespace flutter::test
