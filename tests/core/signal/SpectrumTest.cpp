#include "core/signal/Spectrum.h"
#include "SignalTestSupport.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <complex>

using namespace flutter;
using namespace flutter::signal;

// Second method: the FFT amplitudes equal direct Fourier sums of the windowed, detrended record.
TEST(Spectrum, FftMatchesDirectFourierSums) {
    std::mt19937 rng(1);
    std::vector<double> y = test::synthSine(100, 50.0, 7.3, {0.8, 0.4, 2.0, 0.1, 0.05}, rng);
    const AmplitudeSpectrum s = amplitudeSpectrum(y, 50.0, Window::Hann, 2);
    std::vector<double> x = y;
    detrend(x);
    const std::vector<double> w = windowCoefficients(Window::Hann, x.size());
    double gain = 0;
    for (double v : w) gain += v;
    ASSERT_EQ(s.amplitude.size(), 101u);
    for (std::size_t k : {0u, 1u, 13u, 29u, 30u, 100u}) {
        std::complex<double> X = 0;
        for (std::size_t n = 0; n < x.size(); ++n)
            X += w[n] * x[n] * std::polar(1.0, -2 * units::kPi * k * n / 200.0);
        EXPECT_NEAR(s.amplitude[k], (k == 0 ? 1 : 2) * std::abs(X) / gain, 1e-12) << k;
    }
    EXPECT_NEAR(s.binHz, 0.25, 1e-15);
}

// A sinusoid centred on a bin reads its amplitude (coherent-gain normalisation).
TEST(Spectrum, OnBinAmplitudeIsExact) {
    std::mt19937 rng(1);
    const double fs = 128, f = 8;  // bin 8 of 128 samples
    for (Window w : {Window::Rectangular, Window::Hann}) {
        std::vector<double> y = test::synthSine(128, fs, f, {1.7, 0.3}, rng);
        const AmplitudeSpectrum s = amplitudeSpectrum(y, fs, w, 1, false);
        // The periodic Hann's coherent gain is exactly 1/2 for our symmetric N-1 form only
        // approximately: allow the 1/N difference.
        EXPECT_NEAR(s.amplitude[8], 1.7, w == Window::Hann ? 1.7 * 2.0 / 128 : 1e-12);
    }
}

// Interpolated peak: within 0.05 bin over a sweep of off-bin frequencies (Hann, no padding),
// much better than the bin spacing.
TEST(Spectrum, InterpolatedPeakIsWithinAFractionOfABin) {
    std::mt19937 rng(2);
    const double fs = 200;
    const std::size_t n = 400;  // bin 0.5 Hz
    for (double f = 5.0; f < 6.0; f += 0.0625) {
        std::vector<double> y = test::synthSine(n, fs, f, {1.0, 1.0, 0.5}, rng);
        const SpectralPeak p = findSpectralPeak(y, fs, Window::Hann, 0, 0, 1);
        EXPECT_NEAR(p.frequencyHz, f, 0.05 * 0.5) << f;
    }
}

TEST(Spectrum, BandLimitsThePeakSearch) {
    std::mt19937 rng(3);
    std::vector<double> a = test::synthSine(512, 256, 10, {1.0}, rng),
                        b = test::synthSine(512, 256, 40, {3.0}, rng);
    for (size_t i = 0; i < a.size(); ++i) a[i] += b[i];
    EXPECT_NEAR(findSpectralPeak(a, 256).frequencyHz, 40, 0.05);
    EXPECT_NEAR(findSpectralPeak(a, 256, Window::Hann, 0, 20).frequencyHz, 10, 0.05);
    EXPECT_THROW(findSpectralPeak(a, 256, Window::Hann, 50, 49), InputError);
    EXPECT_THROW(findSpectralPeak({1, 2, 3}, 256), InputError);
    EXPECT_THROW(windowFromString("kaiser"), InputError);
}
