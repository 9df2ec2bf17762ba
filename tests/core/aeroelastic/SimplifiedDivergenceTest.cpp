// Simplified nonlinear divergence against a direct quadrature of the equilibrium (2-75).
#include "core/aeroelastic/SimplifiedDivergence.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
// q2 − 3Q̃ ∫₀¹ ξ clip(α_R + ξ q2, ±α_s) dξ by composite Simpson (the kink limits it to ~1e-9).
double equilibrium(double q, double Q, double aR, double as) {
    const int n = 200000;
    auto f = [&](double x) { return x * std::clamp(aR + x * q, -as, as); };
    double s = f(0) + f(1);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(double(i) / n);
    return q - 3 * Q * s / (3.0 * n);
}
const double as = units::degToRad(8);  // Figure 5's stall angle
}  // namespace

TEST(SimplifiedDivergence, RootsSatisfyTheQuadratureEquilibrium) {
    for (double aRdeg : {0.0, 1.0, 4.0, -2.0})
        for (double Q : {0.3, 0.9, 1.2, 2.5}) {
            const double aR = units::degToRad(aRdeg);
            const auto roots = simplifiedDivergenceRoots(Q, aR, as);
            ASSERT_FALSE(roots.empty()) << aRdeg << " " << Q;
            for (const auto& r : roots)
                EXPECT_NEAR(equilibrium(r.q2, Q, aR, as), 0.0, 1e-8)
                    << aRdeg << " " << Q << " " << r.q2;
        }
}

// α_R = 0: only the trivial solution below Q̃ = 1; above it three (0 unstable, ± stalled, stable).
TEST(SimplifiedDivergence, ZeroRootAngleHasThreeRootsAboveClassicalDivergence) {
    const auto below = simplifiedDivergenceRoots(0.8, 0.0, as);
    ASSERT_EQ(below.size(), 1u);
    EXPECT_EQ(below[0].q2, 0.0);
    EXPECT_TRUE(below[0].stable);
    const auto above = simplifiedDivergenceRoots(1.5, 0.0, as);
    ASSERT_EQ(above.size(), 3u);
    EXPECT_LT(above[0].q2, 0);
    EXPECT_TRUE(above[0].stable && above[2].stable);
    EXPECT_FALSE(above[1].stable);
    EXPECT_NEAR(above[2].q2, -above[0].q2, 1e-12);
}

// A positive root angle: one stable stalled root above Q̃ = 1 on its own side, with the
// asymptote q2 → (3/2) Q̃ α_s (2-80); the three-root region needs the negative side.
TEST(SimplifiedDivergence, AsymptoteAndLinearBranch) {
    const double aR = units::degToRad(2);
    const auto small = simplifiedDivergenceRoots(0.2, aR, as);
    ASSERT_EQ(small.size(), 1u);
    EXPECT_NEAR(small[0].q2, 1.5 * 0.2 * aR / 0.8, 1e-15);
    const double Q = 200;
    const auto big = simplifiedDivergenceRoots(Q, aR, as);
    EXPECT_NEAR(big.back().q2 / (1.5 * Q * as), 1.0, 1e-3);
    EXPECT_THROW(simplifiedDivergenceRoots(-1, 0, as), InputError);
    EXPECT_THROW(simplifiedDivergenceRoots(1, 0.2, as), InputError);
}
