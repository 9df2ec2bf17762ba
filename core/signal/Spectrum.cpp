#include "core/signal/Spectrum.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>

namespace flutter::signal {

Window windowFromString(const std::string& s) {
    if (s == "hann" || s == "hanning") return Window::Hann;
    if (s == "rectangular" || s == "none") return Window::Rectangular;
    throw InputError("window", s, "must be hann or rectangular");
}

std::vector<double> windowCoefficients(Window w, std::size_t n) {
    std::vector<double> c(n, 1.0);
    if (w == Window::Hann && n > 1)
        for (std::size_t i = 0; i < n; ++i)
            c[i] = 0.5 - 0.5 * std::cos(2.0 * units::kPi * i / (n - 1));
    return c;
}

void detrend(std::vector<double>& x) {
    const std::size_t n = x.size();
    if (n < 2) {
        if (n == 1) x[0] = 0;
        return;
    }
    const double mi = 0.5 * (n - 1);
    double my = 0, sxy = 0, sxx = 0;
    for (double v : x) my += v;
    my /= n;
    for (std::size_t i = 0; i < n; ++i) {
        sxy += (i - mi) * (x[i] - my);
        sxx += (i - mi) * (i - mi);
    }
    const double b = sxy / sxx;
    for (std::size_t i = 0; i < n; ++i) x[i] -= my + b * (i - mi);
}

AmplitudeSpectrum amplitudeSpectrum(std::vector<double> x, double fs, Window w, int zeroPad,
                                    bool removeTrend) {
    requirePositive("sample rate [Hz]", fs);
    if (zeroPad < 1)
        throw InputError("zero padding factor", InputError::str(zeroPad), "must be at least 1");
    if (x.size() < 2)
        throw InputError("signal length", InputError::str(x.size()), "needs at least 2 samples");
    const std::size_t n = x.size();
    if (removeTrend) detrend(x);
    const std::vector<double> win = windowCoefficients(w, n);
    double gain = 0;
    for (std::size_t i = 0; i < n; ++i) {
        x[i] *= win[i];
        gain += win[i];
    }
    const std::size_t nfft = n * static_cast<std::size_t>(zeroPad);
    x.resize(nfft, 0.0);
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> X;
    fft.fwd(X, x);
    AmplitudeSpectrum s;
    s.binHz = fs / nfft;
    s.amplitude.resize(nfft / 2 + 1);
    for (std::size_t k = 0; k <= nfft / 2; ++k)
        s.amplitude[k] = (k == 0 ? 1.0 : 2.0) * std::abs(X[k]) / gain;
    return s;
}

SpectralPeak findSpectralPeak(const std::vector<double>& x, double fs, Window w, double minHz,
                              double maxHz, int zeroPad) {
    if (x.size() < 8)
        throw InputError("signal length", InputError::str(x.size()), "needs at least 8 samples");
    const AmplitudeSpectrum s = amplitudeSpectrum(x, fs, w, zeroPad);
    const std::size_t last = s.amplitude.size() - 1;  // Nyquist bin, excluded
    std::size_t k0 = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(minHz / s.binHz)));
    std::size_t k1 = maxHz > 0
                         ? std::min(last - 1, static_cast<std::size_t>(std::floor(maxHz / s.binHz)))
                         : last - 1;
    if (k0 > k1)
        throw InputError("frequency band [Hz]",
                         InputError::str(minHz) + " to " + InputError::str(maxHz),
                         "holds no spectral bin");
    std::size_t kp = k0;
    for (std::size_t k = k0; k <= k1; ++k)
        if (s.amplitude[k] > s.amplitude[kp]) kp = k;
    SpectralPeak p;
    p.bin = kp;
    p.amplitude = s.amplitude[kp];
    double delta = 0;
    const double am = s.amplitude[kp - 1], a0 = s.amplitude[kp], ap = s.amplitude[kp + 1];
    if (am > 0 && a0 > 0 && ap > 0) {
        const double lm = std::log(am), l0 = std::log(a0), lp = std::log(ap);
        const double den = lm - 2 * l0 + lp;
        if (den < 0) delta = std::clamp(0.5 * (lm - lp) / den, -0.5, 0.5);
    }
    p.frequencyHz = (kp + delta) * s.binHz;
    return p;
}

}  // namespace flutter::signal
