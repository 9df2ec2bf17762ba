#include "core/structure/TorsionMode.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Dense>
#include <cmath>

namespace flutter::structure {
namespace {

Eigen::Matrix4d boundaryRows(double beta, double g, double& f) {
    f = std::sqrt(g * g + 1.0 / beta);  // (2-16)
    const double e = std::exp(-f), cg = std::cos(g), sg = std::sin(g), r = g / f;
    Eigen::Matrix4d A;
    A << 1, 0, 1, e,                     //
        0, r, -1, e,                     //
        -r * r * cg, -r * r * sg, e, 1,  //
        -sg, cg, r * e, -r;
    return A;
}

}  // namespace

double TorsionMode::boundaryDeterminant(double beta, double g) {
    double f;
    return boundaryRows(beta, g, f).determinant();
}

double TorsionMode::B3() const { return C1 + C2 * std::exp(-f); }
double TorsionMode::B4() const { return -C1 + C2 * std::exp(-f); }

double TorsionMode::value(double xi, int d) const {
    // d-th derivatives: cos → g^d cos(gξ + dπ/2), sin → g^d sin(gξ + dπ/2),
    // e^{-fξ} → (-f)^d e^{-fξ}, e^{-f(1-ξ)} → f^d e^{-f(1-ξ)}.
    const double ph = d * units::kPi / 2, gd = std::pow(g, d), fd = std::pow(f, d);
    return gd * (B1 * std::cos(g * xi + ph) + B2 * std::sin(g * xi + ph)) +
           fd * ((d % 2 ? -C1 : C1) * std::exp(-f * xi) + C2 * std::exp(-f * (1 - xi)));
}

TorsionMode TorsionMode::solve(double beta, int n) {
    requirePositive("torsion parameter beta", beta);
    if (n != 1 && n != 2)
        throw InputError("torsion mode number", std::to_string(n), "must be 1 or 2");
    // g_1 runs from π/2 (β → 0) through a maximum ≈ 1.94 (β ≈ 0.1) to ε_1 = 1.875 (β → ∞), g_2
    // from 3π/2 through ≈ 5.05 to ε_2 = 4.694; a scan of g over (0, 3π) with steps much smaller
    // than the root spacing (≈ π) brackets both.
    const double step = 0.01, gMax = 3 * units::kPi;
    double gLo = 0.0, dLo = 0.0;
    int found = 0;
    double a = step, da = boundaryDeterminant(beta, a);
    for (double b = 2 * step; b <= gMax; b += step) {
        const double db = boundaryDeterminant(beta, b);
        if ((da < 0) != (db < 0)) {
            if (++found == n) {
                gLo = a;
                dLo = da;
                break;
            }
        }
        a = b;
        da = db;
    }
    if (found < n)
        throw InputError("torsion parameter beta", InputError::str(beta),
                         "no torsion root found for mode " + std::to_string(n));
    double lo = gLo, hi = gLo + step;
    for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; ++it) {
        const double mid = 0.5 * (lo + hi), dm = boundaryDeterminant(beta, mid);
        if ((dm < 0) == (dLo < 0))
            lo = mid, dLo = dm;
        else
            hi = mid;
    }
    TorsionMode m;
    m.n = n;
    m.beta = beta;
    m.g = 0.5 * (lo + hi);
    Eigen::Matrix4d A = boundaryRows(beta, m.g, m.f);
    // (2-18): the redundant fourth row is replaced by the tip normalisation φ(1) = 1.
    A.row(3) << std::cos(m.g), std::sin(m.g), std::exp(-m.f), 1.0;
    const Eigen::Vector4d c = A.fullPivLu().solve(Eigen::Vector4d(0, 0, 0, 1));
    m.B1 = c(0);
    m.B2 = c(1);
    m.C1 = c(2);
    m.C2 = c(3);
    return m;
}

}  // namespace flutter::structure
