#include "core/aero/HarmonicCollocation.h"

#include "core/common/Units.h"

#include <Eigen/LU>
#include <cmath>

namespace flutter::aero {

HarmonicBasis::HarmonicBasis(int harmonics, int samples)
    : H(harmonics), N(samples), M(2 * harmonics + 1) {
    E.resize(N, M);
    for (int j = 0; j < N; ++j) {
        const double phi = 2 * units::kPi * j / N;
        E(j, 0) = 1;
        for (int h = 1; h <= H; ++h) {
            E(j, 2 * h - 1) = std::sin(h * phi);
            E(j, 2 * h) = std::cos(h * phi);
        }
    }
    P = E.transpose() * (2.0 / N);
    P.row(0) *= 0.5;
    D1 = Eigen::MatrixXd::Zero(M, M);
    for (int h = 1; h <= H; ++h) {
        // x = s sin hφ + c cos hφ: dx/dφ = h (s cos hφ − c sin hφ).
        D1(2 * h - 1, 2 * h) = -h;
        D1(2 * h, 2 * h - 1) = h;
    }
}

Eigen::VectorXd lagHarmonics(const OneraLinear& z, double a0, double sigma,
                             const Eigen::VectorXd& alpha, const Eigen::VectorXd& alphaDot,
                             const Eigen::VectorXd& thetaDot, const Eigen::VectorXd& thetaDDot,
                             double k) {
    if (z.lambda == 0) return z.alpha * (a0 * alpha + sigma * thetaDot);  // model.md §11
    const Eigen::VectorXd u =
        z.lambda * (a0 * alpha + sigma * thetaDot) + z.alpha * (a0 * alphaDot + sigma * thetaDDot);
    const int M = int(alpha.size()), H = (M - 1) / 2;
    Eigen::VectorXd C(M);
    C[0] = u[0] / z.lambda;
    for (int h = 1; h <= H; ++h) {
        // C' + λC = u at hk: λ s − hk c = u_s, λ c + hk s = u_c.
        const double w = h * k, det = z.lambda * z.lambda + w * w;
        const double us = u[2 * h - 1], uc = u[2 * h];
        C[2 * h - 1] = (z.lambda * us + w * uc) / det;
        C[2 * h] = (z.lambda * uc - w * us) / det;
    }
    return C;
}

Eigen::VectorXd periodicStallHarmonics(const Eigen::MatrixXd& E, const Eigen::MatrixXd& P,
                                       const Eigen::VectorXd& a, const Eigen::VectorXd& r,
                                       const Eigen::VectorXd& g, const Eigen::MatrixXd& d2,
                                       const Eigen::MatrixXd& ed, double k) {
    const int M = int(P.rows()), H = (M - 1) / 2;
    // No forcing: the unique periodic solution is 0 (an attached station).
    if (g.isZero(0.0)) return Eigen::VectorXd::Zero(M);
    const Eigen::VectorXd G = P.lazyProduct(g);
    if ((a.array() == a[0]).all() && (r.array() == r[0]).all()) {
        // Constant coefficients (frozen, or one ΔC_L over the cycle): harmonic by harmonic,
        // (r − ω²) s − aω c = G_s, aω s + (r − ω²) c = G_c, ω = hk; r C_o = G_o.
        Eigen::VectorXd C(M);
        C[0] = G[0] / r[0];
        for (int h = 1; h <= H; ++h) {
            const double w = h * k, p = r[0] - w * w, q = a[0] * w, det = p * p + q * q;
            C[2 * h - 1] = (p * G[2 * h - 1] + q * G[2 * h]) / det;
            C[2 * h] = (p * G[2 * h] - q * G[2 * h - 1]) / det;
        }
        return C;
    }
    Eigen::MatrixXd B = a.asDiagonal() * ed;
    B.noalias() += r.asDiagonal() * E;
    Eigen::MatrixXd A = d2;
    A.noalias() += P.lazyProduct(B);
    return A.partialPivLu().solve(G);
}

double harmonicSeriesAt(const Eigen::VectorXd& c, double phase) {
    double y = c[0];
    for (int h = 1; 2 * h < c.size(); ++h)
        y += c[2 * h - 1] * std::sin(h * phase) + c[2 * h] * std::cos(h * phase);
    return y;
}

}  // namespace flutter::aero
