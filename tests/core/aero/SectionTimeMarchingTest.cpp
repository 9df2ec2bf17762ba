#include "core/aero/SectionTimeMarching.h"
#include "core/aero/SectionHarmonicBalance.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;

namespace {
void expectHarmonicsNear(const Harmonics& a, const Harmonics& b, double tol, const char* what) {
    EXPECT_NEAR(a.mean, b.mean, tol) << what;
    EXPECT_NEAR(a.s, b.s, tol) << what;
    EXPECT_NEAR(a.c, b.c, tol) << what;
}
}  // namespace

TEST(SectionTimeMarching, AttachedFlowSteadyStateIsTheLagFunctionResponse) {
    // No stall: the marched steady state must be C(k) = (λ + iα k)/(λ + ik) applied as in
    // (2-63)–(2-65), which the harmonic balance evaluates; both coefficients, three motions.
    StaticCurveSet attached;
    attached.lift = StaticCurve(5.9, {});
    attached.moment = StaticCurve(0.0, {});
    const auto on = appendixD();
    OneraStationModel m{&attached, &on, 2e5, false};
    for (double k : {0.05, 0.1, 0.4})
        for (const SectionMotion& mo :
             {pitchMotion(degToRad(3), degToRad(5), 0.25), pitchMotion(0.0, degToRad(4), -0.2),
              plungeMotion(0.1, 0.2, degToRad(2))}) {
            const auto hb = sectionHarmonics(mo, k, attached, on, {false});
            const auto tm = marchHarmonicLoop(mo, k, m, {720, 12});
            expectHarmonicsNear(tm.lift, hb.lift, 1e-6, "lift");
            expectHarmonicsNear(tm.moment, hb.moment, 1e-6, "moment");
            EXPECT_NEAR(tm.lift.s2, 0.0, 1e-6);
        }
}

TEST(SectionTimeMarching, FrozenStallCoefficientsAgreeWithHarmonicBalance) {
    // With a, r, e frozen at the HB's mean ΔC_L, (2-27d) is linear with constant coefficients:
    // the marched mean and first harmonic are H(0), H(k) times the exact Fourier coefficients
    // of ΔC(α(τ)), which the closed forms give. Agreement to 1e-5.
    const auto on = appendixD();
    for (const auto& curves : {naca0012TwoD(), appendixCWing()})
        for (auto [a0, av, k] :
             std::vector<std::array<double, 3>>{{10, 9.9, 0.104}, {15, 9.9, 0.1}, {18, 4, 0.3}}) {
            const SectionMotion mo = pitchMotion(degToRad(a0), degToRad(av), 0.25);
            const auto hb = sectionHarmonics(mo, k, curves, on, {true, true, 2e5});
            OneraStationModel m{&curves, &on, 2e5, true, StallCoefficients::Frozen, hb.dCL.mean};
            const auto tm = marchHarmonicLoop(mo, k, m, {720, 10});
            expectHarmonicsNear(tm.lift, hb.lift, 1e-5, "lift");
            expectHarmonicsNear(tm.moment, hb.moment, 1e-5, "moment");
            // The second harmonic holds only the 2k part of ΔC: HB has it exactly too.
            EXPECT_NEAR(tm.lift.s2, hb.lift.s2, 1e-5);
            EXPECT_NEAR(tm.lift.c2, hb.lift.c2, 1e-5);
        }
}

TEST(SectionTimeMarching, InstantaneousStallCoefficientsReportTheirDifference) {
    const auto on = appendixD();
    const auto curves = naca0012TwoD();
    const SectionMotion mo = pitchMotion(degToRad(15), degToRad(9.9), 0.25);
    const double k = 0.1;
    const auto hb = sectionHarmonics(mo, k, curves, on, {true, true, 2e5});
    OneraStationModel m{&curves, &on, 2e5, true, StallCoefficients::Instantaneous};
    const auto tm = marchHarmonicLoop(mo, k, m);
    const double d = std::max({std::abs(tm.lift.mean - hb.lift.mean),
                               std::abs(tm.lift.s - hb.lift.s), std::abs(tm.lift.c - hb.lift.c)});
    RecordProperty("max_first_harmonic_difference_cl", std::to_string(d));
    std::printf(
        "instantaneous vs frozen-at-mean stall coefficients: max |Δ| of cl mean/s/c = %.4g\n", d);
    EXPECT_GT(d, 1e-6);  // the coefficients do vary with ΔC_L(τ)
    EXPECT_LT(d, 0.3);   // but the two are the same model near the mean
}

TEST(SectionTimeMarching, Rk4WithBreakAlignedStepsIsFourthOrder) {
    const auto on = appendixD();
    const auto curves = naca0012TwoD();
    const SectionMotion mo = pitchMotion(degToRad(12), degToRad(10), 0.25);
    OneraStationModel m{&curves, &on, 2e5, true, StallCoefficients::Instantaneous};
    const double k = 0.1, T = 2 * kPi / k;
    auto at = [&](int n) { return marchSection(harmonicMotion(mo, k), 2 * T, T / n, m).cl.back(); };
    const double ref = at(2880), e1 = std::abs(at(180) - ref), e2 = std::abs(at(360) - ref);
    EXPECT_GT(e1 / e2, 10.0) << e1 << " " << e2;  // 2^4 = 16 for a fourth-order method
    EXPECT_LT(e2, 1e-7);
}

TEST(SectionTimeMarching, RightHandSideAgreesWithTheSteadyState) {
    const auto on = appendixD();
    const auto curves = appendixCWing();
    OneraStationModel m{&curves, &on, 2e5, true};
    for (double a : {0.05, 0.25, -0.4}) {
        const auto x = oneraSteadyState(a, m);
        const auto dx = oneraStateDerivative(x, {a, 0, 0, 0}, m);
        EXPECT_LT(dx.cwiseAbs().maxCoeff(), 1e-15);
        const auto f = oneraForces(x, {a, 0, 0, 0}, m);
        EXPECT_NEAR(f.cl, curves.lift.value(a), 1e-15);
        EXPECT_NEAR(f.cm, curves.moment.value(a), 1e-15);
    }
    EXPECT_THROW(marchSection(harmonicMotion(pitchMotion(0, 0.1, 0.25), 0.1), 10, 0.0, m),
                 flutter::InputError);
}
