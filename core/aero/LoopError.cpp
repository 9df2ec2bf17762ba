#include "core/aero/LoopError.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <limits>

namespace flutter::aero {

std::vector<double> loopResiduals(const std::vector<double>& a, const std::vector<double>& c,
                                  const std::vector<LoopPoint>& measured) {
    const std::size_t n = a.size();
    if (n < 3 || c.size() != n)
        throw InputError("predicted_loop", std::to_string(n) + " points",
                         "needs >= 3 points and as many values as angles");
    // Interpolate along every segment [i, i+1] of the cycle (cyclically): the segments of one
    // monotone branch cover adjacent, non-overlapping α-intervals, so the nearest value over
    // all segments containing α_m is the nearest branch's value at α_m.
    std::size_t iMin = 0, iMax = 0;
    for (std::size_t i = 1; i < n; ++i) {
        if (a[i] < a[iMin]) iMin = i;
        if (a[i] > a[iMax]) iMax = i;
    }
    std::vector<double> r;
    r.reserve(measured.size());
    for (const auto& p : measured) {
        const double am = units::degToRad(p.alphaDeg);
        double best = std::numeric_limits<double>::infinity(), bestSigned = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t j = (i + 1) % n;
            const double lo = std::min(a[i], a[j]), hi = std::max(a[i], a[j]);
            if (am < lo || am > hi) continue;
            const double t = hi > lo ? (am - a[i]) / (a[j] - a[i]) : 0.0;
            const double cp = c[i] + t * (c[j] - c[i]);
            if (std::abs(p.value - cp) < best) {
                best = std::abs(p.value - cp);
                bestSigned = p.value - cp;
            }
        }
        if (!std::isfinite(best)) bestSigned = p.value - (am < a[iMin] ? c[iMin] : c[iMax]);
        r.push_back(bestSigned);
    }
    return r;
}

ErrorStats errorStats(const std::vector<double>& r) {
    ErrorStats s;
    s.points = int(r.size());
    double ss = 0;
    for (double x : r) {
        ss += x * x;
        s.max = std::max(s.max, std::abs(x));
    }
    s.rms = r.empty() ? 0.0 : std::sqrt(ss / double(r.size()));
    return s;
}

LoopError loopError(const LoopSamples& L, const AirfoilFrame& f) {
    if (L.alpha.size() < 720)
        throw InputError("predicted_loop", std::to_string(L.alpha.size()) + " points",
                         "the loop error needs >= 720 points per cycle");
    LoopError e;
    e.cl = errorStats(loopResiduals(L.alpha, L.cl, f.cl));
    e.cm = errorStats(loopResiduals(L.alpha, L.cm, f.cm));
    return e;
}

}  // namespace flutter::aero
