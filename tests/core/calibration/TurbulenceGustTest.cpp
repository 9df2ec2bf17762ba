// The simulated rig's turbulence (TurbulenceGust.h) and its entry into the time marching: the
// stated RMS and band, the interpolation against the exact sum, and the response linear in the
// gust where the wing is linear.
#include "core/calibration/TurbulenceGust.h"

#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/signal/Spectrum.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>

using namespace flutter;
using namespace flutter::calibration;

namespace {
TurbulenceOptions options(double rmsDeg, unsigned seed = 1) {
    TurbulenceOptions o;
    o.rmsAngleRad = units::degToRad(rmsDeg);
    o.minFrequencyHz = 2;
    o.maxFrequencyHz = 60;
    o.seed = seed;
    return o;
}
}  // namespace

// Over a long record the sample variance is σ²: N = 400 cosines of equal amplitude give
// var = σ² exactly in the time average over many beat periods; over 200 s its scatter (a
// chi-square on ≈ 2 B T = 23 200 degrees of freedom of a flat band B = 58 Hz) is below 1%, so 3%.
TEST(TurbulenceGust, SampleRmsIsTheStatedRms) {
    const auto o = options(0.2);
    const TurbulenceGust g(o, 200);
    double s2 = 0, m = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double a = g.at(i * 1e-3).alpha;
        m += a / n;
        s2 += a * a / n;
    }
    EXPECT_NEAR(std::sqrt(s2 - m * m), o.rmsAngleRad, 0.03 * o.rmsAngleRad);
    EXPECT_LT(std::abs(m), 0.05 * o.rmsAngleRad);
}

// The spectrum lies in the band: the Hann-windowed spectrum of 64 s at 500 Hz has under 0.5% of its
// power below 1.5 Hz or above 65 Hz (the Hann window's leakage of a flat band edge).
TEST(TurbulenceGust, PowerLiesInTheStatedBand) {
    const TurbulenceGust g(options(0.1), 64);
    const double fs = 500;
    std::vector<double> y;
    for (int i = 0; i < 64 * 500; ++i) y.push_back(g.at(i / fs).alpha);
    const auto s = signal::amplitudeSpectrum(y, fs);
    double inBand = 0, outside = 0;
    for (size_t k = 1; k < s.amplitude.size(); ++k) {
        const double f = k * s.binHz, p = s.amplitude[k] * s.amplitude[k];
        (f < 1.5 || f > 65 ? outside : inBand) += p;
    }
    EXPECT_LT(outside, 0.005 * (inBand + outside));
}

// Cubic Hermite between grid points of 20 per period of f_hi against the exact sum: below
// 1e-4 σ in the value and 1e-3 σ ω_hi in the rate; the rate is the derivative of the value
// (central difference of the exact sum, h = 1e-6 s: truncation (ωh)²/6 ≈ 1e-7).
TEST(TurbulenceGust, InterpolationFollowsTheExactSum) {
    const auto o = options(0.3);
    const TurbulenceGust g(o, 5);
    const double wHi = 2 * units::kPi * o.maxFrequencyHz;
    double worstValue = 0, worstRate = 0, worstFd = 0;
    for (int i = 0; i < 4000; ++i) {
        const double t = 0.0012345 + i * 1.1e-3;
        const auto a = g.at(t), e = g.exact(t);
        worstValue = std::max(worstValue, std::abs(a.alpha - e.alpha));
        worstRate = std::max(worstRate, std::abs(a.rate - e.rate));
        const double h = 1e-6;
        const double fd = (g.exact(t + h).alpha - g.exact(t - h).alpha) / (2 * h);
        worstFd = std::max(worstFd, std::abs(fd - e.rate));
    }
    EXPECT_LT(worstValue, 1e-4 * o.rmsAngleRad);
    EXPECT_LT(worstRate, 1e-3 * o.rmsAngleRad * wHi);
    EXPECT_LT(worstFd, 1e-6 * o.rmsAngleRad * wHi);
}

TEST(TurbulenceGust, SeedDrawsTheGustAndBadOptionsAreRefused) {
    const TurbulenceGust a(options(0.1, 1), 2), b(options(0.1, 1), 2), c(options(0.1, 2), 2);
    EXPECT_EQ(a.at(0.7).alpha, b.at(0.7).alpha);
    EXPECT_NE(a.at(0.7).alpha, c.at(0.7).alpha);
    auto refused = [](TurbulenceOptions o, const std::string& field) {
        try {
            TurbulenceGust(o, 1);
            ADD_FAILURE() << field << " accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    };
    auto o = options(0.1);
    o.rmsAngleRad = 0;
    refused(o, "turbulence RMS angle");
    o = options(0.1);
    o.maxFrequencyHz = 1;
    refused(o, "turbulence band upper edge");
    o = options(0.1);
    o.components = 3;
    refused(o, "turbulence components");
}

// The gust enters the marched system as an angle of attack: a zero gust is the undisturbed
// march bit for bit, and below flutter on the attached branch (P+1520 at 0 deg, 12 m/s, 0.01 deg
// RMS: far from stall) the deviation from the steady state is linear in the gust — doubling σ
// doubles it to 1e-5 (the quadratic part of the drag and the kinematics at 1e-4 rad).
TEST(TurbulenceGust, MarchedResponseIsLinearInASmallGust) {
    const auto m = std::make_shared<const aeroelastic::AeroelasticModel>(
        structure::bundledSpecimen("P+1520"), aeroelastic::AeroelasticConfig{});
    const double U = 12;
    const aeroelastic::AeroelasticTimeSystem sys(*m, U, 0.0);
    const auto steady = aeroelastic::solveSteady(*m, U, 0.0);
    ASSERT_TRUE(steady.status.converged);
    const Eigen::VectorXd x0 = sys.steadyState(steady.q);
    aeroelastic::TimeMarchOptions o;
    o.stepsPerSecond = 4000;
    const auto plain = aeroelastic::timeMarch(sys, x0, 0.5, o);
    o.gust = [](double) { return aeroelastic::GustSample{}; };
    const auto zero = aeroelastic::timeMarch(sys, x0, 0.5, o);
    ASSERT_EQ(plain.tipTwist.size(), zero.tipTwist.size());
    for (size_t i = 0; i < plain.tipTwist.size(); ++i)
        ASSERT_EQ(plain.tipTwist[i], zero.tipTwist[i]) << i;
    auto deviation = [&](double rmsDeg) {
        auto go = o;
        go.gust = TurbulenceGust(options(rmsDeg, 5), 0.5).signal();
        const auto r = aeroelastic::timeMarch(sys, x0, 0.5, go);
        std::vector<double> d;
        for (double v : r.tipTwist) d.push_back(v - steady.tipTwist);
        return d;
    };
    const auto one = deviation(0.01), two = deviation(0.02);
    double peak = 0, worst = 0;
    for (size_t i = 0; i < one.size(); ++i) {
        peak = std::max(peak, std::abs(one[i]));
        worst = std::max(worst, std::abs(two[i] - 2 * one[i]));
    }
    EXPECT_GT(peak, 1e-5);  // the gust moves the wing
    EXPECT_LT(worst, 1e-5 * peak);
}
