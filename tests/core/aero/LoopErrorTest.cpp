#include "core/aero/LoopError.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;
using flutter::units::radToDeg;

namespace {
// An elliptic loop α = α0 + A sin φ, C = c0 + B sin φ + D cos φ sampled at n points.
LoopSamples ellipse(int n, double a0, double A, double c0, double B, double D) {
    LoopSamples L;
    for (int i = 0; i < n; ++i) {
        const double p = 2 * kPi * i / n;
        L.alpha.push_back(a0 + A * std::sin(p));
        L.cl.push_back(c0 + B * std::sin(p) + D * std::cos(p));
        L.cm.push_back(0.0);
    }
    return L;
}
}  // namespace

TEST(LoopError, PointsOnTheLoopHaveOnlyTheInterpolationError) {
    const double a0 = degToRad(10), A = degToRad(10);
    const auto L = ellipse(720, a0, A, 1.0, 0.8, 0.3);
    std::vector<LoopPoint> pts;
    for (int i = 0; i < 50; ++i) {
        const double p = 0.1 + 2 * kPi * i / 50.3;
        pts.push_back(
            {radToDeg(a0 + A * std::sin(p)), 1.0 + 0.8 * std::sin(p) + 0.3 * std::cos(p)});
    }
    const auto r = loopResiduals(L.alpha, L.cl, pts);
    // Chord error of a linear interpolation of a curve with ~unit curvature on steps of
    // 2π/720 in φ: ≤ h²/8 · max|d²C/dφ²| ≈ 8e-5 (larger near the ends, where α turns).
    for (double x : r) EXPECT_LT(std::abs(x), 1e-4);
}

TEST(LoopError, DistanceIsToTheNearestBranch) {
    const double a0 = degToRad(10), A = degToRad(10);
    const auto L = ellipse(720, a0, A, 1.0, 0.8, 0.3);
    // At α = α0 the branches are at C = 1 ± 0.3 (cos φ = ±1). A point at 1.1 is 0.2 from the
    // upper branch (φ = 0) and 0.4 from the lower one.
    const auto r = loopResiduals(
        L.alpha, L.cl, {{radToDeg(a0), 1.1}, {radToDeg(a0), 0.6}, {radToDeg(a0 + 2 * A), 1.0}});
    EXPECT_NEAR(r[0], 1.1 - 1.3, 1e-12);
    EXPECT_NEAR(r[1], 0.6 - 0.7, 1e-12);
    // Beyond the swing: compared with the predicted value at the swing's end (C = 1.8).
    EXPECT_NEAR(r[2], 1.0 - 1.8, 1e-12);
    const auto s = errorStats(r);
    EXPECT_NEAR(s.max, 0.8, 1e-12);
    EXPECT_NEAR(s.rms, std::sqrt((0.04 + 0.01 + 0.64) / 3), 1e-12);
}

TEST(LoopError, NeedsAFineLoop) {
    AirfoilFrame f;
    f.cl = {{5.0, 0.5}};
    EXPECT_THROW(loopError(ellipse(360, 0.1, 0.1, 0, 1, 0), f), flutter::InputError);
    EXPECT_NO_THROW(loopError(ellipse(720, 0.1, 0.1, 0, 1, 0), f));
}
