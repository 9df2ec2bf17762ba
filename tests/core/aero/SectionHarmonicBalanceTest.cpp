#include "core/aero/SectionHarmonicBalance.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;

namespace {
// The thesis' component formulas (2-63)–(2-68), transcribed literally (with K2 = 2 d k/w),
// as an independent check of the phasor implementation.
struct ScanHB {
    double lin_s, lin_c, st_s, st_c;
};
ScanHB scanFormulas(const OneraLinear& z, double a0, double sigma, const SectionMotion& m, double k,
                    const StallHarmonics& d, const StallState& st) {
    const double lam = z.lambda, al = z.alpha;
    const double F = (lam * lam + al * k * k) / (lam * lam + k * k);      // (2-64a)
    const double G = -lam * k * (1 - al) / (lam * lam + k * k);           // (2-64b)
    const double Ls = a0 * (m.thetaS + k * m.hC) - sigma * k * m.thetaC;  // (2-64c)
    const double Lc = a0 * (m.thetaC - k * m.hS) + sigma * k * m.thetaS;  // (2-64d)
    const double gs = F * Ls - G * Lc, gc = G * Ls + F * Lc;              // (2-63b,c)
    ScanHB r;
    r.lin_s = gs - z.s * (k * m.thetaC - k * k * m.hS) - z.kv * k * k * m.thetaS;  // (2-65b)
    r.lin_c = gc + z.s * (k * m.thetaS + k * k * m.hC) - z.kv * k * k * m.thetaC;  // (2-65c)
    const double K1 = 1 + st.d * st.d - std::pow(k / st.w, 2),
                 K2 = 2 * st.d * k / st.w;                          // (2-68a,b)
    const double K3 = -(1 + st.d * st.d) * (d.s - st.e * k * d.c);  // (2-68c)
    const double K4 = -(1 + st.d * st.d) * (d.c + st.e * k * d.s);  // (2-68d)
    r.st_s = (K1 * K3 + K2 * K4) / (K1 * K1 + K2 * K2);             // (2-67b)
    r.st_c = (K1 * K4 - K2 * K3) / (K1 * K1 + K2 * K2);             // (2-67c)
    return r;
}
}  // namespace

TEST(SectionHarmonicBalance, MatchesTheThesisComponentFormulas) {
    const auto curves = naca0012TwoD();
    const auto on = appendixD();
    for (double eta : {0.25, 0.0, -0.3})
        for (double k : {0.02, 0.1, 0.4}) {
            SectionMotion m = pitchMotion(degToRad(12), degToRad(8), eta);
            m.thetaC = degToRad(2);  // a cosine part too
            m.hC += 0.03;
            const auto r = sectionHarmonics(m, k, curves, on, {true, true, 2e5});
            const auto L = scanFormulas(on.lift, 5.9, 5.9, m, k, r.dCL, r.liftStall);
            const auto M =
                scanFormulas(on.moment, 0.0, on.moment.sigma, m, k, r.dCM, r.momentStall);
            EXPECT_NEAR(r.liftLinear.s, L.lin_s, 1e-13);
            EXPECT_NEAR(r.liftLinear.c, L.lin_c, 1e-13);
            EXPECT_NEAR(r.lift.s - r.liftLinear.s, L.st_s, 1e-13);
            EXPECT_NEAR(r.lift.c - r.liftLinear.c, L.st_c, 1e-13);
            EXPECT_NEAR(r.momentLinear.s, M.lin_s, 1e-13);
            EXPECT_NEAR(r.momentLinear.c, M.lin_c, 1e-13);
            EXPECT_NEAR(r.moment.s - r.momentLinear.s, M.st_s, 1e-13);
            EXPECT_NEAR(r.moment.c - r.momentLinear.c, M.st_c, 1e-13);
            EXPECT_NEAR(r.lift.mean, 5.9 * m.theta0 - r.dCL.mean, 1e-14);  // (2-63a), (2-67a)
        }
}

TEST(SectionHarmonicBalance, QuasiStaticLimitIsTheStaticCurve) {
    // k → 0: C(k) → 1, H → −1, apparent mass → 0, so the loop collapses onto the static curve
    // as far as its mean, first and second harmonics go (compared by direct projection).
    const auto curves = appendixCWing();
    const auto on = appendixD();
    const SectionMotion m = pitchMotion(degToRad(10), degToRad(9), 0.25);
    const auto r = sectionHarmonics(m, 1e-7, curves, on);
    const int N = 20000;
    double mean = 0, s = 0, c2 = 0;
    for (int i = 0; i < N; ++i) {
        const double p = 2 * kPi * (i + 0.5) / N;
        const double v = curves.lift.value(m.theta0 + m.thetaS * std::sin(p));
        mean += v / N;
        s += 2 * v * std::sin(p) / N;
        c2 += 2 * v * std::cos(2 * p) / N;
    }
    EXPECT_NEAR(r.lift.mean, mean, 1e-5);
    EXPECT_NEAR(r.lift.s, s, 1e-5);
    EXPECT_NEAR(r.lift.c2, c2, 1e-5);
    EXPECT_NEAR(r.lift.c, 0.0, 1e-5);
}

TEST(SectionHarmonicBalance, PivotKinematicsAndLinearTheory) {
    // Pitch about mid-chord: h̄ = θ/2, α = θ − θ'/2; with the linear-theory coefficients
    // (a0 = σ = 2π, s = π, k_v = π/2, Appendix D's C(k)) the lift is
    // C_L = π α' + (π/2) θ'' + C(k)·2π(α + θ') in phasors (2-27b,c), computed here directly.
    OneraCoefficients lin = appendixD();
    lin.lift = {kPi, kPi / 2, 0.15, 0.55, 2 * kPi};
    lin.sigmaLiftFollowsA0 = false;
    StaticCurveSet attached;
    attached.lift = StaticCurve(2 * kPi, {});
    attached.moment = StaticCurve(0.0, {});
    const double k = 0.3, th = 0.02;
    const SectionMotion m = pitchMotion(0.0, th, 0.0);
    EXPECT_NEAR(m.alphaC(k), -k * th / 2, 1e-16);
    const auto r = sectionHarmonics(m, k, attached, lin, {false});
    const std::complex<double> ik(0, k), Th(0, -th), A = Th - ik * (Th / 2.0);
    const std::complex<double> C = (0.15 + 0.55 * ik) / (0.15 + ik);
    const std::complex<double> CL =
        kPi * ik * A + kPi / 2 * (ik * ik) * Th + C * 2.0 * kPi * (A + ik * Th);
    EXPECT_NEAR(r.lift.s, -CL.imag(), 1e-14);
    EXPECT_NEAR(r.lift.c, CL.real(), 1e-14);
    EXPECT_EQ(r.lift.s2, 0.0);
    EXPECT_THROW(sectionHarmonics(m, -1.0, attached, lin), flutter::InputError);
    EXPECT_THROW(pitchMotion(0, 0.1, 0.7), flutter::InputError);
}

TEST(SectionHarmonicBalance, ReconstructedLoopEvaluatesTheHarmonics) {
    const auto curves = naca0012TwoD();
    const SectionMotion m = pitchMotion(degToRad(15), degToRad(10), 0.25);
    const double k = 0.1;
    const auto r = sectionHarmonics(m, k, curves, appendixD(), {true, true, 2e5});
    const auto L = reconstructLoop(m, k, r, 720);
    ASSERT_EQ(L.alpha.size(), 720u);
    for (int i : {0, 100, 359, 500}) {
        const double tau = 2 * kPi * i / 720 / k;
        EXPECT_NEAR(L.alpha[std::size_t(i)], m.theta0 + m.thetaS * std::sin(k * tau), 1e-15);
        EXPECT_NEAR(L.cl[std::size_t(i)],
                    r.lift.mean + r.lift.s * std::sin(k * tau) + r.lift.c * std::cos(k * tau) +
                        r.lift.s2 * std::sin(2 * k * tau) + r.lift.c2 * std::cos(2 * k * tau),
                    1e-13);
    }
    // The stall term opens a loop: the up- and down-strokes differ at the mean angle.
    EXPECT_GT(std::abs(L.cl[0] - L.cl[360]), 0.05);
}
