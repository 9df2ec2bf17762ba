#include "core/structure/NacaFairing.h"

#include "core/common/Error.h"

#include <cmath>

namespace flutter::structure {
namespace {

// z_s / t_max as a function of s = √u.
double halfThicknessRatio(double s) {
    const double u = s * s;
    return 5.0 *
           (0.2969 * s - 0.1260 * u - 0.3516 * u * u + 0.2843 * u * u * u - 0.1015 * u * u * u * u);
}

// s in [lo, hi] where halfThicknessRatio(s) = target, by bisection (monotone on each side of the
// maximum at u = 0.3).
double solveS(double lo, double hi, double target, bool increasing) {
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        const bool above = halfThicknessRatio(mid) > target;
        if (above == increasing)
            hi = mid;
        else
            lo = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

NacaFairing::NacaFairing(double tMax, double plateThickness) : tMax_(tMax), tGe_(plateThickness) {
    requirePositive("fairing maximum thickness", tMax);
    if (!(plateThickness >= 0 && plateThickness < tMax))
        throw InputError("plate thickness under the fairing", InputError::str(plateThickness),
                         "must lie in [0, t_max = " + InputError::str(tMax) + ")");
    if (tGe_ > 0) {
        const double target = tGe_ / 2 / tMax_, sMax = std::sqrt(0.3);
        const double sLe = solveS(0.0, sMax, target, true);
        // at the trailing edge z_s(u = 1) = 5·0.00210 t_max > 0: the plate may be thinner
        const double sTe =
            halfThicknessRatio(1.0) >= target ? 1.0 : solveS(sMax, 1.0, target, false);
        etaLe_ = 0.5 - sLe * sLe;
        etaTe_ = 0.5 - sTe * sTe;
    }
}

double NacaFairing::halfThickness(double eta) const {
    const double u = std::min(1.0, std::max(0.0, 0.5 - eta));
    return tMax_ * halfThicknessRatio(std::sqrt(u));
}

double NacaFairing::foamThickness(double eta) const { return std::max(0.0, thickness(eta) - tGe_); }

GaussRule NacaFairing::chordRule(int n) const {
    const double sLe = std::sqrt(0.5 - etaLe_), sTe = std::sqrt(0.5 - etaTe_);
    const GaussRule g = gaussLegendre(n, sLe, sTe);
    GaussRule r;
    for (int k = n - 1; k >= 0; --k) {  // s descending = η ascending
        r.x.push_back(0.5 - g.x[k] * g.x[k]);
        r.w.push_back(2.0 * g.x[k] * g.w[k]);
    }
    return r;
}

}  // namespace flutter::structure
