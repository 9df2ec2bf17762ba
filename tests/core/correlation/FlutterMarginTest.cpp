#include "core/correlation/FlutterMargin.h"
#include "TypicalSection.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/signal/ModalIdentification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace flutter;
using namespace flutter::correlation;
using flutter::units::kPi;

namespace {

// Coefficients (1, A₃, A₂, A₁, A₀) of Π (s − λ) over λ = β₁ ± iω₁, β₂ ± iω₂, multiplied out
// numerically (no closed form shared with the code under test).
std::vector<double> quarticFromPoles(double b1, double w1, double b2, double w2) {
    std::vector<std::complex<double>> c{1.0};
    for (std::complex<double> r : {std::complex<double>(b1, w1), std::complex<double>(b1, -w1),
                                   std::complex<double>(b2, w2), std::complex<double>(b2, -w2)}) {
        std::vector<std::complex<double>> next(c.size() + 1, 0.0);
        for (std::size_t k = 0; k < c.size(); ++k) next[k] += c[k], next[k + 1] -= r * c[k];
        c = next;
    }
    std::vector<double> out;
    for (auto v : c) out.push_back(v.real());
    return out;
}

// Routh–Hurwitz Δ₃ / A₃² of a monic quartic (1, A₃, A₂, A₁, A₀).
double routhMargin(const std::vector<double>& a) {
    const double a3 = a[1], a2 = a[2], a1 = a[3], a0 = a[4];
    return (a3 * a2 * a1 - a1 * a1 - a0 * a3 * a3) / (a3 * a3);
}

// Characteristic polynomial (monic, highest power first) by Faddeev–LeVerrier: independent of
// any eigenvalue solver.
std::vector<double> characteristicPolynomial(const Eigen::Matrix4d& a) {
    std::vector<double> c(5, 0.0);
    c[0] = 1.0;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (int k = 1; k <= 4; ++k) {
        m = a * m + c[std::size_t(k - 1)] * Eigen::Matrix4d::Identity();
        c[std::size_t(k)] = -(a * m).trace() / k;
    }
    return c;
}

// The two oscillatory modes of the typical section at q, as exact estimates (no uncertainty):
// f = |λ|/2π, ζ = −Re λ/|λ|, the lower frequency first.
std::pair<ModeEstimate, ModeEstimate> exactModes(const test::TypicalSection& t, double q) {
    const Eigen::Vector4cd e = t.eigenvalues(q);
    std::vector<ModeEstimate> m;
    for (int i = 0; i < 4; ++i)
        if (e(i).imag() > 0)
            m.push_back({std::abs(e(i)) / (2 * kPi), -e(i).real() / std::abs(e(i))});
    EXPECT_EQ(m.size(), 2u) << "q = " << q;
    if (m[0].frequencyHz > m[1].frequencyHz) std::swap(m[0], m[1]);
    return {m[0], m[1]};
}

double marginOf(const std::pair<ModeEstimate, ModeEstimate>& m) {
    return flutterMargin(m.first, m.second).value;
}

}  // namespace

// F in the factored form equals the Routh–Hurwitz discriminant Δ₃/A₃² of the quartic with
// those roots (multiplied out numerically), for stable and unstable pairs; its sign is the
// stability of the pair and it vanishes with either decay rate.
TEST(FlutterMargin, FactoredFormIsTheNormalisedRouthDiscriminant) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> w(20, 250), beta(-15, 15);
    for (int k = 0; k < 200; ++k) {
        const double w1 = w(rng), w2 = w(rng), b1 = beta(rng), b2 = beta(rng);
        if (std::fabs(b1 + b2) < 0.5) continue;
        const double f = flutterMarginParameter(b1, w1, b2, w2);
        const double routh = routhMargin(quarticFromPoles(b1, w1, b2, w2));
        EXPECT_NEAR(f, routh, 1e-9 * std::max(1.0, std::fabs(routh))) << b1 << " " << b2;
        if (b1 < 0 && b2 < 0) {
            EXPECT_GT(f, 0);
        } else if ((b1 < 0) != (b2 < 0)) {
            EXPECT_LT(f, 0);
        }
    }
    EXPECT_EQ(flutterMarginParameter(0.0, 60.0, -3.0, 190.0), 0.0);
    EXPECT_EQ(flutterMarginParameter(-2.0, 60.0, 0.0, 190.0), 0.0);
}

TEST(FlutterMargin, GradientMatchesCentralDifferences) {
    const double x[4] = {-2.1, 58.0, -5.7, 191.0};
    const Eigen::Vector4d g = flutterMarginGradient(x[0], x[1], x[2], x[3]);
    for (int i = 0; i < 4; ++i) {
        double p[4] = {x[0], x[1], x[2], x[3]}, m[4] = {x[0], x[1], x[2], x[3]};
        const double h = 1e-5 * std::max(1.0, std::fabs(x[i]));
        p[i] += h, m[i] -= h;
        const double fd = (flutterMarginParameter(p[0], p[1], p[2], p[3]) -
                           flutterMarginParameter(m[0], m[1], m[2], m[3])) /
                          (2 * h);
        EXPECT_NEAR(g(i), fd, 1e-6 * std::fabs(fd)) << i;
    }
}

// The propagated standard error of F against the scatter of F over Gaussian draws of the two
// modes' (f, ζ) with those standard errors (small, so first order holds), with and without an
// f–ζ correlation: within 3% (20 000 draws: the scatter's own sd is 0.5%).
TEST(FlutterMargin, StandardErrorMatchesMonteCarlo) {
    for (double rho : {0.0, 0.6}) {
        ModeEstimate a{9.4, 0.05, 0.01, 0.002, rho}, b{30.1, 0.025, 0.03, 0.001, -rho};
        const MarginValue v = flutterMargin(a, b);
        std::mt19937 rng(3);
        std::normal_distribution<double> g(0, 1);
        double s = 0, s2 = 0;
        const int n = 20000;
        for (int k = 0; k < n; ++k) {
            ModeEstimate x = a, y = b;
            const double u1 = g(rng), u2 = g(rng), u3 = g(rng), u4 = g(rng);
            x.frequencyHz += a.frequencySE * u1;
            x.dampingRatio += a.dampingSE * (rho * u1 + std::sqrt(1 - rho * rho) * u2);
            y.frequencyHz += b.frequencySE * u3;
            y.dampingRatio += b.dampingSE * (-rho * u3 + std::sqrt(1 - rho * rho) * u4);
            const double f = flutterMargin(x, y).value;
            s += f, s2 += f * f;
        }
        const double sd = std::sqrt(s2 / n - (s / n) * (s / n));
        EXPECT_NEAR(v.standardError / sd, 1.0, 0.03) << "rho " << rho;
    }
}

// On the typical section F from the exact eigenvalues is a quadratic in q (to rounding): the
// quadratic through three of seven points predicts the other four; and F equals Δ₃/A₃² of the
// state matrix's characteristic polynomial (Faddeev–LeVerrier, no eigenvalues).
TEST(FlutterMargin, TypicalSectionMarginIsQuadraticInDynamicPressure) {
    const test::TypicalSection t;
    const double qf = t.flutterDynamicPressure(100, 3000);
    std::vector<double> q, f;
    for (double r : {0.2, 0.35, 0.5, 0.6, 0.75, 0.85, 0.95}) {
        q.push_back(r * qf);
        f.push_back(marginOf(exactModes(t, r * qf)));
        EXPECT_NEAR(f.back(), routhMargin(characteristicPolynomial(t.stateMatrix(r * qf))),
                    1e-8 * std::fabs(f.back()));
    }
    // Lagrange quadratic through points 0, 3, 6.
    auto quad = [&](double x) {
        const int i = 0, j = 3, k = 6;
        return f[i] * (x - q[j]) * (x - q[k]) / ((q[i] - q[j]) * (q[i] - q[k])) +
               f[j] * (x - q[i]) * (x - q[k]) / ((q[j] - q[i]) * (q[j] - q[k])) +
               f[k] * (x - q[i]) * (x - q[j]) / ((q[k] - q[i]) * (q[k] - q[j]));
    };
    const double scale = *std::max_element(f.begin(), f.end());
    for (int i : {1, 2, 4, 5})
        EXPECT_NEAR(f[std::size_t(i)], quad(q[std::size_t(i)]), 1e-9 * scale);
    EXPECT_GT(f.front(), f.back());
    EXPECT_GT(f.back(), 0);
}

// The margin's zero, fitted to exact subcritical points (20% to 90% of the flutter dynamic
// pressure), is the flutter dynamic pressure found by bisection on the eigenvalues' real
// parts, to 1e-7; its velocity is √(2q/ρ).
TEST(FlutterMargin, TypicalSectionOnsetIsTheFlutterDynamicPressure) {
    const test::TypicalSection t;
    const double qf = t.flutterDynamicPressure(100, 3000);
    EXPECT_GT(t.largestRealPart(1.001 * qf), 0);
    EXPECT_LT(t.largestRealPart(0.999 * qf), 0);
    std::vector<MarginPoint> pts;
    for (double r : {0.2, 0.4, 0.55, 0.7, 0.8, 0.9}) {
        const auto m = exactModes(t, r * qf);
        pts.push_back({r * qf, m.first, m.second, std::nullopt});
    }
    FlutterMarginOptions o;
    o.airDensity = t.rho;
    const FlutterMarginAnalysis a = analyzeFlutterMargin(pts, o);
    ASSERT_EQ(a.fromMargin.status.code, SolverReason::Converged) << a.fromMargin.status.reason;
    EXPECT_NEAR(a.fromMargin.dynamicPressurePa, qf, 1e-7 * qf);
    EXPECT_LE(a.fromMargin.lowerPa, qf);
    EXPECT_GE(a.fromMargin.upperPa, qf);
    EXPECT_NEAR(a.fromMargin.velocity, std::sqrt(2 * qf / t.rho), 1e-6);
    // The torsion-like mode (the higher frequency) is the one that flutters.
    const auto beyond = exactModes(t, 1.01 * qf);
    EXPECT_LT(beyond.second.dampingRatio, 0);
    EXPECT_GT(beyond.first.dampingRatio, 0);
}

// The damping extrapolation, the second estimate: exact for a damping trend that is a
// quadratic in q; on the typical section it names the torsion-like mode critical.
TEST(FlutterMargin, DampingExtrapolationOfTheCriticalMode) {
    // ζ₂(q) = 0.03 + 2e-5 q − 4e-8 q² has its zero at q = (2e-5 + √(4e-10 + 4.8e-9))/8e-8.
    const double root = (2e-5 + std::sqrt(4e-10 + 4 * 4e-8 * 0.03)) / (2 * 4e-8);
    std::vector<MarginPoint> pts;
    for (double q : {100.0, 200.0, 300.0, 400.0, 500.0, 600.0}) {
        const double z2 = 0.03 + 2e-5 * q - 4e-8 * q * q;
        pts.push_back({q, {9.3, 0.05 + 1e-5 * q}, {30.0 - 0.004 * q, z2}, std::nullopt});
    }
    const FlutterMarginAnalysis a = analyzeFlutterMargin(pts);
    EXPECT_NEAR(a.fromDamping[1].dynamicPressurePa, root, 1e-9 * root);
    EXPECT_EQ(a.fromDamping[0].status.code, SolverReason::NoSolution);  // rising: no zero
    EXPECT_EQ(a.criticalMode, 1);

    const test::TypicalSection t;
    const double qf = t.flutterDynamicPressure(100, 3000);
    pts.clear();
    for (double r : {0.5, 0.6, 0.7, 0.8, 0.9}) {
        const auto m = exactModes(t, r * qf);
        pts.push_back({r * qf, m.first, m.second, std::nullopt});
    }
    const FlutterMarginAnalysis s = analyzeFlutterMargin(pts);
    EXPECT_EQ(s.criticalMode, 1);
    // The torsion-like damping is not a quadratic in q (it peaks and falls): the damping
    // estimate is off by more than F's, which is exact.
    const double dampingError = std::fabs(s.fromDamping[1].dynamicPressurePa - qf) / qf;
    const double marginError = std::fabs(s.fromMargin.dynamicPressurePa - qf) / qf;
    EXPECT_LT(marginError, 1e-7);
    EXPECT_GT(dampingError, marginError);
    EXPECT_LT(dampingError, 0.1);
}

// Coverage: with each point's (f, ζ) drawn around the exact modes with the stated standard
// errors, the 95% onset interval contains the flutter dynamic pressure in 95% of 400 trials
// (between 91.5% and 98.5%: three binomial standard deviations).
TEST(FlutterMargin, OnsetIntervalCoversTheFlutterPoint) {
    const test::TypicalSection t;
    const double qf = t.flutterDynamicPressure(100, 3000);
    std::vector<std::pair<ModeEstimate, ModeEstimate>> exact;
    const std::vector<double> ratios{0.3, 0.45, 0.6, 0.7, 0.8, 0.9};
    for (double r : ratios) exact.push_back(exactModes(t, r * qf));
    std::mt19937 rng(11);
    std::normal_distribution<double> g(0, 1);
    int covered = 0, converged = 0;
    const int trials = 400;
    for (int k = 0; k < trials; ++k) {
        std::vector<MarginPoint> pts;
        for (std::size_t i = 0; i < ratios.size(); ++i) {
            ModeEstimate a = exact[i].first, b = exact[i].second;
            a.frequencySE = 0.002 * a.frequencyHz, b.frequencySE = 0.002 * b.frequencyHz;
            a.dampingSE = 0.004, b.dampingSE = 0.0015;
            a.frequencyHz += a.frequencySE * g(rng), b.frequencyHz += b.frequencySE * g(rng);
            a.dampingRatio += a.dampingSE * g(rng), b.dampingRatio += b.dampingSE * g(rng);
            pts.push_back({ratios[i] * qf, a, b, std::nullopt});
        }
        const OnsetPrediction o = analyzeFlutterMargin(pts).fromMargin;
        if (!std::isfinite(o.dynamicPressurePa)) continue;
        ++converged;
        if (o.lowerPa <= qf && qf <= o.upperPa) ++covered;
    }
    EXPECT_GE(converged, trials * 0.98);
    const double coverage = double(covered) / trials;
    EXPECT_GT(coverage, 0.915);
    EXPECT_LT(coverage, 0.985);
}

// Closed loop on the typical section: turbulence-driven records (120 s at 200 Hz, 5% noise) at
// 50–90% of the flutter dynamic pressure, each identified (SSI-cov) and the pair's F fitted
// with the identification's covariance: in every one of 8 seeded series the predicted onset
// lies within 5% of the flutter dynamic pressure, and its 95% interval contains it in all but
// at most one. (The bending-like mode is heavily damped here, ζ 0.15–0.26; where it is not
// identified the run drops out, and a series needs four runs.)
TEST(FlutterMargin, ClosedLoopOnTheTypicalSection) {
    const test::TypicalSection t;
    const double qf = t.flutterDynamicPressure(100, 3000);
    signal::ModalIdentificationOptions o;
    o.minFrequencyHz = 5;
    o.maxFrequencyHz = 45;
    o.maxDampingRatio = 0.4;
    o.modes = {{"1B", 5, 16}, {"1T", 18, 40}};
    int usable = 0, covered = 0;
    for (unsigned seed = 0; seed < 8; ++seed) {
        std::mt19937 rng(10 + seed);
        std::vector<MarginPoint> pts;
        for (double r : {0.5, 0.6, 0.7, 0.8, 0.9}) {
            const auto id =
                signal::identifyOutputOnly(t.turbulenceResponse(r * qf, 120, 200, 0.05, rng), o);
            if (id.status.code != SolverReason::Converged) continue;
            const auto& b = id.modes[0];
            const auto& s = id.modes[1];
            pts.push_back({r * qf,
                           {b.frequencyHz, b.dampingRatio, b.frequencySE, b.dampingSE},
                           {s.frequencyHz, s.dampingRatio, s.frequencySE, s.dampingSE},
                           Eigen::Matrix4d(id.covariance)});
        }
        if (pts.size() < 4) continue;
        ++usable;
        const OnsetPrediction m = analyzeFlutterMargin(pts).fromMargin;
        EXPECT_NEAR(m.dynamicPressurePa, qf, 0.05 * qf) << "seed " << seed;
        if (m.lowerPa <= qf && qf <= m.upperPa) ++covered;
    }
    EXPECT_GE(usable, 6);
    EXPECT_GE(covered, usable - 1);
}

TEST(FlutterMargin, DegenerateSeriesAreReportedWithACode) {
    const ModeEstimate a{9.3, 0.05, 0.01, 0.002}, b{30.0, 0.02, 0.03, 0.001};
    // Two points: no quadratic.
    FlutterMarginAnalysis two = analyzeFlutterMargin({{100, a, b, {}}, {200, a, b, {}}});
    EXPECT_EQ(two.fromMargin.status.code, SolverReason::NoSolution);
    EXPECT_NE(two.fromMargin.status.reason.find("needs at least 3"), std::string::npos);
    // Damping rising with q: F grows, no zero.
    std::vector<MarginPoint> rising;
    for (double q : {100.0, 200.0, 300.0, 400.0}) {
        ModeEstimate x = a, y = b;
        x.dampingRatio += 1e-4 * q, y.dampingRatio += 1e-4 * q;
        rising.push_back({q, x, y, {}});
    }
    const FlutterMarginAnalysis r = analyzeFlutterMargin(rising);
    EXPECT_EQ(r.fromMargin.status.code, SolverReason::NoSolution);
    EXPECT_EQ(r.criticalMode, -1);
    // Bad input names the field.
    try {
        analyzeFlutterMargin({{-5, a, b, {}}, {100, a, b, {}}, {200, a, b, {}}});
        FAIL() << "negative dynamic pressure accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "point 1 dynamic pressure [Pa]");
    }
    ModeEstimate bad = a;
    bad.dampingRatio = 1.2;
    EXPECT_THROW(flutterMargin(bad, b), InputError);
    bad = a;
    bad.dampingSE = -1;
    EXPECT_THROW(flutterMargin(bad, b), InputError);
    FlutterMarginOptions o;
    o.coverage = 1.0;
    EXPECT_THROW(analyzeFlutterMargin({}, o), InputError);
}

TEST(FlutterMargin, VelocityIsTheDynamicPressuresInverse) {
    EXPECT_NEAR(velocityFromDynamicPressure(0.5 * 1.226 * 25.0 * 25.0, 1.226), 25.0, 1e-12);
    EXPECT_THROW(velocityFromDynamicPressure(100, 0), InputError);
}
