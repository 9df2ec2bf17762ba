// The section's H-harmonic balance by the alternating frequency–time method
// (core/aero/SectionMultiHarmonic.h), checked against two independent computations on the
// motions of the NASA TM-84245 frames 8019 (10° ± 9.9°, k 0.104: light stall, the up-stroke
// barely stalled) and 8102 (15° ± 9.9°, k 0.103: deep stall), with the fitted static curve and
// Appendix D at each frame's Reynolds number (what `analyze loop` uses by default):
// - with the stall coefficients frozen at the closed-form mean ΔC_L and one harmonic, the
//   thesis' closed forms (StallFourier.h via sectionHarmonics), to the accuracy of the N-point
//   rectangle rule at the stall break crossings;
// - with instantaneous coefficients, the RK4 time marching's settled cycle, which the balance
//   must approach as H grows: the difference splits into the marched cycle's own harmonics above
//   H (which no H-harmonic loop holds) and the error in the kept harmonics (the neglected ones
//   fed back through the periodic a(τ), r(τ)).
#include "core/aero/SectionMultiHarmonic.h"

#include "core/aero/AirfoilFrame.h"
#include "core/aero/FrameLoop.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "tests/TestPaths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <vector>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;

namespace {

double rmsDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s / double(a.size()));
}

// Fourier coefficient of one cycle sampled at n equal phases (rectangle rule: exact for the
// harmonics below n/2 of a trigonometric polynomial).
std::vector<double> harmonicPair(const std::vector<double>& y, int h) {
    const double n = double(y.size());
    double s = 0, c = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double p = 2 * kPi * h * double(i) / n;
        s += 2 * y[i] * std::sin(p) / n;
        c += 2 * y[i] * std::cos(p) / n;
    }
    return {s, c};
}

// The cycle split at harmonic H: RMS of the harmonics above H (`tail`: what no H-harmonic loop
// can hold) and the samples of its mean + first H harmonics (`kept`).
struct SplitCycle {
    double tail = 0;
    std::vector<double> kept;
};
SplitCycle splitAt(const std::vector<double>& y, int H) {
    const int n = int(y.size());
    SplitCycle out;
    double mean = 0;
    for (double v : y) mean += v / n;
    out.kept.assign(y.size(), mean);
    double tail2 = 0;
    for (int h = 1; h < n / 2; ++h) {
        const auto sc = harmonicPair(y, h);
        if (h > H) {
            tail2 += 0.5 * (sc[0] * sc[0] + sc[1] * sc[1]);
            continue;
        }
        for (int i = 0; i < n; ++i) {
            const double p = 2 * kPi * h * i / n;
            out.kept[i] += sc[0] * std::sin(p) + sc[1] * std::cos(p);
        }
    }
    out.tail = std::sqrt(tail2);
    return out;
}

struct FrameCase {
    AirfoilFrame frame;
    SectionMotion motion;
    double k = 0, reynolds = 0;
};
FrameCase frameCase(const std::string& name) {
    FrameCase c;
    c.frame = readAirfoilFrame(testpaths::framePath(name));
    c.motion = frameMotion(c.frame);
    c.k = c.frame.reducedFrequency;
    c.reynolds = c.frame.reynolds();
    return c;
}

}  // namespace

namespace {

// Bound on the N-point rectangle rule's error in the Fourier coefficients of the stall forcing
// g = −r [ΔC(α) + e dΔC/dα α'] at constant r, e (frozen coefficients), α = α0 + α1 sin φ, for a
// curve piecewise linear in α (no jump of d²ΔC/dα²). At a break crossing φ* the slope
// dΔC/dα jumps by [ΔC']: the e-term jumps by J = r e [ΔC'] α'(φ*), α' = k α1 cos φ* (a
// rectangle-rule coefficient error ≤ |J| h/π, h = 2π/N: the sample falls on either side), and g
// has a kink of slope S = r [ΔC'] (α1 |cos φ*| + |e| k α1 |sin φ*|) in φ (the chord across the
// kink's interval errs by ≤ S h²/8, a coefficient by ≤ S h²/(8π)). The mean's weight is half.
struct SamplingBound {
    double mean = 0, harmonic = 0;
};
SamplingBound samplingBound(const StaticCurve& curve, double alpha0, double alpha1, double k,
                            double r, double e, int N) {
    const double h = 2 * kPi / N, delta = 1e-9;
    double b = 0;
    for (const auto& region : curve.regions())
        for (double brk : {region.start, -region.start}) {
            const double x = (brk - alpha0) / alpha1;
            if (std::abs(x) >= 1) continue;
            const double jump = std::abs(curve.stallDeviationDerivative(brk + delta) -
                                         curve.stallDeviationDerivative(brk - delta));
            for (double phi : {std::asin(x), kPi - std::asin(x)}) {
                const double J = r * std::abs(e) * jump * k * alpha1 * std::abs(std::cos(phi));
                const double S =
                    r * jump * alpha1 *
                    (std::abs(std::cos(phi)) + std::abs(e) * k * std::abs(std::sin(phi)));
                b += J * h / kPi + S * h * h / (8 * kPi);
            }
        }
    return {0.5 * b, b};
}

// The balance and the thesis at one motion: stall coefficients frozen at the closed-form mean
// ΔC_L, so that the two differ only by the sampling of the forcing; C_z2 = G/(r − ω² + i a ω)
// per harmonic (mean G_o/r) carries the forcing's error to the coefficients. H = 1: mean and
// first harmonic; H = 2 adds the thesis' second harmonic (its 2k terms, SectionHarmonicBalance.h).
void expectFrozenMatchesThesis(const SectionMotion& mo, double k, double re,
                               const StaticCurveSet& curves, const OneraCoefficients& on,
                               const char* what) {
    const SectionHarmonicResult thesis = sectionHarmonics(mo, k, curves, on, {true, true, re});
    for (int H : {1, 2})
        for (int N : {32, 128, 512}) {
            SectionAftOptions o;
            o.harmonics = H;
            o.samples = N;
            o.coefficients = StallCoefficients::Frozen;
            o.frozenDCL = thesis.dCL.mean;
            o.reynolds = re;
            const SectionAftResult aft = sectionAftHarmonics(mo, k, curves, on, o);
            struct Part {
                const StaticCurve* curve;
                const StallState* st;
                const Harmonics* ref;
                const Eigen::VectorXd* got;
            };
            for (const Part& p :
                 {Part{&curves.lift, &thesis.liftStall, &thesis.lift, &aft.lift},
                  Part{&curves.moment, &thesis.momentStall, &thesis.moment, &aft.moment}}) {
                const auto bd = samplingBound(*p.curve, mo.alpha0(), std::abs(mo.alphaS(k)), k,
                                              p.st->r, p.st->e, N);
                const double gain =
                    1 / std::abs(std::complex<double>(p.st->r - k * k, p.st->a * k));
                const double tolMean = bd.mean / p.st->r + 1e-14;
                const double tol1 = std::sqrt(2.0) * bd.harmonic * gain + 1e-14;
                EXPECT_NEAR((*p.got)[0], p.ref->mean, tolMean) << what << " N " << N;
                EXPECT_NEAR((*p.got)[1], p.ref->s, tol1) << what << " N " << N;
                EXPECT_NEAR((*p.got)[2], p.ref->c, tol1) << what << " N " << N;
                if (H == 2) {  // the thesis' 2k terms (H(2k) on the ΔC's second harmonic)
                    const double gain2 =
                        1 / std::abs(std::complex<double>(p.st->r - 4 * k * k, 2 * p.st->a * k));
                    const double tol2 = std::sqrt(2.0) * bd.harmonic * gain2 + 1e-14;
                    EXPECT_NEAR((*p.got)[3], p.ref->s2, tol2) << what << " N " << N;
                    EXPECT_NEAR((*p.got)[4], p.ref->c2, tol2) << what << " N " << N;
                    continue;
                }
                std::printf("%s N %4d: |Δ| mean %.2e (bound %.2e), s %.2e c %.2e (bound %.2e)\n",
                            what, N, std::abs((*p.got)[0] - p.ref->mean), tolMean,
                            std::abs((*p.got)[1] - p.ref->s), std::abs((*p.got)[2] - p.ref->c),
                            tol1);
            }
        }
}

}  // namespace

TEST(SectionMultiHarmonic, FrozenOneAndTwoHarmonicsAreTheThesisClosedFormsToTheSamplingAccuracy) {
    const StaticCurveSet curves = naca0012McAlisterStatic();
    const OneraCoefficients on = appendixD();
    // A frame-like motion that needs no data (deep stall, high-Re law), then the frames'.
    expectFrozenMatchesThesis(pitchMotion(degToRad(15), degToRad(9.9), 0.25), 0.1, 5e5, curves, on,
                              "15+-9.9");
    REQUIRE_FRAMES();
    for (const char* name : {"8019", "8102"}) {
        const FrameCase c = frameCase(name);
        expectFrozenMatchesThesis(c.motion, c.k, c.reynolds, curves, on, name);
    }
}

TEST(SectionMultiHarmonic, LoopConvergesToTheTimeMarchedCycleAsHarmonicsGrow) {
    // The model's own truth is the settled marched cycle (instantaneous a, r, e; 720 RK4 steps
    // per cycle, 8 cycles). Its error budget, measured: the step error by halving the step (RK4:
    // the 720-step error is 16/15 of the change), the settling by the change over the last
    // cycle, the balance's aliasing of the stall kinks by N → 4N. At each H the marched cycle's
    // own harmonics above H (tail) are what no H-harmonic loop can hold; the balance's error in
    // the kept harmonics (the neglected ones fed back through a(τ), r(τ)) must not exceed that
    // tail, so the whole RMS difference is at most √2 tail plus the budget; and it falls with H.
    REQUIRE_FRAMES();
    const StaticCurveSet curves = naca0012McAlisterStatic();
    const OneraCoefficients on = appendixD();
    for (const char* name : {"8019", "8102"}) {
        const FrameCase c = frameCase(name);
        const OneraStationModel m{&curves, &on, c.reynolds, true, StallCoefficients::Instantaneous};
        const auto tm = marchHarmonicLoop(c.motion, c.k, m, {720, 8});
        const auto fine = marchHarmonicLoop(c.motion, c.k, m, {1440, 8});
        const auto earlier = marchHarmonicLoop(c.motion, c.k, m, {720, 7});
        std::vector<double> fineCl, fineCm;
        for (std::size_t i = 0; i < 720; ++i) {
            fineCl.push_back(fine.loop.cl[2 * i]);
            fineCm.push_back(fine.loop.cm[2 * i]);
        }
        const double marchCl = 16.0 / 15.0 * rmsDifference(tm.loop.cl, fineCl) +
                               rmsDifference(tm.loop.cl, earlier.loop.cl);
        const double marchCm = 16.0 / 15.0 * rmsDifference(tm.loop.cm, fineCm) +
                               rmsDifference(tm.loop.cm, earlier.loop.cm);
        double lastCl = 1e300, lastCm = 1e300;
        for (int H : {1, 2, 3, 5, 7}) {
            SectionAftOptions o;
            o.harmonics = H;
            o.reynolds = c.reynolds;
            const auto hb = synthesiseLoop(sectionAftHarmonics(c.motion, c.k, curves, on, o));
            o.samples = 4 * o.sampleCount();
            const auto hb4 = synthesiseLoop(sectionAftHarmonics(c.motion, c.k, curves, on, o));
            ASSERT_EQ(hb.cl.size(), tm.loop.cl.size());
            EXPECT_LT(rmsDifference(hb.alpha, tm.loop.alpha), 1e-14);  // the same phases
            const double dCl = rmsDifference(hb.cl, tm.loop.cl);
            const double dCm = rmsDifference(hb.cm, tm.loop.cm);
            const SplitCycle sCl = splitAt(tm.loop.cl, H), sCm = splitAt(tm.loop.cm, H);
            const double budgetCl = marchCl + rmsDifference(hb.cl, hb4.cl);
            const double budgetCm = marchCm + rmsDifference(hb.cm, hb4.cm);
            EXPECT_LE(rmsDifference(hb.cl, sCl.kept), sCl.tail + budgetCl) << name << " H " << H;
            EXPECT_LE(rmsDifference(hb.cm, sCm.kept), sCm.tail + budgetCm) << name << " H " << H;
            EXPECT_LT(dCl, lastCl) << name << " H " << H;
            EXPECT_LT(dCm, lastCm) << name << " H " << H;
            if (H == 5) {
                EXPECT_LE(dCl, std::sqrt(2.0) * sCl.tail + budgetCl) << name;
                EXPECT_LE(dCm, std::sqrt(2.0) * sCm.tail + budgetCm) << name;
            }
            lastCl = dCl;
            lastCm = dCm;
            std::printf("| %s | %d | %d | %.2e | %.2e | %.2e | %.2e | %.1e | %.1e |\n", name, H,
                        o.samples / 4, dCl, sCl.tail, dCm, sCm.tail, budgetCl, budgetCm);
            RecordProperty(std::string(name) + "_H" + std::to_string(H) + "_cl_rms",
                           std::to_string(dCl));
        }
    }
}

TEST(SectionMultiHarmonic, AttachedFlowIsTheThesisPhasorResponseAtEveryH) {
    // Without stall the ONERA equations are linear with constant coefficients and the motion has
    // one harmonic: every H gives the thesis' C(k) response (2-63)–(2-65) to round-off, higher
    // harmonics zero; pitch and plunge (α' holds h̄'').
    const StaticCurveSet curves = naca0012TwoD();
    const OneraCoefficients on = appendixD();
    for (const SectionMotion& mo :
         {pitchMotion(degToRad(3), degToRad(5), 0.25), plungeMotion(0.1, 0.2, degToRad(2))})
        for (int H : {1, 3, 7}) {
            SectionAftOptions o;
            o.harmonics = H;
            o.stall = false;
            const auto aft = sectionAftHarmonics(mo, 0.2, curves, on, o);
            const auto th = sectionHarmonics(mo, 0.2, curves, on, {false});
            EXPECT_NEAR(aft.lift[0], th.lift.mean, 1e-13);
            EXPECT_NEAR(aft.lift[1], th.lift.s, 1e-13);
            EXPECT_NEAR(aft.lift[2], th.lift.c, 1e-13);
            EXPECT_NEAR(aft.moment[0], th.moment.mean, 1e-13);
            EXPECT_NEAR(aft.moment[1], th.moment.s, 1e-13);
            EXPECT_NEAR(aft.moment[2], th.moment.c, 1e-13);
            for (int i = 3; i < aft.lift.size(); ++i) EXPECT_EQ(aft.lift[i], 0.0);
        }
}

TEST(SectionMultiHarmonic, BadSettingsAreRejectedNamingTheField) {
    const StaticCurveSet curves = naca0012TwoD();
    const OneraCoefficients on = appendixD();
    const SectionMotion mo = pitchMotion(degToRad(10), degToRad(5), 0.25);
    auto field = [&](SectionAftOptions o, double k) {
        try {
            sectionAftHarmonics(mo, k, curves, on, o);
        } catch (const flutter::InputError& e) {
            return e.field();
        }
        return std::string("accepted");
    };
    SectionAftOptions o;
    o.harmonics = 0;
    EXPECT_EQ(field(o, 0.1), "harmonics");
    o.harmonics = SectionAftOptions::kMaxHarmonics + 1;
    EXPECT_EQ(field(o, 0.1), "harmonics");
    o.harmonics = 3;
    o.samples = 12;  // < 4H + 1
    EXPECT_EQ(field(o, 0.1), "samples");
    o.samples = 13;
    EXPECT_EQ(field(o, 0.1), "accepted");
    EXPECT_EQ(field(o, 0.0), "k");
    o.coefficients = StallCoefficients::Frozen;
    o.frozenDCL = std::numeric_limits<double>::infinity();
    EXPECT_EQ(field(o, 0.1), "frozen_delta_cl");
}
