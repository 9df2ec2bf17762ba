#include "core/correlation/FlutterMargin.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/StudentT.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace flutter::correlation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
}

// ∂(β, ω)/∂(f, ζ) of one mode: β = −ζ ωₙ, ω = ωₙ √(1 − ζ²), ωₙ = 2πf.
Eigen::Matrix2d poleJacobian(const ModeEstimate& m) {
    const double wn = units::hzToRadPerS(m.frequencyHz), z = m.dampingRatio;
    const double root = std::sqrt(std::max(1e-300, 1.0 - z * z));
    Eigen::Matrix2d j;
    j << -2.0 * units::kPi * z, -wn, 2.0 * units::kPi * root, -wn * z / root;
    return j;
}

void validateMode(const ModeEstimate& m, const std::string& name) {
    requirePositive(name + " frequency [Hz]", m.frequencyHz);
    requireFinite(name + " damping ratio", m.dampingRatio);
    if (!(std::fabs(m.dampingRatio) < 1))
        throw InputError(name + " damping ratio", InputError::str(m.dampingRatio),
                         "must lie in (−1, 1) for an oscillating mode");
    if (!(m.frequencySE >= 0) || !(m.dampingSE >= 0) || !std::isfinite(m.frequencySE) ||
        !std::isfinite(m.dampingSE))
        throw InputError(name + " standard errors",
                         InputError::str(m.frequencySE) + ", " + InputError::str(m.dampingSE),
                         "must be finite and ≥ 0");
    if (!(std::fabs(m.correlation) <= 1))
        throw InputError(name + " f–ζ correlation", InputError::str(m.correlation),
                         "must lie in [−1, 1]");
}

// Normal quantile through Student's t with a very large dof (they agree to ~1e-6).
double quantile(double coverage, int dof) {
    return stats::studentTQuantile(0.5 * (1.0 + coverage), dof > 0 ? double(dof) : 1e7);
}

}  // namespace

double ModeEstimate::decayRate() const { return -dampingRatio * units::hzToRadPerS(frequencyHz); }

double ModeEstimate::angularFrequency() const {
    return units::hzToRadPerS(frequencyHz) *
           std::sqrt(std::max(0.0, 1.0 - dampingRatio * dampingRatio));
}

double flutterMarginParameter(double b1, double w1, double b2, double w2) {
    const double s = b1 + b2, s2 = s * s;
    const double p = s2 + (w1 - w2) * (w1 - w2), q = s2 + (w1 + w2) * (w1 + w2);
    if (s == 0) return b1 * b2 == 0 ? kNaN : -kInf;  // A₃ = 0: not stable
    return b1 * b2 * p * q / s2;
}

Eigen::Vector4d flutterMarginGradient(double b1, double w1, double b2, double w2) {
    const double s = b1 + b2, s2 = s * s;
    const double p = s2 + (w1 - w2) * (w1 - w2), q = s2 + (w1 + w2) * (w1 + w2);
    if (s == 0) return Eigen::Vector4d::Constant(kNaN);
    const double common = b1 * b2 * 2.0 * s * (p + q) / s2 - 2.0 * b1 * b2 * p * q / (s2 * s);
    Eigen::Vector4d g;
    g(0) = b2 * p * q / s2 + common;
    g(2) = b1 * p * q / s2 + common;
    g(1) = b1 * b2 * (2.0 * (w1 - w2) * q + 2.0 * (w1 + w2) * p) / s2;
    g(3) = b1 * b2 * (-2.0 * (w1 - w2) * q + 2.0 * (w1 + w2) * p) / s2;
    return g;
}

MarginValue flutterMargin(const ModeEstimate& a, const ModeEstimate& b,
                          const Eigen::Matrix4d* covariance) {
    validateMode(a, "mode 1");
    validateMode(b, "mode 2");
    MarginValue v;
    const double b1 = a.decayRate(), w1 = a.angularFrequency();
    const double b2 = b.decayRate(), w2 = b.angularFrequency();
    v.value = flutterMarginParameter(b1, w1, b2, w2);
    Eigen::Matrix4d j = Eigen::Matrix4d::Zero();
    j.topLeftCorner<2, 2>() = poleJacobian(a);
    j.bottomRightCorner<2, 2>() = poleJacobian(b);
    const Eigen::Vector4d g = j.transpose() * flutterMarginGradient(b1, w1, b2, w2);
    Eigen::Matrix4d c = Eigen::Matrix4d::Zero();
    if (covariance) {
        c = *covariance;
    } else {
        c(0, 0) = a.frequencySE * a.frequencySE;
        c(1, 1) = a.dampingSE * a.dampingSE;
        c(0, 1) = c(1, 0) = a.correlation * a.frequencySE * a.dampingSE;
        c(2, 2) = b.frequencySE * b.frequencySE;
        c(3, 3) = b.dampingSE * b.dampingSE;
        c(2, 3) = c(3, 2) = b.correlation * b.frequencySE * b.dampingSE;
    }
    v.standardError = std::sqrt(std::max(0.0, g.dot(c * g)));
    return v;
}

double TrendFit::value(double q) const {
    double v = 0, x = 1;
    for (double c : coefficients) v += c * x, x *= q;
    return v;
}

double TrendFit::slope(double q) const {
    double v = 0, x = 1;
    for (std::size_t j = 1; j < coefficients.size(); ++j)
        v += double(j) * coefficients[j] * x, x *= q;
    return v;
}

double TrendFit::standardError(double q) const {
    if (!hasUncertainty) return kNaN;
    const auto m = Eigen::Index(coefficients.size());
    Eigen::VectorXd x(m);
    double p = 1;
    for (Eigen::Index j = 0; j < m; ++j) x(j) = p, p *= q;
    return std::sqrt(std::max(0.0, x.dot(covariance * x)));
}

TrendFit fitTrend(const std::vector<double>& q, const std::vector<double>& y,
                  const std::vector<double>& sigma, int degree) {
    if (degree < 0 || degree > 4)
        throw InputError("trend degree", InputError::str(degree), "must be 0 to 4");
    const auto n = Eigen::Index(q.size()), m = Eigen::Index(degree + 1);
    if (Eigen::Index(y.size()) != n || (!sigma.empty() && Eigen::Index(sigma.size()) != n))
        throw InputError("trend points", InputError::str(n), "q, y and σ must have one each");
    if (n < m)
        throw InputError("trend points", InputError::str(n),
                         "a degree-" + std::to_string(degree) + " trend needs at least " +
                             std::to_string(m));
    double scale = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
        requireFinite("trend abscissa", q[std::size_t(i)]);
        requireFinite("trend value", y[std::size_t(i)]);
        if (!sigma.empty()) requirePositive("trend standard error", sigma[std::size_t(i)]);
        scale = std::max(scale, std::fabs(q[std::size_t(i)]));
    }
    if (!(scale > 0)) scale = 1;
    // In u = q / scale for conditioning; c_j = c'_j / scale^j.
    Eigen::MatrixXd x(n, m);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double w = sigma.empty() ? 1.0 : 1.0 / sigma[std::size_t(i)];
        double p = 1;
        for (Eigen::Index j = 0; j < m; ++j) x(i, j) = w * p, p *= q[std::size_t(i)] / scale;
        b(i) = w * y[std::size_t(i)];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
    if (qr.rank() < m)
        throw InputError("trend abscissae", InputError::str(n) + " points",
                         "need at least " + std::to_string(m) + " distinct values");
    const Eigen::VectorXd c = qr.solve(b);
    TrendFit f;
    f.dof = int(n - m);
    const double chi2 = (b - x * c).squaredNorm();
    Eigen::MatrixXd cov = (x.transpose() * x).inverse();
    if (f.dof > 0) {
        f.residualScale = std::sqrt(chi2 / f.dof);
        cov *= chi2 / f.dof;
        f.hasUncertainty = true;
    } else {
        f.hasUncertainty = !sigma.empty();
    }
    Eigen::VectorXd s(m);
    for (Eigen::Index j = 0; j < m; ++j) s(j) = std::pow(scale, -double(j));
    f.coefficients.resize(std::size_t(m));
    for (Eigen::Index j = 0; j < m; ++j) f.coefficients[std::size_t(j)] = c(j) * s(j);
    f.covariance = s.asDiagonal() * cov * s.asDiagonal();
    return f;
}

double velocityFromDynamicPressure(double q, double rho) {
    requirePositive("air density [kg/m³]", rho);
    return q >= 0 ? std::sqrt(2.0 * q / rho) : kNaN;
}

namespace {

// The first q in [a, b] where g turns ≤ 0 (g(a) > 0 assumed), by a scan of `steps` and
// bisection; +inf if none.
template <class G> double firstNonPositive(const G& g, double a, double b, int steps = 4000) {
    double prev = a;
    for (int i = 1; i <= steps; ++i) {
        const double x = a + (b - a) * double(i) / steps;
        if (g(x) <= 0) {
            double lo = prev, hi = x;
            for (int k = 0; k < 200 && hi - lo > 1e-14 * std::max(1.0, std::fabs(hi)); ++k) {
                const double mid = 0.5 * (lo + hi);
                (g(mid) > 0 ? lo : hi) = mid;
            }
            return hi;
        }
        prev = x;
    }
    return kInf;
}

}  // namespace

OnsetPrediction extrapolateToZero(const TrendFit& fit, double qFrom, double qTo, double coverage,
                                  double airDensity) {
    OnsetPrediction o;
    o.fit = fit;
    o.dynamicPressurePa = o.lowerPa = o.upperPa = kNaN;
    o.velocity = o.lowerVelocity = o.upperVelocity = kNaN;
    if (!(fit.value(qFrom) > 0)) {
        o.status.stop(SolverReason::NoSolution,
                      "the trend is not positive at the first point (q = " + fmt(qFrom) + " Pa)");
        return o;
    }
    const double onset = firstNonPositive([&](double x) { return fit.value(x); }, qFrom, qTo);
    if (!std::isfinite(onset)) {
        o.status.stop(SolverReason::NoSolution,
                      "the trend does not reach zero up to q = " + fmt(qTo) + " Pa");
        return o;
    }
    o.dynamicPressurePa = onset;
    o.velocity = velocityFromDynamicPressure(onset, airDensity);
    if (!fit.hasUncertainty) {
        o.status.stop(SolverReason::Partial, "onset without an interval (no uncertainty)");
        return o;
    }
    const double t = quantile(coverage, fit.dof);
    auto lowerBand = [&](double x) { return fit.value(x) - t * fit.standardError(x); };
    auto upperBand = [&](double x) { return fit.value(x) + t * fit.standardError(x); };
    // Below the onset: the first q where the band's bottom reaches zero (flutter can no longer
    // be excluded); above it, the first q where even the band's top is ≤ 0.
    o.lowerPa = lowerBand(qFrom) <= 0 ? qFrom : firstNonPositive(lowerBand, qFrom, onset);
    o.upperPa = firstNonPositive(upperBand, onset, qTo);
    o.lowerVelocity = velocityFromDynamicPressure(o.lowerPa, airDensity);
    o.upperVelocity =
        std::isfinite(o.upperPa) ? velocityFromDynamicPressure(o.upperPa, airDensity) : kInf;
    if (!std::isfinite(o.upperPa)) {
        o.status.stop(SolverReason::Partial,
                      "onset found; its interval is open above (up to q = " + fmt(qTo) + " Pa)");
    } else {
        o.status.converged = true;
        o.status.stop(SolverReason::Converged, "converged");
    }
    return o;
}

void FlutterMarginOptions::validate() const {
    if (degree < 1 || degree > 4)
        throw InputError("margin trend degree", InputError::str(degree), "must be 1 to 4");
    if (dampingDegree < 1 || dampingDegree > 4)
        throw InputError("damping trend degree", InputError::str(dampingDegree), "must be 1 to 4");
    if (!(coverage > 0) || !(coverage < 1))
        throw InputError("coverage", InputError::str(coverage), "must lie in (0, 1)");
    requirePositive("air density [kg/m³]", airDensity);
    if (!(searchFactor > 1) || !std::isfinite(searchFactor))
        throw InputError("search factor", InputError::str(searchFactor), "must exceed 1");
}

FlutterMarginAnalysis analyzeFlutterMargin(const std::vector<MarginPoint>& points,
                                           const FlutterMarginOptions& options) {
    options.validate();
    FlutterMarginAnalysis a;
    std::vector<double> f, sf;
    std::vector<double> z[2], sz[2];
    bool allF = true, allZ[2] = {true, true};
    for (std::size_t i = 0; i < points.size(); ++i) {
        const MarginPoint& p = points[i];
        requirePositive("point " + std::to_string(i + 1) + " dynamic pressure [Pa]",
                        p.dynamicPressurePa);
        const Eigen::Matrix4d* cov = p.covariance ? &*p.covariance : nullptr;
        const MarginValue v = flutterMargin(p.mode1, p.mode2, cov);
        a.dynamicPressurePa.push_back(p.dynamicPressurePa);
        a.margin.push_back(v);
        f.push_back(v.value);
        sf.push_back(v.standardError);
        allF = allF && v.standardError > 0;
        const ModeEstimate* m[2] = {&p.mode1, &p.mode2};
        for (int k = 0; k < 2; ++k) {
            z[k].push_back(m[k]->dampingRatio);
            sz[k].push_back(m[k]->dampingSE);
            allZ[k] = allZ[k] && m[k]->dampingSE > 0;
        }
    }
    a.fromMargin.quantity = "flutter margin F";
    a.fromDamping[0].quantity = "damping of mode 1";
    a.fromDamping[1].quantity = "damping of mode 2";
    const auto& q = a.dynamicPressurePa;
    auto predict = [&](OnsetPrediction& out, const std::vector<double>& y,
                       const std::vector<double>& s, bool weighted, int degree) {
        const std::string what = out.quantity;
        if (int(q.size()) < degree + 1) {
            out.status.stop(SolverReason::NoSolution,
                            std::to_string(q.size()) + " points: a degree-" +
                                std::to_string(degree) + " trend needs at least " +
                                std::to_string(degree + 1));
            return;
        }
        const double qMin = *std::min_element(q.begin(), q.end());
        const double qMax = *std::max_element(q.begin(), q.end());
        out = extrapolateToZero(fitTrend(q, y, weighted ? s : std::vector<double>{}, degree), qMin,
                                options.searchFactor * qMax, options.coverage, options.airDensity);
        out.quantity = what;
    };
    predict(a.fromMargin, f, sf, allF, options.degree);
    for (int k = 0; k < 2; ++k)
        predict(a.fromDamping[k], z[k], sz[k], allZ[k], options.dampingDegree);
    const double o0 = a.fromDamping[0].dynamicPressurePa, o1 = a.fromDamping[1].dynamicPressurePa;
    if (std::isfinite(o0) || std::isfinite(o1))
        a.criticalMode = !std::isfinite(o1) || (std::isfinite(o0) && o0 <= o1) ? 0 : 1;
    return a;
}

}  // namespace flutter::correlation
