// Verification of harmonic-balance limit cycles by time marching and Floquet multipliers
// (LcoVerification.h): a stable cycle is kept, an unstable one left, and the two verdicts agree.
#include "core/aeroelastic/LcoVerification.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}
LcoPoint lcoAt(double rootDeg, double ampDeg) {
    std::vector<double> amps{units::degToRad(0.05)};
    for (double a = 1; a <= ampDeg + 1e-9; a += 1) amps.push_back(units::degToRad(a));
    const LcoLineResult r = lcoLine(plate(), AmplitudeParameter::TipTwist,
                                    LcoLine::ConstantRootAngle, units::degToRad(rootDeg), amps);
    EXPECT_TRUE(r.status.converged) << r.status.reason;
    return r.points.back();
}
}  // namespace

// A stable cycle ([0_2/90]s plate, θ_R = 6°, 2° tip twist: U rises with amplitude) — the march
// from it stays on it (amplitude within 5%, same frequency within 1%), Floquet says stable.
TEST(LcoVerification, StableHbCycleIsKeptAndFloquetAgrees) {
    const LcoPoint p = lcoAt(6, 2);
    const LcoVerification v = verifyLco(plate(), p);
    ASSERT_TRUE(v.stayed) << v.note;
    EXPECT_LT(std::abs(v.amplitudeDifference), 0.05);
    EXPECT_LT(std::abs(v.frequencyDifference), 0.01);
    EXPECT_LT(std::abs(v.meanDifference), 0.05 * std::abs(v.hb.mean));
    ASSERT_TRUE(v.floquet);
    EXPECT_LT(v.floquet->trivial, 0.01);  // the phase multiplier is 1 on a periodic orbit
    EXPECT_TRUE(v.stable.value());
}

// An unstable cycle (θ_R = 2°, 4° tip twist: U falls with amplitude, a subcritical branch) —
// the march leaves it, and the Floquet multipliers about the HB cycle say unstable too.
TEST(LcoVerification, UnstableHbCycleIsLeftAndFloquetAgrees) {
    const LcoPoint p = lcoAt(2, 4);
    LcoVerificationOptions o;
    o.floquet = false;
    const LcoVerification v = verifyLco(plate(), p, o);
    EXPECT_FALSE(v.stayed);
    EXPECT_FALSE(v.stable.value_or(true));
    AeroelasticTimeSystem sys(plate(), p.state.velocity, p.state.rootAngle);
    const FloquetResult f =
        floquetMultipliers(sys, sys.stateOnCycle(p.state), 1 / p.frequencyHz, 200);
    EXPECT_FALSE(f.stable);
    EXPECT_GT(f.largestNonTrivial, 1.05);
}

TEST(LcoVerification, RejectsAnUnconvergedCycleAndTooFewCycles) {
    LcoPoint p;
    p.status.stop(SolverReason::MaxIterations, "iteration limit");
    EXPECT_THROW(verifyLco(plate(), p), InputError);
    const LcoPoint q = lcoAt(6, 1);
    LcoVerificationOptions o;
    o.cycles = 3;
    EXPECT_THROW(verifyLco(plate(), q, o), InputError);
}
