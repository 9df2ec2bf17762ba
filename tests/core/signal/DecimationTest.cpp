#include "core/signal/Decimation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <complex>
#include <random>

using namespace flutter;
using namespace flutter::signal;

namespace {
// |H(f)| of the taps by direct summation, f in cycles per input sample.
double gain(const std::vector<double>& h, double f) {
    std::complex<double> s = 0;
    for (std::size_t n = 0; n < h.size(); ++n)
        s += h[n] * std::polar(1.0, -2 * units::kPi * f * double(n));
    return std::abs(s);
}
}  // namespace

TEST(Decimation, FactorKeepsTheBandFlat) {
    EXPECT_EQ(decimationFactor(2000, 45), 11);  // 181.8 Hz ≥ 4 × 45 Hz; 12 would give 166.7
    EXPECT_EQ(decimationFactor(200, 45), 1);
    EXPECT_EQ(decimationFactor(2000, 0), 1);
    EXPECT_THROW(decimationFactor(0, 45), InputError);
    EXPECT_THROW(decimationFilter(0), InputError);
}

// The square-root raised cosine: flat within 1e-3 up to fs'/4, down ≥ 34 dB from 3fs'/4 to
// the input Nyquist, and |H|² a Nyquist spectrum: the taps' autocorrelation vanishes at the
// multiples of D (white noise stays white after decimation) to 5e-4 of its value at 0.
TEST(Decimation, PassbandStopbandAndWhiteNoise) {
    for (int d : {4, 11}) {
        const std::vector<double> h = decimationFilter(d);
        for (double f = 0; f <= 0.25 / d; f += 0.01 / d) EXPECT_NEAR(gain(h, f), 1.0, 1e-3) << f;
        for (double f = 0.75 / d; f <= 0.5; f += 0.005) EXPECT_LT(gain(h, f), 0.02) << f;
        double a0 = 0;
        for (double v : h) a0 += v * v;
        for (std::size_t m = 1; m * std::size_t(d) < h.size(); ++m) {
            double a = 0;
            for (std::size_t j = 0; j + m * std::size_t(d) < h.size(); ++j)
                a += h[j] * h[j + m * d];
            EXPECT_LT(std::fabs(a), 5e-4 * a0) << "D " << d << " lag " << m;
        }
    }
}

// A damped complex exponential μⁿ through the filter-and-decimate is again one, with the pole
// μ^D: the system's poles survive decimation exactly.
TEST(Decimation, PolesMoveToTheirDthPower) {
    const int d = 7;
    const std::complex<double> mu = std::polar(0.9995, 0.04);
    std::vector<std::vector<double>> x(2, std::vector<double>(3000));
    std::complex<double> z = 1.0;
    for (std::size_t n = 0; n < 3000; ++n, z *= mu) x[0][n] = z.real(), x[1][n] = z.imag();
    const auto y = decimate(x, d);
    ASSERT_EQ(y[0].size(), Decimator::outputCount(3000, d));
    const std::complex<double> muD = std::pow(mu, double(d));
    for (std::size_t k = 0; k + 1 < y[0].size(); ++k) {
        const std::complex<double> a(y[0][k], y[1][k]), b(y[0][k + 1], y[1][k + 1]);
        EXPECT_LT(std::abs(b / a - muD), 1e-12);
    }
}

TEST(Decimation, StreamingMatchesTheWholeRecord) {
    std::mt19937 rng(2);
    std::normal_distribution<double> g(0, 1);
    const int d = 5;
    std::vector<std::vector<double>> x(2, std::vector<double>(1234));
    for (auto& c : x)
        for (double& v : c) v = g(rng);
    const auto whole = decimate(x, d);
    Decimator s(d, 2);
    std::vector<double> out;
    std::size_t k = 0;
    for (std::size_t n = 0; n < 1234; ++n) {
        const double frame[2] = {x[0][n], x[1][n]};
        if (s.push(frame, out)) {
            ASSERT_LT(k, whole[0].size());
            EXPECT_NEAR(out[0], whole[0][k], 1e-14);
            EXPECT_NEAR(out[1], whole[1][k], 1e-14);
            ++k;
        }
    }
    EXPECT_EQ(k, whole[0].size());
}
