// Time marching of the full aeroelastic system (TimeMarching.h): its equilibria and the growth
// or decay of a small disturbance on either side of flutter.
#include "core/aeroelastic/TimeMarching.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/UgFlutter.h"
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
}  // namespace

// The steady state is an equilibrium of the marched system: a march from the steady solution
// (below stall) stays there.
TEST(TimeMarching, SteadySolutionIsAnEquilibrium) {
    const double U = 15, th = units::degToRad(3);
    const SteadyPoint s = solveSteady(plate(), U, th);
    ASSERT_TRUE(s.status.converged);
    AeroelasticTimeSystem sys(plate(), U, th);
    const Eigen::VectorXd dx = sys.derivative(sys.steadyState(s.q));
    EXPECT_LT(dx.head(4).cwiseAbs().maxCoeff(), 1e-9 * s.q.norm() * U / plate().semiChord());
    EXPECT_LT(dx.tail(dx.size() - 4).cwiseAbs().maxCoeff(), 1e-10);
}

// Below and above the U-g flutter speed a small disturbance decays or grows ([+15_2/0]s: no
// divergence to get in the way).
TEST(TimeMarching, SmallDisturbanceDecaysBelowAndGrowsAboveFlutter) {
    const AeroelasticModel m(structure::bundledSpecimen("P+1520"), {});
    const UgResult ug = analyzeUg(m);
    const double uf = ug.flutter.front().velocity;
    for (double r : {0.9, 1.1}) {
        AeroelasticTimeSystem sys(m, r * uf, 0.0);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.size());
        x[1] = 1e-5;
        const TimeMarchResult h =
            timeMarch(sys, x, 0.15);  // ~4 cycles, before stall limits the growth
        ASSERT_TRUE(h.status.converged) << r << ": " << h.status.reason;
        const CycleMeasures early = measureTail(
            std::vector<double>(h.time.begin(), h.time.begin() + h.time.size() / 4),
            std::vector<double>(h.tipTwist.begin(), h.tipTwist.begin() + h.time.size() / 4), 0.035);
        const CycleMeasures late = measureTail(h.time, h.tipTwist, 0.035);
        if (r < 1)
            EXPECT_LT(late.amplitude, 0.5 * early.amplitude);
        else
            EXPECT_GT(late.amplitude, 2 * early.amplitude);
    }
}

TEST(TimeMarching, RejectsBadInput) {
    EXPECT_THROW(AeroelasticTimeSystem(plate(), -1, 0), InputError);
    EXPECT_THROW(AeroelasticTimeSystem(plate(), 10, units::degToRad(90)), InputError);
    AeroelasticTimeSystem sys(plate(), 10, 0);
    EXPECT_THROW(timeMarch(sys, Eigen::VectorXd::Zero(3), 1.0), InputError);
    EXPECT_THROW(timeMarch(sys, Eigen::VectorXd::Zero(sys.size()), -1.0), InputError);
}
