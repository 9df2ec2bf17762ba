#include "core/numerics/StudentT.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <limits>

namespace flutter::stats {

namespace {

// Continued fraction for I_x(a,b) (Numerical Recipes 6.4, modified Lentz).
double betaContinuedFraction(double a, double b, double x) {
    const double tiny = 1e-300, eps = 1e-16;
    const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
    double c = 1.0, d = 1.0 - qab * x / qap;
    if (std::fabs(d) < tiny) d = tiny;
    d = 1.0 / d;
    double h = d;
    for (int m = 1; m <= 10000; ++m) {
        const int m2 = 2 * m;
        double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1.0 + aa * d;
        if (std::fabs(d) < tiny) d = tiny;
        c = 1.0 + aa / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        h *= d * c;
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1.0 + aa * d;
        if (std::fabs(d) < tiny) d = tiny;
        c = 1.0 + aa / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double del = d * c;
        h *= del;
        if (std::fabs(del - 1.0) < eps) break;
    }
    return h;
}

}  // namespace

double incompleteBeta(double a, double b, double x) {
    requirePositive("incomplete beta a", a);
    requirePositive("incomplete beta b", b);
    if (!(x >= 0.0 && x <= 1.0))
        throw InputError("incomplete beta x", InputError::str(x), "must lie in [0, 1]");
    if (x == 0.0 || x == 1.0) return x;
    const double lnFront =
        std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
    const double front = std::exp(lnFront);
    // The continued fraction converges fast for x < (a+1)/(a+b+2); use symmetry otherwise.
    if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
    return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentTCdf(double t, double nu) {
    requirePositive("degrees of freedom", nu);
    if (std::isnan(t)) throw InputError("t", "nan", "must be a number");
    if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
    const double tail = 0.5 * incompleteBeta(0.5 * nu, 0.5, nu / (nu + t * t));
    return t >= 0 ? 1.0 - tail : tail;
}

double studentTQuantile(double p, double nu) {
    requirePositive("degrees of freedom", nu);
    if (!(p > 0.0 && p < 1.0))
        throw InputError("probability", InputError::str(p), "must lie in (0, 1)");
    if (p == 0.5) return 0.0;
    if (p < 0.5) return -studentTQuantile(1.0 - p, nu);
    // Bracket [lo, hi] with F(lo) < p <= F(hi), then bisect (robust; ~60 steps at most).
    double lo = 0.0, hi = 1.0;
    while (studentTCdf(hi, nu) < p) {
        lo = hi;
        hi *= 2.0;
        if (hi > 1e300) return std::numeric_limits<double>::infinity();
    }
    // Safeguarded Newton on F(t) - p with the density
    //   f(t) = Gamma((nu+1)/2) / (sqrt(nu pi) Gamma(nu/2)) (1 + t^2/nu)^(-(nu+1)/2),
    // falling back to bisection whenever a step leaves the bracket.
    const double lnC =
        std::lgamma(0.5 * (nu + 1)) - std::lgamma(0.5 * nu) - 0.5 * std::log(nu * units::kPi);
    double t = 0.5 * (lo + hi);
    for (int i = 0; i < 200; ++i) {
        const double F = studentTCdf(t, nu);
        if (F < p)
            lo = t;
        else
            hi = t;
        const double f = std::exp(lnC - 0.5 * (nu + 1) * std::log1p(t * t / nu));
        double next = t - (F - p) / f;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::fabs(next - t) <= 1e-15 * std::fabs(t) || hi - lo <= 1e-15 * hi) return next;
        t = next;
    }
    return t;
}

}  // namespace flutter::stats
