#pragma once
// Ordinary least-squares straight line y = intercept + slope x, with the statistics a
// calibration needs (docs/calibration.md, "Static calibration"):
//   x_bar, y_bar, Sxx = sum (x - x_bar)^2, Sxy, slope b = Sxy/Sxx, intercept a = y_bar - b x_bar
//   s^2 = SSE/(n-2),  se(b) = s/sqrt(Sxx),  se(a) = s sqrt(1/n + x_bar^2/Sxx),
//   cov(a, b) = -x_bar s^2/Sxx,  R^2 = 1 - SSE/Syy,
//   leverage h_i = 1/n + (x_i - x_bar)^2/Sxx,
//   externally studentised residual t_i = e_i / (s_(i) sqrt(1 - h_i)),
//     s_(i)^2 = ((n-2) s^2 - e_i^2/(1-h_i)) / (n-3)  (the fit without point i).
// The fit keeps n, x_bar, Sxx and s so that it can be stored and used again (inverse
// prediction) without the points.
#include <vector>

namespace flutter::calibration {

struct LineFit {
    double slope = 0, intercept = 0;
    double slopeSE = 0, interceptSE = 0, slopeInterceptCov = 0;
    double rSquared = 0;
    double residualSE = 0;  // s, with n - 2 degrees of freedom
    int n = 0;
    double meanX = 0, meanY = 0, sxx = 0;

    double predict(double x) const { return intercept + slope * x; }
    // Classical inverse x = (y - intercept)/slope.
    double inverse(double y) const { return (y - intercept) / slope; }
    int degreesOfFreedom() const { return n - 2; }
};

struct LineFitDiagnostics {
    std::vector<double> residuals;             // e_i = y_i - a - b x_i
    std::vector<double> leverage;              // h_i
    std::vector<double> studentizedResiduals;  // externally studentised t_i (0 where undefined)
    std::vector<int> flagged;                  // indices with |t_i| > threshold (kept in the fit)
};

// Fits the line; needs n >= 3 points and x not all equal (InputError otherwise).
// `diagnostics` (optional) receives residuals and outlier flags at |t_i| > flagThreshold.
LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y,
                LineFitDiagnostics* diagnostics = nullptr, double flagThreshold = 3.0);

// A two-sided interval [lower, upper] at a stated confidence.
struct Interval {
    double estimate = 0, lower = 0, upper = 0;
    bool bounded = true;  // false when the Fieller interval is unbounded (slope not significant)
};

// Prediction interval for a new single observation y at x:
//   y_hat +- t s sqrt(1 + 1/n + (x - x_bar)^2/Sxx).
Interval predictionInterval(const LineFit& fit, double x, double confidence = 0.95);

// Inverse prediction (calibration interval) for x given the mean y0 of m new readings: the set
// of x whose prediction interval for a mean of m readings contains y0 (Fieller's theorem):
//   g = t^2 s^2 / (b^2 Sxx),  x0 = (y0 - a)/b,
//   x in x_bar + [ (x0 - x_bar) +- (t s/|b|) sqrt((1-g)(1/m + 1/n) + (x0 - x_bar)^2/Sxx) ] / (1 -
//   g)
// When g >= 1 the slope is not significantly non-zero and the set is unbounded (bounded =
// false, lower/upper = -inf/+inf).
Interval calibrationInterval(const LineFit& fit, double y0, double confidence = 0.95, int m = 1);

}  // namespace flutter::calibration
