// Stall Fourier coefficients (model.md §7, (2-47)-(2-54)): the closed form against an FFT of the
// sampled ΔC(α0 + αv sin φ) — the same three harmonics (mean, sin φ, cos 2φ) of the Appendix C
// wing lift curve at α0 = 15°, αv = 9.9° (deep in the stall regions). The FFT's error against
// the closed form is reported as a counter (max over the three harmonics): ΔC has slope
// breaks, so the sampled harmonics converge only like 1/N²; N = 4096 is what the tests use to
// agree to 1e-5.
#include "core/aero/StallFourier.h"
#include "core/aero/StaticCurve.h"
#include "core/common/Units.h"

#include <benchmark/benchmark.h>
#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <utility>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;

namespace {
const double kAlpha0 = degToRad(15), kAlphaV = degToRad(9.9);

PhaseHarmonics byFft(const StaticCurve& c, int n, Eigen::FFT<double>& fft, std::vector<double>& x,
                     std::vector<std::complex<double>>& X) {
    x.resize(std::size_t(n));
    for (int i = 0; i < n; ++i)
        x[std::size_t(i)] = c.stallDeviation(kAlpha0 + kAlphaV * std::sin(2 * kPi * i / n));
    fft.fwd(X, x);
    return {X[0].real() / n, -2 * X[1].imag() / n, 2 * X[2].real() / n};
}
}  // namespace

static void BM_FourierClosedForm(benchmark::State& s) {
    const StaticCurve c = appendixCWing().lift;
    const auto pieces = stallPieces(c);
    for (auto _ : s) benchmark::DoNotOptimize(phaseHarmonics(pieces, kAlpha0, kAlphaV).first);
}
BENCHMARK(BM_FourierClosedForm)->Unit(benchmark::kMicrosecond);

// Including the piece construction from the curve (what stallHarmonics(curve, ...) does).
static void BM_FourierClosedFormFromCurve(benchmark::State& s) {
    const StaticCurve c = appendixCWing().lift;
    for (auto _ : s) benchmark::DoNotOptimize(stallHarmonics(c, kAlpha0, kAlphaV, 0.0).v);
}
BENCHMARK(BM_FourierClosedFormFromCurve)->Unit(benchmark::kMicrosecond);

static void BM_FourierFftOfSampledCurve(benchmark::State& s) {
    const StaticCurve c = appendixCWing().lift;
    const int n = int(s.range(0));
    const PhaseHarmonics exact = phaseHarmonics(stallPieces(c), kAlpha0, kAlphaV);
    Eigen::FFT<double> fft;
    std::vector<double> x;
    std::vector<std::complex<double>> X;
    PhaseHarmonics h;
    for (auto _ : s) {
        h = byFft(c, n, fft, x, X);
        benchmark::DoNotOptimize(std::as_const(h.first));  // see BenchMain.cpp
    }
    s.counters["max_abs_error"] =
        std::max({std::abs(h.mean - exact.mean), std::abs(h.first - exact.first),
                  std::abs(h.second - exact.second)});
}
BENCHMARK(BM_FourierFftOfSampledCurve)
    ->Arg(64)
    ->Arg(256)
    ->Arg(1024)
    ->Arg(4096)
    ->Unit(benchmark::kMicrosecond);
