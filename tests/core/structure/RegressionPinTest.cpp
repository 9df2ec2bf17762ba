// REGRESSION PINS, not independent checks: the values below are what this implementation
// computed (commit "structure: regression pins") once every independent test in this folder
// passed (closed forms, limits, seed integrals, reciprocity, Cardano, eigen vs Newton). They
// guard against unintended changes; a deliberate model change updates them with a note.
#include "core/structure/FreeVibration.h"
#include "core/structure/StaticSolver.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
StructuralModel bundled(const char* code) {
    return buildStructuralModel(bundledSpecimen(code), laminate::MaterialLibrary::bundled());
}
void expectRel(double actual, double pinned, const char* what) {
    EXPECT_NEAR(actual, pinned, 1e-6 * std::abs(pinned)) << what;
}
}  // namespace

TEST(RegressionPin, PlateP0290FiveModeFrequencies) {
    // expected: about 11.0, 39.7, 69.2 and 133 Hz with the literature AS4/3501-6 data.
    const VibrationModes v = freeVibration(bundled("P-0290"));
    const double pinned[5] = {11.042514924, 39.6460921858, 69.193615458, 133.362635296,
                              492.681332932};
    for (int k = 0; k < 5; ++k) expectRel(v.frequenciesHz(k), pinned[k], "P-0290 frequency");
}

TEST(RegressionPin, WingW0290FiveModeFrequencies) {
    // uses the assumed HD-300 foam placeholder: pins the implementation, not the physics
    const VibrationModes v = freeVibration(bundled("W-0290"));
    const double pinned[5] = {10.5132524265, 48.4277083292, 67.1176460914, 159.149972642,
                              689.873943022};
    for (int k = 0; k < 5; ++k) expectRel(v.frequenciesHz(k), pinned[k], "W-0290 frequency");
}

TEST(RegressionPin, PlateP1520UnitTipForce) {
    const StaticResult r = solveStatic(bundled("P+1520"), {1.0, 0.0});
    expectRel(r.tipDeflection, 0.0468179205678, "tip deflection [m]");
    expectRel(r.tipTwist, -0.179624949859, "tip twist [rad]");
}
