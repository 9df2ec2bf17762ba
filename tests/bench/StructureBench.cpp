// Structure: K/M assembly of the Ritz model (5 modes), the free-vibration eigen-solution, and the
// static Newton solve with cubic torsion stiffening (P+1520: bending-torsion coupled, K22^C =
// 2e5 N/m^3, 2 N + 0.1 N m at the tip, as in tests/core/structure/StaticSolverTest.cpp).
#include "core/laminate/Material.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/Specimen.h"
#include "core/structure/StaticSolver.h"
#include "core/structure/StructuralModel.h"

#include <benchmark/benchmark.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
StructuralModel model(const char* code, double cubic = 0) {
    StructuralOptions o;
    o.modes = 5;
    if (cubic > 0) o.cubicStiffening = true, o.cubicTorsion = cubic;
    return buildStructuralModel(bundledSpecimen(code), laminate::MaterialLibrary::bundled(), o);
}
}  // namespace

// Plate (one span segment pair) and the wing with its NACA fairing (more η quadrature work).
static void BM_StructureAssembleKM5Modes(benchmark::State& s, const char* code) {
    const Specimen spec = bundledSpecimen(code);
    const auto& lib = laminate::MaterialLibrary::bundled();
    StructuralOptions o;
    o.modes = 5;
    for (auto _ : s) benchmark::DoNotOptimize(buildStructuralModel(spec, lib, o).K(0, 0));
}
BENCHMARK_CAPTURE(BM_StructureAssembleKM5Modes, plate_P_0290, "P-0290")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StructureAssembleKM5Modes, wing_W_0290, "W-0290")
    ->Unit(benchmark::kMicrosecond);

static void BM_StructureEigen5Modes(benchmark::State& s) {
    const StructuralModel m = model("P+1520");
    for (auto _ : s) benchmark::DoNotOptimize(freeVibration(m).omega2(0));
}
BENCHMARK(BM_StructureEigen5Modes)->Unit(benchmark::kMicrosecond);

static void BM_StructureStaticNewtonCubic(benchmark::State& s) {
    const StructuralModel m = model("P+1520", 2e5);
    const TipLoad load{2.0, 0.1};
    int iterations = 0;
    for (auto _ : s) {
        const StaticResult r = solveStatic(m, load);
        iterations = r.status.iterations;
        benchmark::DoNotOptimize(r.tipTwist);
    }
    s.counters["newton_iterations"] = iterations;
}
BENCHMARK(BM_StructureStaticNewtonCubic)->Unit(benchmark::kMicrosecond);
