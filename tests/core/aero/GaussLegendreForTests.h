#pragma once
// Gauss–Legendre nodes/weights by Newton on P_n (test-only helper, independent of core).
#include "core/common/Units.h"

#include <cmath>
#include <utility>
#include <vector>

namespace aerotest {
inline std::vector<std::pair<double, double>> gaussLegendre(int n) {
    std::vector<std::pair<double, double>> nw;
    for (int i = 1; i <= n; ++i) {
        double x = std::cos(flutter::units::kPi * (i - 0.25) / (n + 0.5)), dp = 0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            const double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16) break;
        }
        nw.push_back({x, 2 / ((1 - x * x) * dp * dp)});
    }
    return nw;
}
template <class F> double integrate(F f, double a, double b, int n = 48) {
    static thread_local std::vector<std::pair<double, double>> cache;
    if (int(cache.size()) != n) cache = gaussLegendre(n);
    double s = 0;
    for (auto [x, w] : cache) s += w * f(0.5 * (a + b) + 0.5 * (b - a) * x);
    return 0.5 * (b - a) * s;
}
}  // namespace aerotest
