#include "core/calibration/LineFit.h"
#include "core/common/Error.h"
#include "core/numerics/StudentT.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace flutter;
using namespace flutter::calibration;

namespace {
double f_sxx(const std::vector<double>& x) {
    double m = 0, s = 0;
    for (double v : x) m += v / x.size();
    for (double v : x) s += (v - m) * (v - m);
    return s;
}
}  // namespace

// Hand computation: x = 0..4, y = 1,3,2,5,4: x_bar 2, y_bar 3, Sxx 10, Sxy 8, b 0.8, a 1.4,
// residuals -0.4, 0.8, -1.0, 1.2, -0.6, SSE 3.6, s^2 1.2, se(b) sqrt(0.12), se(a) sqrt(0.72),
// Syy 10, R^2 0.64.
TEST(LineFit, HandComputedSmallDataset) {
    LineFitDiagnostics d;
    LineFit f = fitLine({0, 1, 2, 3, 4}, {1, 3, 2, 5, 4}, &d);
    EXPECT_EQ(f.n, 5);
    EXPECT_NEAR(f.slope, 0.8, 1e-14);
    EXPECT_NEAR(f.intercept, 1.4, 1e-14);
    EXPECT_NEAR(f.residualSE, std::sqrt(1.2), 1e-14);
    EXPECT_NEAR(f.slopeSE, std::sqrt(0.12), 1e-14);
    EXPECT_NEAR(f.interceptSE, std::sqrt(0.72), 1e-14);
    EXPECT_NEAR(f.slopeInterceptCov, -2 * 1.2 / 10, 1e-14);
    EXPECT_NEAR(f.rSquared, 0.64, 1e-14);
    const double e[] = {-0.4, 0.8, -1.0, 1.2, -0.6};
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(d.residuals[i], e[i], 1e-14);
    EXPECT_TRUE(d.flagged.empty());
}

// NIST StRD "Norris" (calibration of ozone monitors), certified values to 15 digits.
TEST(LineFit, NistNorrisCertifiedValues) {
    const std::vector<double> y = {0.1,   338.8, 118.1, 888.0, 9.2,   228.1, 668.5, 998.5, 449.1,
                                   778.9, 559.2, 0.3,   0.1,   778.1, 668.8, 339.3, 448.9, 10.8,
                                   557.7, 228.3, 998.0, 888.8, 119.6, 0.3,   0.6,   557.6, 339.3,
                                   888.0, 998.5, 778.9, 10.2,  117.6, 228.9, 668.4, 449.2, 0.2};
    const std::vector<double> x = {0.2,   337.4, 118.2, 884.6, 10.1,  226.5, 666.3, 996.3, 448.6,
                                   777.0, 558.2, 0.4,   0.6,   775.5, 666.9, 338.0, 447.5, 11.6,
                                   556.0, 228.1, 995.8, 887.6, 120.2, 0.3,   0.3,   556.8, 339.1,
                                   887.2, 999.0, 779.0, 11.1,  118.3, 229.2, 669.1, 448.9, 0.5};
    LineFit f = fitLine(x, y);
    EXPECT_NEAR(f.intercept, -0.262323073774029, 1e-12);
    EXPECT_NEAR(f.slope, 1.00211681802045, 1e-13);
    EXPECT_NEAR(f.interceptSE, 0.232818234301152, 1e-12);
    EXPECT_NEAR(f.slopeSE, 0.429796848199937e-3, 1e-15);
    EXPECT_NEAR(f.residualSE, 0.884796396144373, 1e-12);
    EXPECT_NEAR(f.rSquared, 0.999993745883712, 1e-13);
}

// Externally studentised residuals by a second method: refit without point i and divide the
// deleted prediction error by its own standard error s_(i) sqrt(1 + 1/(n-1) + (x_i -
// x_bar_(i))^2/Sxx_(i)).
TEST(LineFit, StudentizedResidualsEqualDeletedPredictionErrors) {
    std::vector<double> x = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    std::vector<double> y = {0.1, 1.9, 4.2, 5.8, 8.3, 9.9, 12.1, 14.2, 15.7};
    LineFitDiagnostics d;
    fitLine(x, y, &d);
    for (size_t i = 0; i < x.size(); ++i) {
        std::vector<double> xi = x, yi = y;
        xi.erase(xi.begin() + i);
        yi.erase(yi.begin() + i);
        LineFit g = fitLine(xi, yi);
        const double dx = x[i] - g.meanX;
        const double se = g.residualSE * std::sqrt(1 + 1.0 / g.n + dx * dx / g.sxx);
        EXPECT_NEAR(d.studentizedResiduals[i], (y[i] - g.predict(x[i])) / se, 1e-10) << i;
    }
}

TEST(LineFit, OutlierIsFlaggedButKept) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0, 0.01);
    std::vector<double> x, y;
    for (int i = 0; i < 12; ++i) {
        x.push_back(i * 0.005);
        y.push_back(2.0 + 40.0 * x.back() + noise(rng));
    }
    y[5] += 0.2;  // a 20-sigma misreading
    LineFitDiagnostics d;
    LineFit f = fitLine(x, y, &d);
    ASSERT_EQ(d.flagged.size(), 1u);
    EXPECT_EQ(d.flagged[0], 5);
    EXPECT_EQ(f.n, 12);
    EXPECT_GT(std::fabs(d.studentizedResiduals[5]), 3.0);
}

// The Fieller endpoints satisfy their defining equation |y0 - a - b x| = t s sqrt(1/m + 1/n +
// (x - x_bar)^2/Sxx), and for a precise fit the interval tends to the delta-method one.
TEST(LineFit, CalibrationIntervalEndpointsSolveTheDefiningEquation) {
    LineFit f = fitLine({0, 1, 2, 3, 4, 5}, {0.2, 2.1, 3.8, 6.3, 7.9, 10.1});
    const double y0 = 7.0;
    for (int m : {1, 3}) {
        Interval iv = calibrationInterval(f, y0, 0.95, m);
        ASSERT_TRUE(iv.bounded);
        const double t = stats::studentTQuantile(0.975, f.n - 2);
        for (double x : {iv.lower, iv.upper}) {
            const double dx = x - f.meanX;
            EXPECT_NEAR(std::fabs(y0 - f.predict(x)),
                        t * f.residualSE * std::sqrt(1.0 / m + 1.0 / f.n + dx * dx / f.sxx), 1e-10);
        }
        EXPECT_LT(iv.lower, iv.estimate);
        EXPECT_GT(iv.upper, iv.estimate);
        const double dx = iv.estimate - f.meanX;
        const double approx =
            t * f.residualSE / f.slope * std::sqrt(1.0 / m + 1.0 / f.n + dx * dx / f.sxx);
        EXPECT_NEAR(iv.upper - iv.lower, 2 * approx, 0.02 * approx);
    }
}

TEST(LineFit, CalibrationIntervalIsUnboundedForAnInsignificantSlope) {
    LineFit f = fitLine({0, 1, 2, 3}, {1.0, -1.0, 1.2, -0.9});
    EXPECT_FALSE(calibrationInterval(f, 0.0).bounded);
}

// Monte-Carlo (seeded): the reported standard errors match the scatter of the estimates, and
// the 95% slope, prediction and calibration intervals cover 95% of the time
// (binomial 3-sigma band for 4000 trials: +-0.010).
TEST(LineFit, MonteCarloStandardErrorsAndCoverage) {
    std::mt19937 rng(20261214);
    const double a = 0.3, b = -25.0, sigma = 0.05;
    const std::vector<double> x = {0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07};
    const int trials = 4000;
    std::normal_distribution<double> noise(0, sigma);
    double sumB = 0, sumB2 = 0, sumSE2 = 0;
    int coverSlope = 0, coverPred = 0, coverCal = 0;
    const double x0 = 0.062;
    std::vector<double> y(x.size());
    for (int k = 0; k < trials; ++k) {
        for (size_t i = 0; i < x.size(); ++i) y[i] = a + b * x[i] + noise(rng);
        LineFit f = fitLine(x, y);
        sumB += f.slope;
        sumB2 += f.slope * f.slope;
        sumSE2 += f.slopeSE * f.slopeSE;
        const double t = stats::studentTQuantile(0.975, f.n - 2);
        if (std::fabs(f.slope - b) <= t * f.slopeSE) ++coverSlope;
        const double yNew = a + b * x0 + noise(rng);
        Interval p = predictionInterval(f, x0);
        if (yNew >= p.lower && yNew <= p.upper) ++coverPred;
        Interval c = calibrationInterval(f, yNew);
        if (c.bounded && x0 >= c.lower && x0 <= c.upper) ++coverCal;
    }
    const double meanB = sumB / trials, varB = sumB2 / trials - meanB * meanB;
    const double trueVar = sigma * sigma / f_sxx(x);
    EXPECT_NEAR(meanB, b, 4 * std::sqrt(trueVar / trials));
    EXPECT_NEAR(varB / trueVar, 1.0, 0.07);  // sd of a variance estimate: sqrt(2/4000) = 0.022
    EXPECT_NEAR(sumSE2 / trials / trueVar, 1.0, 0.02);  // E[s^2] = sigma^2
    EXPECT_NEAR(coverSlope / double(trials), 0.95, 0.010);
    EXPECT_NEAR(coverPred / double(trials), 0.95, 0.010);
    EXPECT_NEAR(coverCal / double(trials), 0.95, 0.010);
}

TEST(LineFit, RejectsDegenerateInput) {
    EXPECT_THROW(fitLine({1, 2}, {1, 2}), InputError);
    EXPECT_THROW(fitLine({1, 1, 1}, {1, 2, 3}), InputError);
    EXPECT_THROW(fitLine({1, 2, 3}, {1, 2}), InputError);
    EXPECT_THROW(fitLine({1, 2, NAN}, {1, 2, 3}), InputError);
    LineFit f = fitLine({0, 1, 2}, {0, 1, 2.1});
    EXPECT_THROW(calibrationInterval(f, 1.0, 1.5), InputError);
    EXPECT_THROW(calibrationInterval(f, 1.0, 0.95, 0), InputError);
}
