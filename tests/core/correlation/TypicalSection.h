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

#include "core/signal/TimeHistory.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <complex>
#include <random>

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
    // Response to a white gust angle of attack α_g (lift 2πq·2b·α_g at the quarter chord),
    // sampled exactly: z_{k+1} = Φ z_k + w_k, Φ = e^{AΔt}, cov w = ∫₀^Δt e^{As} BBᵀ e^{Aᵀs} ds
    // (Van Loan's block exponential), started stationary-ish after 2000 steps. Channels
    // "bending" (h) and "torsion" (θ), each with white noise of relativeNoise × its RMS.
    signal::TimeHistory turbulenceResponse(double q, double durationS, double rateHz,
                                           double relativeNoise, std::mt19937& rng) const {
        const Eigen::Matrix4d a = stateMatrix(q);
        Eigen::Vector4d b = Eigen::Vector4d::Zero();
        b.tail<2>() = massMatrix().inverse() * Eigen::Vector2d(-1.0, (0.5 + this->a) * this->b) *
                      (q * 2 * this->b * 2 * units::kPi);
        const double dt = 1 / rateHz;
        Eigen::Matrix<double, 8, 8> m = Eigen::Matrix<double, 8, 8>::Zero();
        m.topLeftCorner<4, 4>() = -a * dt;
        m.topRightCorner<4, 4>() = b * b.transpose() * dt;
        m.bottomRightCorner<4, 4>() = a.transpose() * dt;
        const Eigen::Matrix<double, 8, 8> e = m.exp();
        const Eigen::Matrix4d phi = e.bottomRightCorner<4, 4>().transpose();
        Eigen::Matrix4d qd = phi * e.topRightCorner<4, 4>();
        const Eigen::Matrix4d l = Eigen::Matrix4d(0.5 * (qd + qd.transpose())).llt().matrixL();
        std::normal_distribution<double> g(0, 1);
        auto step = [&](Eigen::Vector4d& z) {
            z = phi * z + l * Eigen::Vector4d(g(rng), g(rng), g(rng), g(rng));
        };
        Eigen::Vector4d z = Eigen::Vector4d::Zero();
        for (int k = 0; k < 2000; ++k) step(z);
        const std::size_t n = std::size_t(durationS * rateHz);
        std::vector<double> h(n), th(n);
        for (std::size_t k = 0; k < n; ++k, step(z)) h[k] = z(0), th[k] = z(1);
        for (auto* v : {&h, &th}) {
            double ms = 0;
            for (double x : *v) ms += x * x;
            const double sigma = relativeNoise * std::sqrt(ms / double(n));
            for (double& x : *v) x += sigma * g(rng);
        }
        signal::TimeHistory r;
        r.sampleRateHz = rateHz;
        r.simulated = true;
        r.channels = {{"bending", "m", h}, {"torsion", "rad", th}};
        return r;
    }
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
