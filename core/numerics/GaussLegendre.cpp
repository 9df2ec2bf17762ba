#include "core/numerics/GaussLegendre.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>

namespace flutter {

GaussRule gaussLegendre(int n, double a, double b) {
    if (n < 1 || n > 200)
        throw InputError("Gauss points", std::to_string(n), "must lie in [1, 200]");
    GaussRule r;
    r.x.resize(n);
    r.w.resize(n);
    for (int i = 0; i < n; ++i) {
        double x = std::cos(units::kPi * (i + 0.75) / (n + 0.5));
        double dp = 1;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = x;  // Legendre recurrence (k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}
            for (int k = 1; k < n; ++k) {
                const double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
                p0 = p1;
                p1 = p2;
            }
            const double pn = n == 1 ? x : p1, pm = n == 1 ? 1 : p0;
            dp = n * (x * pn - pm) / (x * x - 1);
            const double dx = pn / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16) break;
        }
        // recompute P_n' at the converged node for the weight
        double p0 = 1, p1 = x;
        for (int k = 1; k < n; ++k) {
            const double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
            p0 = p1;
            p1 = p2;
        }
        dp = n == 1 ? 1.0 : n * (x * p1 - p0) / (x * x - 1);
        r.x[i] = 0.5 * (a + b) + 0.5 * (b - a) * x;
        r.w[i] = (b - a) / ((1 - x * x) * dp * dp);
    }
    return r;
}

}  // namespace flutter
