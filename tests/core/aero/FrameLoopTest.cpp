#include "core/aero/FrameLoop.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;

namespace {
AirfoilFrame motionOnlyFrame(double mach, double k, double meanDeg, double ampDeg) {
    AirfoilFrame f;
    f.name = "motion-only";
    f.chord = 0.61;
    f.mach = mach;
    f.reducedFrequency = k;
    f.alphaMeanDeg = meanDeg;
    f.alphaAmplitudeDeg = ampDeg;
    return f;
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}
}  // namespace

TEST(FrameLoop, AttachedFlowLoopsOfBothMethodsAreTheClosedFormOneraResponse) {
    // Pitch about the quarter chord (α = θ, h̄ = 0) without stall: the ONERA equations of
    // model.md §6 are linear, and in phasors (d/dτ ↔ ik, Θ = −i θa for θa sin kτ)
    //   C_L = a0L θ0 + Re{[s_L ik + k_vL (ik)² + C_L(k)(a0L + σ_L ik)] Θ e^{ikτ}},
    //   C_L(k) = (λ_L + i α_L k)/(λ_L + ik);
    //   C_M = α_M a0M θ0 + Re{[s_M ik + k_vM (ik)² + α_M (a0M + σ_M ik)] Θ e^{ikτ}} (λ_M = 0).
    // The harmonic balance must give it to round-off, the time marching (RK4, 720 steps per
    // cycle, 6 cycles; the lag's transient e^{−λτ} has decayed to < 1e-10) to 1e-6.
    StaticCurveSet attached;
    attached.lift = StaticCurve(5.9, {});
    attached.moment = StaticCurve(0.12, {});
    const OneraCoefficients on = appendixD();  // σ_L follows a0L
    const auto& L = on.lift;
    const auto& M = on.moment;
    const double k = 0.2, th0 = degToRad(4), tha = degToRad(3);
    const AirfoilFrame f = motionOnlyFrame(0.05, k, 4, 3);
    const std::complex<double> ik(0, k), Th(0, -tha);
    const std::complex<double> CLk = (L.lambda + L.alpha * ik) / (L.lambda + ik);
    const std::complex<double> lift1 =
        (L.s * ik + L.kv * ik * ik + CLk * (attached.lift.a0() + attached.lift.a0() * ik)) * Th;
    const std::complex<double> moment1 =
        (M.s * ik + M.kv * ik * ik + M.alpha * (attached.moment.a0() + M.sigma * ik)) * Th;
    for (LoopMethod method : {LoopMethod::HarmonicBalance, LoopMethod::TimeMarching}) {
        const auto loop = predictFrameLoop(f, attached, on, {method, 720, 6});
        ASSERT_EQ(loop.alpha.size(), 720u);
        const double tol = method == LoopMethod::HarmonicBalance ? 1e-12 : 1e-6;
        for (std::size_t i = 0; i < 720; ++i) {
            const std::complex<double> e = std::polar(1.0, 2 * kPi * double(i) / 720);
            EXPECT_NEAR(loop.alpha[i], th0 + (Th * e).real(), 1e-15) << i;
            EXPECT_NEAR(loop.cl[i], attached.lift.a0() * th0 + (lift1 * e).real(), tol) << i;
            EXPECT_NEAR(loop.cm[i], M.alpha * attached.moment.a0() * th0 + (moment1 * e).real(),
                        tol)
                << i;
        }
    }
}

TEST(FrameLoop, TheFramesReynoldsNumberSelectsTheStallLaw) {
    // Appendix D switches laws at Re = 340 000. A frame at M 0.02 (Re ≈ 2.9e5 on 0.61 m) must
    // get the low-Re law, i.e. exactly the loop of the set that uses the low-Re law everywhere;
    // the same motion at M 0.035 (Re ≈ 5e5) must not.
    const StaticCurveSet curves = naca0012McAlisterStatic();
    const OneraCoefficients byRe = appendixD();
    OneraCoefficients lowEverywhere = appendixD();
    lowEverywhere.criticalReynolds = std::numeric_limits<double>::infinity();
    const AirfoilFrame low = motionOnlyFrame(0.02, 0.1, 15, 9.9);
    const AirfoilFrame high = motionOnlyFrame(0.035, 0.1, 15, 9.9);
    ASSERT_LT(low.reynolds(), byRe.criticalReynolds);
    ASSERT_GT(high.reynolds(), byRe.criticalReynolds);
    for (LoopMethod method : {LoopMethod::HarmonicBalance, LoopMethod::TimeMarching}) {
        const FrameLoopOptions o{method, 720, 4};
        const auto a = predictFrameLoop(low, curves, byRe, o);
        const auto b = predictFrameLoop(low, curves, lowEverywhere, o);
        EXPECT_EQ(maxDifference(a.cl, b.cl), 0.0);
        EXPECT_EQ(maxDifference(a.cm, b.cm), 0.0);
        const auto c = predictFrameLoop(high, curves, byRe, o);
        const auto d = predictFrameLoop(high, curves, lowEverywhere, o);
        EXPECT_GT(maxDifference(c.cl, d.cl), 0.01);  // the laws' a2, r2, e2 differ 2–4×
    }
}

TEST(FrameLoop, AFrameWithoutAReducedFrequencyIsRejected) {
    const AirfoilFrame f = motionOnlyFrame(0.035, 0.0, 10, 9.9);
    try {
        predictFrameLoop(f, naca0012TwoD(), appendixD());
        FAIL() << "k = 0 was accepted";
    } catch (const flutter::InputError& e) {
        EXPECT_EQ(e.field(), "reduced_frequency");
    }
}
