// Cubic torsional stiffening K22^C (2-13) end to end on the bundled set (docs/calibration.md §7,
// docs/validation-aeroelastic.md, stability boundary): with a K22^C that doubles K22 at 20 deg
// of tip twist in the 5-mode Ritz model (the simulated rig's rule, db/SimulatedCampaign.h;
// 7.9e4–3.3e5 N/m³ over the ten wings), the stability boundary (the first instability and every
// branch started at an onset), and every LCO line from the Hopf onsets converge at 0, 1, 2, 5,
// 10 deg. The HB boundary continued in root angle from the zero-root-angle U-g point reaches
// 10 deg where it can and says why where it cannot (second test).
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/common/Units.h"
#include "core/structure/StaticSolver.h"
#include "core/structure/StructuralModel.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <string>

using namespace flutter;
using units::degToRad;

namespace {
// K22^C doubling the torsional stiffness at 20 deg of tip twist: K22^C q_t² = K22 there.
double rigRuleK22c(const structure::Specimen& sp) {
    structure::StructuralOptions so;
    so.modes = 5;
    const auto m = structure::buildStructuralModel(sp, laminate::MaterialLibrary::bundled(), so);
    const int t = m.torsionIndex;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m.size());
    e(t) = 1;
    const double qt = degToRad(20.0) / structure::tipTwist(m, e);
    return m.K(t, t) / (qt * qt);
}

aeroelastic::AeroelasticModel cubicModel(const structure::Specimen& sp) {
    aeroelastic::AeroelasticConfig cfg;
    cfg.cubicStiffening = true;
    cfg.cubicTorsion = rigRuleK22c(sp);
    return aeroelastic::AeroelasticModel(sp, cfg);
}

const std::vector<double> kAngles{0, degToRad(1.0), degToRad(2.0), degToRad(5.0), degToRad(10.0)};
}  // namespace

TEST(CubicStiffening, BoundaryBranchesAndLinesConvergeOnEveryBundledSpecimen) {
    for (const auto& sp : structure::bundledSpecimens()) {
        SCOPED_TRACE(sp.code);
        const auto m = cubicModel(sp);
        EXPECT_GT(m.structure().cubicTorsion, 7e4);
        const auto b = aeroelastic::stabilityBoundary(m, kAngles);
        EXPECT_TRUE(b.status.converged) << b.status.reason;
        ASSERT_EQ(b.points.size(), kAngles.size());
        for (const auto& p : b.points) {
            SCOPED_TRACE(std::to_string(units::radToDeg(p.rootAngle)) + " deg");
            ASSERT_TRUE(p.first());
            EXPECT_TRUE(p.instability.status.converged) << p.instability.status.reason;
            for (const auto& br : p.branches) {
                if (br.kind != aeroelastic::InstabilityKind::Divergence) {
                    EXPECT_TRUE(br.status.converged) << br.origin << ": " << br.status.reason;
                }
            }
            const auto lines = aeroelastic::lcoLinesFromOnsets(m, p.rootAngle);
            for (const auto& l : lines) {
                EXPECT_TRUE(l.status.converged) << l.status.reason;
                for (const auto& pt : l.points) EXPECT_TRUE(pt.status.converged);
                EXPECT_FALSE(l.criticality.empty());
            }
        }
    }
}

// The HB boundary continued in root angle from the zero-root-angle U-g point (FlutterBoundary.h)
// with K22^C on. It reaches 10 deg on the six wings whose divergence lies above their U-g flutter
// at 0 deg or within 5% below it (the wash-out wings, both plates [0_2/90]s and [90/0_2]s, W-0290
// and W-9002): near divergence a small root angle already twists the wing by degrees (P-0290 at
// 0.05 deg: 1.8 deg at its U-g speed), and the step from 0 deg only converges from that twisted
// mean, or through the restart at the onset on the steady branch connected to rest (W-0290
// reaches 1 deg so). Where it continues, it is a cycle on the physical branch, so it starts at
// or above the first instability (the lowest onset; 0.5%: the onsets' 0.01 m/s bracket and the
// 0.05 deg cycle's amplitude). On the four wash-in wings whose divergence lies below 40% of the
// U-g flutter speed (P-1520, P-3020, W-1520, W-3020: 14-21 against 49-65 m/s) it stops
// at 0 deg and says why: the cycle started at the U-g point is about the undeflected state, past
// divergence statically unstable, while at any non-zero root angle the steady state connected
// to rest is the diverged branch (24-32 deg of tip twist at the U-g speed), about which no
// torsion-like cycle connects; there the first instability (bending-like) is the boundary.
TEST(CubicStiffening, ContinuedBoundaryReachesTenDegreesOrSaysWhyNot) {
    const std::vector<std::string> pastDivergence{"P-1520", "P-3020", "W-1520", "W-3020"};
    for (const auto& sp : structure::bundledSpecimens()) {
        SCOPED_TRACE(sp.code);
        const auto b = aeroelastic::stabilityBoundary(cubicModel(sp), kAngles);
        const auto& c = b.continued;
        ASSERT_FALSE(c.ug.flutter.empty());
        const double uf = c.ug.flutter.front().velocity;
        ASSERT_EQ(b.points.size(), kAngles.size());
        for (const auto& p : b.points) ASSERT_TRUE(p.first());
        const bool stops = std::find(pastDivergence.begin(), pastDivergence.end(), sp.code) !=
                           pastDivergence.end();
        if (stops) {
            ASSERT_TRUE(c.ug.divergenceVelocity);
            EXPECT_LT(*c.ug.divergenceVelocity, 0.4 * uf);
            EXPECT_FALSE(c.status.converged);
            EXPECT_EQ(c.status.code, SolverReason::WrongBranch);
            EXPECT_EQ(c.points.size(), 1u);  // 0 deg only
            EXPECT_NE(c.status.reason.find("continuation stopped at root angle 0 deg"),
                      std::string::npos)
                << c.status.reason;
            EXPECT_NE(c.status.reason.find("the mean left the steady branch connected to rest"),
                      std::string::npos)
                << c.status.reason;
            EXPECT_NE(c.status.reason.find("lies above the divergence speed"), std::string::npos)
                << c.status.reason;
            continue;
        }
        if (c.ug.divergenceVelocity) EXPECT_GT(*c.ug.divergenceVelocity, 0.95 * uf);
        EXPECT_TRUE(c.status.converged) << c.status.reason;
        ASSERT_EQ(c.points.size(), kAngles.size());
        for (size_t i = 1; i < kAngles.size(); ++i) {
            SCOPED_TRACE(std::to_string(units::radToDeg(kAngles[i])) + " deg");
            EXPECT_NEAR(c.points[i].rootAngle, kAngles[i], 1e-12);
            EXPECT_GE(c.points[i].velocity, (1 - 0.005) * b.points[i].first()->velocity);
        }
    }
}
