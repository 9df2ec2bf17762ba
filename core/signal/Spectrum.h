#pragma once
// Windowed amplitude spectrum (Eigen's FFT) and its peak, refined between bins.
//   X_k = sum_n w_n x_n e^{-2 pi i k n / N_fft},  amplitude_k = 2 |X_k| / sum_n w_n
// (so that a sinusoid of amplitude a centred on a bin reads a). x is detrended (least-squares
// line removed) before windowing so that offset and drift do not leak into the low bins.
// Peak refinement: Gaussian (quadratic on the log magnitude) interpolation through the peak
// bin k and its neighbours,
//   delta = 0.5 (ln a_{k-1} - ln a_{k+1}) / (ln a_{k-1} - 2 ln a_k + ln a_{k+1}),
//   f = (k + delta) fs / N_fft,
// which is exact for a Gaussian window and within a few hundredths of a bin for Hann.
#include <cstddef>
#include <string>
#include <vector>

namespace flutter::signal {

enum class Window { Rectangular, Hann };
Window windowFromString(const std::string& s);  // "rectangular" or "hann"

std::vector<double> windowCoefficients(Window w, std::size_t n);

// Removes the least-squares line a + b n from x (in place).
void detrend(std::vector<double>& x);

struct AmplitudeSpectrum {
    double binHz = 0;               // fs / N_fft
    std::vector<double> amplitude;  // bins 0 .. N_fft/2
};

// zeroPad >= 1: the FFT length is zeroPad * x.size() (finer bins to interpolate on).
AmplitudeSpectrum amplitudeSpectrum(std::vector<double> x, double sampleRateHz,
                                    Window w = Window::Hann, int zeroPad = 1,
                                    bool removeTrend = true);

struct SpectralPeak {
    double frequencyHz = 0;  // interpolated
    double amplitude = 0;    // peak bin amplitude
    std::size_t bin = 0;
};

// Peak of the amplitude spectrum in [minHz, maxHz] (maxHz <= 0: Nyquist), bins 0 and N/2
// excluded. InputError for fewer than 8 samples or an empty band.
SpectralPeak findSpectralPeak(const std::vector<double>& x, double sampleRateHz,
                              Window w = Window::Hann, double minHz = 0.0, double maxHz = 0.0,
                              int zeroPad = 2);

}  // namespace flutter::signal
