// The limit cycle started at the steady-branch onset (LcoOnsetStart.h) on the W-1520 wing,
// where the plain Newton start stops at the kinked describing function ("no descent").
#include "core/aeroelastic/LcoOnsetStart.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/LcoVerification.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/NewtonSolver.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;
using namespace flutter::numerics;

namespace {
const AeroelasticModel& wing() {
    static const AeroelasticModel m(structure::bundledSpecimen("W-1520"), {});
    return m;
}
}  // namespace

// Through the public API with the default options (as `analyze lco --start onset` runs it).
// Independent checks of the converged cycle:
//  - its residual, re-evaluated from the returned state, is below the Newton tolerance;
//  - the steady-branch onset (eigenvalues of the linearised time-marching system, no harmonic
//    balance) is the vanishing-amplitude limit: the 0.1 mm cycle lies within 2% of its speed
//    (the onset is located on a 0.01 U_D grid, 0.5% sensitive to it; the cycle's mean tip
//    twist sits past the 10° break while the onset's linearisation is taken before it);
//  - time marching of the full system from the cycle (instantaneous stall coefficients)
//    reproduces it over its first two periods: tip-deflection amplitude within 5% (the HB keeps
//    the first harmonic only), frequency within 1%, before the instability grows;
//  - the cycle speed falls with the amplitude (0.1 → 1 mm: subcritical), so the cycle must be
//    unstable: the 30-period march leaves it, as verifyLco reports.
TEST(LcoOnsetStart, WingBendingCycleFromTheOnsetConvergesAndIsAPeriodicOrbit) {
    const AeroelasticModel& m = wing();
    FlutterBoundaryOptions o;
    o.start = LcoStart::SteadyOnset;
    const double th = units::degToRad(1);
    const LcoLineResult r = lcoLine(m, AmplitudeParameter::TipDeflection,
                                    LcoLine::ConstantRootAngle, th, {1e-4, 1e-3}, o);
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    EXPECT_NE(r.start.find("steady-branch onset"), std::string::npos) << r.start;
    const LcoPoint& p = r.points.front();
    EXPECT_NEAR(p.tipDeflection.sin, 1e-4, 1e-15);

    HarmonicBalanceProblem pb(m, AmplitudeParameter::TipDeflection, 1e-4,
                              LcoLine::ConstantRootAngle, th, p.state.velocity);
    EXPECT_LT(pb.stateResidual(p.state).lpNorm<Eigen::Infinity>(),
              NewtonOptions{}.residualTolerance);

    const OnsetStart os =
        lcoAtSteadyOnset(m, AmplitudeParameter::TipDeflection, th, 1e-4, analyzeUg(m));
    ASSERT_TRUE(os.onset.found);
    EXPECT_NEAR(p.state.velocity, os.onset.velocity, 0.02 * os.onset.velocity);

    AeroelasticTimeSystem sys(m, p.state.velocity, th);
    const double T = 1 / p.frequencyHz;
    const TimeMarchResult tm = timeMarch(sys, sys.stateOnCycle(p.state), 2 * T);
    ASSERT_TRUE(tm.status.converged) << tm.status.reason;
    const CycleMeasures c = measureTail(tm.time, tm.tipDeflection, 2 * T);
    EXPECT_NEAR(c.amplitude, p.tipDeflection.amplitude(), 0.05 * p.tipDeflection.amplitude());
    EXPECT_NEAR(c.frequencyHz, p.frequencyHz, 0.01 * p.frequencyHz);

    EXPECT_LT(r.points[1].state.velocity, p.state.velocity);
    const LcoVerification v = verifyLco(m, p);
    EXPECT_FALSE(v.stayed) << v.note;
    ASSERT_TRUE(v.stable.has_value());
    EXPECT_FALSE(*v.stable);
}

// Which route reached it: the plain start fails on this wing (the reason the homotopy exists),
// and the homotopy starts above the requested amplitude.
TEST(LcoOnsetStart, WingNeedsTheAmplitudeHomotopyPlateDoesNot) {
    const double th = units::degToRad(1);
    const OnsetStart w =
        lcoAtSteadyOnset(wing(), AmplitudeParameter::TipDeflection, th, 1e-4, analyzeUg(wing()));
    ASSERT_TRUE(w.point.status.converged) << w.point.status.reason;
    EXPECT_EQ(w.route.rfind("amplitude homotopy from", 0), 0u) << w.route;
    const AeroelasticModel plate(structure::bundledSpecimen("P-1520"), {});
    const OnsetStart p =
        lcoAtSteadyOnset(plate, AmplitudeParameter::TipDeflection, th, 1e-4, analyzeUg(plate));
    ASSERT_TRUE(p.point.status.converged) << p.point.status.reason;
    EXPECT_EQ(p.route, "direct");
    EXPECT_THROW(
        lcoAtSteadyOnset(plate, AmplitudeParameter::TipDeflection, th, 0.0, analyzeUg(plate)),
        InputError);
}
