// Speed targets of the 2-D aerodynamics: a loop (720 steps x 6 cycles) by time marching in
// < 5 ms, the harmonic version in < 50 us. Frame 8019's motion (10 +- 9.9 deg, k = 0.104) on
// the fitted 2-D curves.
#include "core/aero/SectionHarmonicBalance.h"
#include "core/aero/SectionTimeMarching.h"
#include "core/common/Units.h"

#include <benchmark/benchmark.h>

using namespace flutter::aero;
using flutter::units::degToRad;

static void BM_AeroLoopTimeMarching720x6(benchmark::State& s) {
    const auto curves = naca0012McAlisterStatic();
    const auto on = appendixD();
    const auto m = pitchMotion(degToRad(10), degToRad(9.9), 0.25);
    OneraStationModel model{&curves, &on, 5e5, true, StallCoefficients::Instantaneous};
    for (auto _ : s)
        benchmark::DoNotOptimize(marchHarmonicLoop(m, 0.104, model, {720, 6}).lift.mean);
}
BENCHMARK(BM_AeroLoopTimeMarching720x6)->Unit(benchmark::kMillisecond);

static void BM_AeroLoopHarmonicBalance(benchmark::State& s) {
    const auto curves = naca0012McAlisterStatic();
    const PreparedCurves pc(curves);
    const auto on = appendixD();
    const auto m = pitchMotion(degToRad(10), degToRad(9.9), 0.25);
    for (auto _ : s) {
        const auto r = sectionHarmonics(m, 0.104, pc, on, {true, true, 5e5});
        benchmark::DoNotOptimize(reconstructLoop(m, 0.104, r, 720).cl.back());
    }
}
BENCHMARK(BM_AeroLoopHarmonicBalance)->Unit(benchmark::kMicrosecond);

static void BM_AeroSectionHarmonicsOnly(benchmark::State& s) {
    const auto curves = naca0012McAlisterStatic();
    const PreparedCurves pc(curves);
    const auto on = appendixD();
    const auto m = pitchMotion(degToRad(10), degToRad(9.9), 0.25);
    for (auto _ : s)
        benchmark::DoNotOptimize(sectionHarmonics(m, 0.104, pc, on, {true, true, 5e5}).lift.s);
}
BENCHMARK(BM_AeroSectionHarmonicsOnly)->Unit(benchmark::kMicrosecond);
