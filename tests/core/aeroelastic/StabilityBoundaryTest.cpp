// The stability boundary (StabilityBoundary.h): per root angle the first instability and every
// branch started there with its kind, the continued HB boundary as one of them, and the
// limit-cycle lines from every Hopf onset with their criticality against time marching.
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/aeroelastic/LcoOnsetStart.h"
#include "core/aeroelastic/LcoVerification.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;
using units::degToRad;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}

// Every converged branch cycle is a root of the full HB residual, re-evaluated from its state.
void expectCyclesAreRoots(const AeroelasticModel& m, const StabilityBoundaryPoint& p) {
    for (const StabilityBranch& b : p.branches) {
        if (!b.lco) continue;
        const LcoPoint& c = *b.lco;
        // stateResidual takes the whole state: the amplitude parameter does not enter it.
        const HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, 1.0,
                                        LcoLine::ConstantRootAngle, p.rootAngle, c.state.velocity);
        EXPECT_LT(pb.stateResidual(c.state).lpNorm<Eigen::Infinity>(), 1e-9) << b.origin;
    }
}
}  // namespace

// [0_2/90]s plate: at 0° the torsion-like Hopf point (the U-g flutter) is first and the
// divergence a branch of its own above it; at 2° the first branch is the torsion-like cycle that
// the continued boundary also reaches (one branch, "onset, continued"); at 10° the first is the
// bending-like cycle started at its onset (within 0.1% of the onset speed) and the continued
// torsional boundary is the second branch, 16% higher.
TEST(StabilityBoundary, PlateBranchesPerRootAngle) {
    const StabilityBoundaryResult r = stabilityBoundary(plate(), {0.0, degToRad(2), degToRad(10)});
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    ASSERT_EQ(r.points.size(), 3u);
    for (const auto& p : r.points) {
        ASSERT_NE(p.first(), nullptr);
        EXPECT_EQ(p.first(), &p.branches.front());
        for (size_t i = 1; i < p.branches.size(); ++i) {
            EXPECT_GE(p.branches[i].velocity, p.branches[i - 1].velocity);
            EXPECT_FALSE(p.branches[i].first);
        }
        expectCyclesAreRoots(plate(), p);
    }
    const auto& p0 = r.points[0];
    EXPECT_EQ(p0.first()->kind, InstabilityKind::TorsionLike);
    EXPECT_EQ(p0.first()->origin, "onset, continued");
    ASSERT_EQ(p0.branches.size(), 2u);
    EXPECT_EQ(p0.branches[1].kind, InstabilityKind::Divergence);
    EXPECT_FALSE(p0.branches[1].lco.has_value());
    EXPECT_NEAR(p0.branches[1].velocity, *r.ug.divergenceVelocity, 0.005 * p0.branches[1].velocity);

    const auto& p2 = r.points[1];
    EXPECT_EQ(p2.first()->kind, InstabilityKind::TorsionLike);
    EXPECT_EQ(p2.first()->origin, "onset, continued");
    ASSERT_EQ(r.continued.points.size(), 3u);
    EXPECT_NEAR(p2.first()->velocity, r.continued.points[1].velocity,
                0.005 * r.continued.points[1].velocity);

    const auto& p10 = r.points[2];
    const StabilityBranch& b = *p10.first();
    EXPECT_EQ(b.kind, InstabilityKind::BendingLike);
    EXPECT_EQ(b.origin, "onset");
    ASSERT_TRUE(b.lco.has_value()) << b.status.reason;
    const InstabilityOnset& on = p10.instability.onsets[size_t(b.onset)];
    EXPECT_NEAR(b.velocity, on.velocity, 1e-3 * on.velocity);
    EXPECT_NEAR(b.frequencyHz, on.frequencyHz, 0.01 * on.frequencyHz);
    bool continued = false;
    for (const auto& x : p10.branches)
        if (x.origin.find("continued") != std::string::npos) {
            continued = true;
            EXPECT_EQ(x.kind, InstabilityKind::TorsionLike);
            EXPECT_GT(x.velocity, 1.1 * b.velocity);
        }
    EXPECT_TRUE(continued);
}

// The wash-in wing [−15_2/0]s: the continued boundary cannot leave zero root angle (its
// zero-root-angle start lies at 2.5 U_D, past divergence), so at 1° and 2° the boundary is the
// bending-like cycle at the onset of the steady branch — the same cycle as the older onset start
// (lcoAtSteadyOnset, its own grid search for the onset) to 0.5%.
TEST(StabilityBoundary, WashInWingIsTheBendingOnsetWithoutAskingForIt) {
    const AeroelasticModel m(structure::bundledSpecimen("W-1520"), {});
    const StabilityBoundaryResult r = stabilityBoundary(m, {degToRad(1), degToRad(2)});
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    EXPECT_FALSE(r.continued.status.converged);
    for (const auto& p : r.points) {
        const StabilityBranch& b = *p.first();
        EXPECT_EQ(b.kind, InstabilityKind::BendingLike);
        ASSERT_TRUE(b.lco.has_value()) << b.status.reason;
        const OnsetStart os =
            lcoAtSteadyOnset(m, AmplitudeParameter::TipDeflection, p.rootAngle, 1e-4, r.ug);
        ASSERT_TRUE(os.point.status.converged) << os.point.status.reason;
        EXPECT_NEAR(b.velocity, os.point.state.velocity, 0.005 * b.velocity);
        EXPECT_NEAR(b.frequencyHz, os.point.frequencyHz, 0.005 * b.frequencyHz);
        expectCyclesAreRoots(m, p);
    }
}

// Criticality per onset against the time marching of the full system: P-0290 at 6° the
// torsion-like onset is supercritical and the march keeps its 2° cycle (Floquet: stable); at 2° it
// is subcritical and the march leaves the 2° cycle of that line.
TEST(StabilityBoundary, OnsetLinesStateTheCriticalityTheMarchFinds) {
    for (double deg : {6.0, 2.0}) {
        const std::vector<OnsetLcoLine> lines = lcoLinesFromOnsets(plate(), degToRad(deg));
        ASSERT_FALSE(lines.empty());
        const OnsetLcoLine* t = nullptr;
        for (const auto& l : lines)
            if (l.onset.kind == InstabilityKind::TorsionLike) t = &l;
        ASSERT_NE(t, nullptr) << deg;
        ASSERT_TRUE(t->status.converged) << deg << ": " << t->status.reason;
        EXPECT_EQ(t->parameter, AmplitudeParameter::TipTwist);
        ASSERT_TRUE(t->supercritical.has_value()) << deg;
        const LcoPoint& c = t->points.back();
        EXPECT_NEAR(c.tipTwist.sin, degToRad(2), 1e-12);
        const LcoVerification v = verifyLco(plate(), c);
        if (deg == 6.0) {
            EXPECT_TRUE(*t->supercritical);
            EXPECT_EQ(t->criticality, "supercritical");
            EXPECT_TRUE(v.stayed) << v.note;
            EXPECT_TRUE(v.stable.value_or(false));
        } else {
            EXPECT_FALSE(*t->supercritical);
            EXPECT_EQ(t->criticality, "subcritical");
            EXPECT_FALSE(v.stable.value_or(true)) << v.note;
        }
    }
}

// K22^C on (W-0290 with the demo rig's K22^C = 1.41e5 N/m³): the branches started at the onsets
// at 2° and 5° and the LCO lines from every Hopf onset at 5° converge, each cycle a root of the
// full residual with its cubic terms, each line with a stated criticality.
TEST(StabilityBoundary, CubicStiffenedWingBranchesAndLinesConverge) {
    AeroelasticConfig c;
    c.cubicStiffening = true;
    c.cubicTorsion = 1.41e5;
    const AeroelasticModel m(structure::bundledSpecimen("W-0290"), c);
    StabilityBoundaryOptions o;
    o.continuedBranch = false;  // it stops at 0° with K22^C (FlutterBoundaryTest.cpp)
    const StabilityBoundaryResult r = stabilityBoundary(m, {degToRad(2), degToRad(5)}, o);
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    for (const auto& p : r.points) {
        for (const auto& b : p.branches) {
            if (b.kind != InstabilityKind::Divergence) {
                EXPECT_TRUE(b.lco.has_value()) << b.status.reason;
            }
        }
        expectCyclesAreRoots(m, p);
    }
    const std::vector<OnsetLcoLine> lines = lcoLinesFromOnsets(m, degToRad(5));
    ASSERT_FALSE(lines.empty());
    for (const auto& l : lines) {
        EXPECT_TRUE(l.status.converged) << l.status.reason;
        EXPECT_TRUE(l.supercritical.has_value()) << toString(l.onset.kind);
    }
}

TEST(StabilityBoundary, RejectsBadInput) {
    EXPECT_THROW(stabilityBoundary(plate(), {degToRad(95)}), InputError);
    StabilityBoundaryOptions o;
    o.twistAmplitude = 0;
    EXPECT_THROW(stabilityBoundary(plate(), {0.0}, o), InputError);
    OnsetLcoOptions l;
    l.deflectionAmplitudes.clear();
    EXPECT_THROW(lcoLinesFromOnsets(plate(), degToRad(2), l), InputError);
    l = {};
    l.twistAmplitudes = {0.0};
    EXPECT_THROW(lcoLinesFromOnsets(plate(), degToRad(2), l), InputError);
}
