// The trends the thesis reports (§4.5.2–4.5.3) on the bundled plates and wings with the
// default configuration (2 modes). These are physics expectations, not numbers typed in from
// the code: where one does not come out with the bundled data it is DISABLED_ with the reason.
#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/LcoOnsetStart.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
struct Linear {
    double flutter = 0, frequency = 0;
    std::optional<double> divergence;
    std::string mode;
};
Linear linear(const std::string& code) {
    const AeroelasticModel m(structure::bundledSpecimen(code), {});
    const UgResult r = analyzeUg(m);
    Linear l;
    if (!r.flutter.empty()) {
        l.flutter = r.flutter.front().velocity;
        l.frequency = r.flutter.front().frequencyHz;
        l.mode = r.flutter.front().branchMode;
    }
    l.divergence = r.divergenceVelocity;
    return l;
}
}  // namespace

// [0_2/90]s and [90/0_2]s: torsional flutter within 5% of the divergence speed.
TEST(ThesisTrends, ZeroNinetyLayupsFlutterNearDivergence) {
    for (const char* code : {"P-0290", "P-9002", "W-0290", "W-9002"}) {
        const Linear l = linear(code);
        ASSERT_GT(l.flutter, 0) << code;
        ASSERT_TRUE(l.divergence) << code;
        EXPECT_EQ(l.mode, "1st torsion") << code;
        EXPECT_NEAR(l.flutter, *l.divergence, 0.05 * *l.divergence) << code;
    }
}

// [+15_2/0]s: no divergence (wash-out), and it flutters above both [0_2/90]s and [90/0_2]s.
TEST(ThesisTrends, WashOutLayupHasNoDivergenceAndFluttersHigher) {
    for (const char* kind : {"P", "W"}) {
        const std::string k(kind);
        const Linear p = linear(k + "+1520"), a = linear(k + "-0290"), b = linear(k + "-9002");
        EXPECT_FALSE(p.divergence) << k;
        EXPECT_GT(p.flutter, a.flutter) << k;
        EXPECT_GT(p.flutter, b.flutter) << k;
    }
}

// [−15_2/0]s: diverges well below its (linear) flutter speed.
TEST(ThesisTrends, WashInLayupDivergesWellBelowFlutter) {
    for (const char* code : {"P-1520", "W-1520"}) {
        const Linear l = linear(code);
        ASSERT_TRUE(l.divergence) << code;
        ASSERT_GT(l.flutter, 0) << code;
        EXPECT_LT(*l.divergence, 0.7 * l.flutter) << code;
    }
}

// The nonlinear flutter speed falls as the root angle grows (Figure 20), coarse: 0, 2, 5°.
void expectFlutterSpeedFalls(const char* code) {
    const AeroelasticModel m(structure::bundledSpecimen(code), {});
    const auto r = flutterBoundary(m, {0.0, units::degToRad(2), units::degToRad(5)});
    ASSERT_TRUE(r.status.converged) << code << ": " << r.status.reason;
    ASSERT_EQ(r.points.size(), 3u);
    EXPECT_LT(r.points[1].velocity, r.points[0].velocity) << code;
    EXPECT_LT(r.points[2].velocity, r.points[1].velocity) << code;
    for (const auto& p : r.points) EXPECT_FALSE(p.lco.farBranch) << code;
}
TEST(ThesisTrends, FlutterSpeedFallsWithRootAnglePlate) { expectFlutterSpeedFalls("P-0290"); }
// On the bundled W-0290 the U-g flutter speed (36.9 m/s) lies above the divergence speed
// (36.4 m/s): at any θ_R > 0 the mean jumps to the stalled static branch, plain continuation
// from zero root angle stops at 0.19°, and the boundary restarts from the steady-instability
// onset (model.md §9) — this test exercises that path.
TEST(ThesisTrends, FlutterSpeedFallsWithRootAngleWing) { expectFlutterSpeedFalls("W-0290"); }
TEST(ThesisTrends, FlutterSpeedFallsWithRootAngleNinetyZeroLayup) {
    expectFlutterSpeedFalls("P-9002");
    expectFlutterSpeedFalls("W-9002");
}

// Wash-in ([−15_2/0]s, [−30_2/0]s): the flutter that occurs is the bending flutter at the
// steady-branch onset (model.md §9), and its speed falls with the root angle, by the onset
// (linearised time-marching system) and by the harmonic balance started there (0.1 mm).
// The HB boundary continued from the zero-root-angle U-g point does not find it: its start, the
// torsional U-g point at ~3 U_D, has no steady branch connected to rest under it, and the
// continuation stops at 0° (docs/validation-aeroelastic.md); the first instability
// (FirstInstability.h, StabilityBoundaryTest.cpp) is this onset without being asked for it.
TEST(ThesisTrends, WashInFlutterSpeedFallsWithRootAngle) {
    for (const char* code :
         {"P-1520", "W-1520", "P-3020"}) {  // W-3020 behaves as P-3020 (doc table)
        const AeroelasticModel m(structure::bundledSpecimen(code), {});
        const UgResult ug = analyzeUg(m);
        double lastOnset = 1e300, lastCycle = 1e300;
        for (double deg : {1.0, 2.0, 5.0}) {
            const OnsetStart s = lcoAtSteadyOnset(m, AmplitudeParameter::TipDeflection,
                                                  units::degToRad(deg), 1e-4, ug);
            ASSERT_TRUE(s.onset.found) << code << " " << deg;
            ASSERT_TRUE(s.point.status.converged)
                << code << " " << deg << ": " << s.point.status.reason;
            EXPECT_LT(s.onset.velocity, lastOnset) << code << " " << deg;
            EXPECT_LT(s.point.state.velocity, lastCycle) << code << " " << deg;
            lastOnset = s.onset.velocity;
            lastCycle = s.point.state.velocity;
        }
    }
}

// Wash-out ([+15_2/0]s): the lift twists the sections nose-down, the mean tip twist stays
// near θ_R and the span stalls only when the root angle itself approaches the 10° break: the
// flutter speed is flat (within 0.5% of the U-g speed) up to 10° and falls beyond (15°). The
// thesis' trend holds for this layup only past the stall angle; that is what the model gives.
TEST(ThesisTrends, WashOutFlutterSpeedFlatUntilTheRootAngleStalls) {
    for (const char* code : {"P+1520", "W+1520"}) {
        const AeroelasticModel m(structure::bundledSpecimen(code), {});
        const auto r =
            flutterBoundary(m, {0.0, units::degToRad(5), units::degToRad(10), units::degToRad(15)});
        ASSERT_EQ(r.points.size(), 4u) << code << ": " << r.status.reason;
        const double u0 = r.points[0].velocity;
        EXPECT_NEAR(r.points[1].velocity, u0, 0.005 * u0) << code;
        EXPECT_NEAR(r.points[2].velocity, u0, 0.005 * u0) << code;
        EXPECT_LT(r.points[3].velocity, 0.99 * r.points[2].velocity) << code;
        for (const auto& p : r.points) EXPECT_FALSE(p.lco.farBranch) << code;
    }
}

// [−15_2/0]s: the nonlinear flutter is low-frequency bending flutter near the divergence
// speed. Located as model.md §9 says: the onset where the system linearised about the stalled
// steady branch loses stability, at a small root angle (1°): within 10% of U_D, at a frequency
// nearer the in-vacuo 1st bending frequency than the 1st torsion one. (The onset speed falls
// with the root angle: 0.95 U_D at 1°, 0.68 U_D at 5° — see docs/validation-aeroelastic.md.)
TEST(ThesisTrends, WashInLayupHasLowFrequencyFlutterNearDivergence) {
    for (const char* code : {"P-1520", "W-1520"}) {
        const AeroelasticModel m(structure::bundledSpecimen(code), {});
        const Linear l = linear(code);
        ASSERT_TRUE(l.divergence);
        std::vector<double> vs;
        for (double r = 0.5; r <= 1.6 + 1e-9; r += 0.02) vs.push_back(r * *l.divergence);
        const SteadyOnset o = steadyInstabilityOnset(m, units::degToRad(1), vs);
        ASSERT_TRUE(o.found) << code;
        EXPECT_NEAR(o.velocity, *l.divergence, 0.10 * *l.divergence) << code;
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.structure().K,
                                                                     m.structure().M);
        const double fb = units::radPerSToHz(std::sqrt(es.eigenvalues()[0])),
                     ft = units::radPerSToHz(std::sqrt(es.eigenvalues()[1]));
        EXPECT_LT(std::abs(o.frequencyHz - fb), std::abs(o.frequencyHz - ft))
            << code << ": " << o.frequencyHz << " Hz";
        EXPECT_LT(o.frequencyHz, 0.5 * l.frequency) << code;
    }
}

// The same by harmonic balance started at the steady-branch onset (LcoStart::SteadyOnset),
// bending amplitude 0.1 mm and 1 mm at θ_R = 1°: a low-frequency bending cycle near U_D, on
// the plate and on the wing (the wing's start needs the amplitude homotopy of LcoOnsetStart.h;
// its cycle is checked independently in LcoOnsetStartTest.cpp).
TEST(ThesisTrends, WashInBendingLcoFromTheSteadyOnset) {
    for (const char* code : {"P-1520", "W-1520"}) {
        const AeroelasticModel m(structure::bundledSpecimen(code), {});
        const Linear l = linear(code);
        FlutterBoundaryOptions o;
        o.start = LcoStart::SteadyOnset;
        const auto r = lcoLine(m, AmplitudeParameter::TipDeflection, LcoLine::ConstantRootAngle,
                               units::degToRad(1), {1e-4, 1e-3}, o);
        ASSERT_TRUE(r.status.converged) << code << ": " << r.status.reason;
        for (const auto& p : r.points) {
            EXPECT_NEAR(p.state.velocity, *l.divergence, 0.10 * *l.divergence) << code;
            EXPECT_LT(p.frequencyHz, 0.5 * l.frequency) << code;
            EXPECT_GT(p.tipDeflection.amplitude() / m.semiChord(), 0.5 * p.tipTwist.amplitude())
                << code;  // bending-dominated
            EXPECT_FALSE(p.farBranch) << code;
        }
    }
}
