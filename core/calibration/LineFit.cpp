#include "core/calibration/LineFit.h"

#include "core/common/Error.h"
#include "core/numerics/StudentT.h"

#include <cmath>
#include <limits>

namespace flutter::calibration {

namespace {

void checkConfidence(double c) {
    if (!(c > 0.0 && c < 1.0))
        throw InputError("confidence", InputError::str(c), "must lie in (0, 1)");
}

void checkFit(const LineFit& f) {
    if (f.n < 3) throw InputError("calibration fit n", InputError::str(f.n), "must be at least 3");
    if (!(f.sxx > 0))
        throw InputError("calibration fit Sxx", InputError::str(f.sxx), "must be positive");
}

}  // namespace

LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y,
                LineFitDiagnostics* diag, double flagThreshold) {
    if (x.size() != y.size())
        throw InputError("calibration points",
                         InputError::str(x.size()) + " x, " + InputError::str(y.size()) + " y",
                         "need as many readings as loads");
    const int n = static_cast<int>(x.size());
    if (n < 3) throw InputError("calibration points", InputError::str(n), "need at least 3 points");
    for (int i = 0; i < n; ++i) {
        requireFinite("calibration point " + std::to_string(i + 1) + " x", x[i]);
        requireFinite("calibration point " + std::to_string(i + 1) + " y", y[i]);
    }
    LineFit f;
    f.n = n;
    // Two-pass (centred) sums: accurate for data far from the origin (NIST StRD).
    double sx = 0, sy = 0;
    for (int i = 0; i < n; ++i) sx += x[i], sy += y[i];
    f.meanX = sx / n;
    f.meanY = sy / n;
    double sxx = 0, sxy = 0, syy = 0;
    for (int i = 0; i < n; ++i) {
        const double dx = x[i] - f.meanX, dy = y[i] - f.meanY;
        sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
    }
    if (!(sxx > 0))
        throw InputError("calibration points x", "all equal", "need at least two different loads");
    f.sxx = sxx;
    f.slope = sxy / sxx;
    f.intercept = f.meanY - f.slope * f.meanX;
    double sse = 0;
    std::vector<double> e(n);
    for (int i = 0; i < n; ++i) {
        e[i] = y[i] - f.predict(x[i]);
        sse += e[i] * e[i];
    }
    const double s2 = sse / (n - 2);
    f.residualSE = std::sqrt(s2);
    f.slopeSE = std::sqrt(s2 / sxx);
    f.interceptSE = std::sqrt(s2 * (1.0 / n + f.meanX * f.meanX / sxx));
    f.slopeInterceptCov = -f.meanX * s2 / sxx;
    f.rSquared = syy > 0 ? 1.0 - sse / syy : 1.0;
    if (diag) {
        diag->residuals = e;
        diag->leverage.assign(n, 0.0);
        diag->studentizedResiduals.assign(n, 0.0);
        diag->flagged.clear();
        for (int i = 0; i < n; ++i) {
            const double dx = x[i] - f.meanX;
            const double h = 1.0 / n + dx * dx / sxx;
            diag->leverage[i] = h;
            if (n < 4 || h >= 1.0 - 1e-12) continue;  // deletion variance needs n - 3 > 0
            const double s2i = ((n - 2) * s2 - e[i] * e[i] / (1.0 - h)) / (n - 3);
            if (!(s2i > 0)) continue;
            const double t = e[i] / std::sqrt(s2i * (1.0 - h));
            diag->studentizedResiduals[i] = t;
            if (std::fabs(t) > flagThreshold) diag->flagged.push_back(i);
        }
    }
    return f;
}

Interval predictionInterval(const LineFit& f, double x, double confidence) {
    checkFit(f);
    checkConfidence(confidence);
    requireFinite("x", x);
    const double t = stats::studentTQuantile(0.5 + 0.5 * confidence, f.n - 2);
    const double dx = x - f.meanX;
    const double half = t * f.residualSE * std::sqrt(1.0 + 1.0 / f.n + dx * dx / f.sxx);
    Interval r;
    r.estimate = f.predict(x);
    r.lower = r.estimate - half;
    r.upper = r.estimate + half;
    return r;
}

Interval calibrationInterval(const LineFit& f, double y0, double confidence, int m) {
    checkFit(f);
    checkConfidence(confidence);
    requireFinite("reading", y0);
    if (m < 1) throw InputError("readings averaged", InputError::str(m), "must be at least 1");
    if (f.slope == 0.0)
        throw InputError("calibration slope", "0", "must not be zero to convert a reading");
    const double t = stats::studentTQuantile(0.5 + 0.5 * confidence, f.n - 2);
    const double s = f.residualSE, b = f.slope;
    Interval r;
    r.estimate = f.inverse(y0);
    const double g = t * t * s * s / (b * b * f.sxx);
    if (g >= 1.0) {
        r.bounded = false;
        r.lower = -std::numeric_limits<double>::infinity();
        r.upper = std::numeric_limits<double>::infinity();
        return r;
    }
    const double d = r.estimate - f.meanX;
    const double half =
        t * s / std::fabs(b) * std::sqrt((1.0 - g) * (1.0 / m + 1.0 / f.n) + d * d / f.sxx);
    r.lower = f.meanX + (d - half) / (1.0 - g);
    r.upper = f.meanX + (d + half) / (1.0 - g);
    return r;
}

}  // namespace flutter::calibration
