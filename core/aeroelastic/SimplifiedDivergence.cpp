#include "core/aeroelastic/SimplifiedDivergence.h"

#include "core/common/Error.h"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/Polynomials>

namespace flutter::aeroelastic {

std::vector<SimplifiedDivergenceRoot> simplifiedDivergenceRoots(double Q, double aR, double as) {
    if (!(Q >= 0) || !std::isfinite(Q))
        throw InputError("q_tilde", InputError::str(Q), "must be finite and >= 0");
    requirePositive("stall_angle", as);
    requireFinite("root_angle", aR);
    if (!(std::abs(aR) < as))
        throw InputError("root_angle", InputError::str(aR),
                         "|root angle| must be below the stall angle");
    std::vector<SimplifiedDivergenceRoot> out;
    const double tol = 1e-12;
    // Linear branch (tip within ±α_s).
    if (std::abs(1 - Q) > 1e-14) {
        const double q = 1.5 * Q * aR / (1 - Q);
        if (std::abs(aR + q) <= as * (1 + tol)) out.push_back({q, false, 1 - Q > 0});
    } else if (aR == 0) {
        out.push_back({0.0, false, false});
    }
    // Stalled branches, tip beyond +α_s or −α_s.
    for (double s : {as, -as}) {
        Eigen::Vector4d c;  // c0 + c1 q + c2 q² + c3 q³
        c << 0.5 * Q * std::pow(s - aR, 3), 0.0, -1.5 * Q * s, 1.0;
        if (Q == 0) continue;
        Eigen::PolynomialSolver<double, 3> ps(c);
        for (int i = 0; i < 3; ++i) {
            const auto r = ps.roots()[i];
            if (std::abs(r.imag()) > 1e-9 * (1 + std::abs(r.real()))) continue;
            const double q = r.real();
            if (q == 0 || (aR + q - s) * s <= 0) continue;  // tip must be beyond the stall angle s
            const double g = 1 - Q * std::pow(s - aR, 3) / (q * q * q);
            out.push_back({q, true, g > 0});
        }
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.q2 < b.q2; });
    return out;
}

std::vector<SimplifiedDivergenceCurve>
simplifiedDivergenceCurves(const std::vector<double>& rootAngles, double as, double qMax,
                           int points) {
    requirePositive("q_max", qMax);
    if (points < 2) throw InputError("points", std::to_string(points), "must be >= 2");
    std::vector<SimplifiedDivergenceCurve> out;
    for (double aR : rootAngles) {
        SimplifiedDivergenceCurve c;
        c.rootAngle = aR;
        for (int i = 0; i < points; ++i) {
            const double Q = qMax * i / (points - 1);
            c.qTilde.push_back(Q);
            c.roots.push_back(simplifiedDivergenceRoots(Q, aR, as));
        }
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace flutter::aeroelastic
