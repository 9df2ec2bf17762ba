// Cubic torsional stiffening K22^C (2-13) end to end on the bundled set (docs/calibration.md §7,
// docs/validation-aeroelastic.md, stability boundary): with a K22^C that doubles K22 at 20 deg
// of tip twist in the 5-mode Ritz model (the simulated rig's rule, db/SimulatedCampaign.h;
// 7.9e4–3.3e5 N/m³ over the ten wings), the stability boundary (the first instability and every
// branch started at an onset), and every LCO line from the Hopf onsets converge at 0, 1, 2, 5,
// 10 deg. The HB boundary continued in root angle from the zero-root-angle U-g point does not
// (disabled test below).
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/common/Units.h"
#include "core/structure/StaticSolver.h"
#include "core/structure/StructuralModel.h"

#include <gtest/gtest.h>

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

// Known limitation (core/aeroelastic, FlutterBoundary.h): with K22^C on, the HB boundary
// continued in root angle from the zero-root-angle U-g point stops at 0 deg on eight of the ten
// wings — WrongBranch on the six whose divergence lies below the U-g flutter at 0 deg (W-0290,
// W-9002, the wash-in wings: no steady branch connected to rest at the U-g speed, or the mean
// leaves it) and a Newton step without descent on the two plates [0_2/90]s and [90/0_2]s. Only
// the wash-out wings (P+1520, W+1520) reach 10 deg. The first-instability boundary above does not
// depend on it. The stop depends on the first step: W-0290 with its K22^C fitted in the demo
// campaign reaches 2 deg in one step from 0 (what the report asks for a 2 deg series) but not
// through 1 deg (what the GUI's boundary plot asks for, angles 1, 2): its plot is then empty.
// Run with --gtest_also_run_disabled_tests.
TEST(CubicStiffening, DISABLED_ContinuedBoundaryReachesTenDegreesOnEveryBundledSpecimen) {
    for (const auto& sp : structure::bundledSpecimens()) {
        SCOPED_TRACE(sp.code);
        const auto b = aeroelastic::stabilityBoundary(cubicModel(sp), kAngles);
        EXPECT_TRUE(b.continued.status.converged) << b.continued.status.reason;
        EXPECT_EQ(b.continued.points.size(), kAngles.size());
    }
}
