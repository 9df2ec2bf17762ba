#include "core/aero/OneraIdentification.h"
#include "TestPaths.h"
#include "core/aero/AeroSetJson.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;
using flutter::units::radToDeg;

namespace {

// Synthetic "measured" points: the model's own loop at 97 phases (not the loop's samples).
AirfoilFrame syntheticFrame(const StaticCurveSet& c, const OneraCoefficients& o, double meanDeg,
                            double ampDeg, double k) {
    AirfoilFrame f;
    f.name = "synthetic";
    f.chord = 0.61;
    f.mach = 0.036;
    f.reducedFrequency = k;
    f.alphaMeanDeg = meanDeg;
    f.alphaAmplitudeDeg = ampDeg;
    const auto L = predictFrameLoop(f, c, o, {LoopMethod::TimeMarching, 97 * 16, 6});
    for (std::size_t i = 0; i < L.alpha.size(); i += 16) {
        f.cl.push_back({radToDeg(L.alpha[i]), L.cl[i]});
        f.cm.push_back({radToDeg(L.alpha[i]), L.cm[i]});
    }
    return f;
}
}  // namespace

TEST(OneraIdentification, StaticFitRecoversAKnownCurveOfItsFamily) {
    // Points generated from the model family itself (break 9°, knots as the defaults): the fit
    // must return the generating parameters and a zero residual.
    StaticFitOptions opt;
    const double a0 = 6.2, br = degToRad(9);
    std::vector<std::pair<double, double>> pts{{br, a0 * br}};
    const double vals[] = {1.0, 0.7, 0.6, 0.65, 0.8, 0.95};
    for (std::size_t k = 0; k < opt.knotsDeg.size(); ++k)
        pts.push_back({degToRad(opt.knotsDeg[k]), vals[k]});
    const auto truth = StaticCurve::fromTable(a0, pts);
    AirfoilFrame f;
    f.name = "synthetic-qs";
    for (double d = -4; d <= 31; d += 0.37) {
        f.cl.push_back({d, truth.value(degToRad(d))});
        f.cm.push_back({d, 0.1 * truth.value(degToRad(d))});
    }
    const auto r = fitStaticCurves({f}, naca0012TwoD(), opt);
    EXPECT_NEAR(r.lift[0].value, a0, 1e-6);
    EXPECT_NEAR(r.lift[1].value, br, 1e-6);
    for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(r.lift[2 + k].value, vals[k], 1e-6);
    EXPECT_LT(r.liftAfter.rms, 1e-7);
    EXPECT_LT(r.momentAfter.rms, 1e-7);
    EXPECT_GT(r.liftBefore.rms, 0.01);
}

TEST(OneraIdentification, StaticFitOfQuasiStaticFramesReproducesTheBuiltinSet) {
    REQUIRE_FRAMES();
    const std::vector<AirfoilFrame> qs{readAirfoilFrame(testpaths::framePath("13205")),
                                       readAirfoilFrame(testpaths::framePath("13217"))};
    const auto r = fitStaticCurves(qs, naca0012TwoD());
    EXPECT_EQ(r.liftStatus.code, flutter::SolverReason::Converged) << r.liftStatus.reason;
    EXPECT_LT(r.liftAfter.rms, r.liftBefore.rms);
    EXPECT_LT(r.momentAfter.rms, r.momentBefore.rms);
    // Regression pin (in addition to the recovery test above): the built-in set is this fit.
    const auto b = naca0012McAlisterStatic();
    for (double d = -20; d <= 30; d += 0.5) {
        EXPECT_NEAR(r.curves.lift.value(degToRad(d)), b.lift.value(degToRad(d)), 1e-4) << d;
        EXPECT_NEAR(r.curves.moment.value(degToRad(d)), b.moment.value(degToRad(d)), 1e-4) << d;
    }
    for (const auto& p : r.lift) EXPECT_TRUE(p.atBound || p.standardError > 0) << p.name;
}

TEST(OneraIdentification, OneraFitReducesTheLoopErrorOfASyntheticFrameToZero) {
    // A frame generated with known lift coefficients (perturbed from Appendix D); the fit of
    // the lift parameters from Appendix D must drive the loop error to the interpolation level.
    const auto curves = naca0012McAlisterStatic();
    auto truth = appendixD();
    truth.sigmaLiftFollowsA0 = false;
    truth.lift.sigma = curves.lift.a0();
    truth.lift.lambda = 0.2;
    truth.liftHighRe.a2 = 0.3;
    truth.liftHighRe.e2 = -1.5;
    const auto f = syntheticFrame(curves, truth, 12, 8, 0.1);
    OneraFitOptions opt;
    opt.fitMoment = false;
    opt.starts = 1;
    opt.maxIterations = 25;
    opt.loop = {LoopMethod::TimeMarching, 720, 3};
    const auto r = fitOnera({f}, curves, appendixD(), opt);
    EXPECT_GT(r.before.cl.rms, 0.01);
    EXPECT_LT(r.after.cl.rms, 2e-3);
    EXPECT_EQ(r.parameters.size(), 10u);
    EXPECT_EQ(r.frames.size(), 1u);
    EXPECT_THROW(fitOnera({}, curves, appendixD(), opt), flutter::InputError);
}

namespace {
// Known coefficients for the recovery tests: inside physicalOneraRanges(), away from the ends
// of every fitted range; the high-Re law (the synthetic frames lie above Re = 340 000).
OneraCoefficients knownCoefficients() {
    OneraCoefficients c = appendixD();
    c.name = "known";
    c.sigmaLiftFollowsA0 = false;
    c.lift = {4.0, c.lift.kv, 0.2, 0.6, 6.0};  // s, k_v, λ, α, σ
    c.liftHighRe = {0.3, 0.3, 0.25, 0.15, -0.5, -1.5};
    c.moment.sigma = -0.9;
    c.momentHighRe = {0.35, 0.2, 0.22, 0.1, -0.3, -1.0};
    return c;
}

// The loop discretisation of the fits below (RK4, 720 steps per cycle, 3 cycles).
const FrameLoopOptions kFitLoop{LoopMethod::TimeMarching, 720, 3};

// A frame "measured" from the time-marched loop of `truth`: every 8th of the 720 samples
// (90 points per coefficient, as dense as the NASA frames), plus Gaussian scatter of standard
// deviation noiseCl, noiseCm. Without scatter the points lie on the loop exactly (at samples),
// so the truth has zero loop error.
AirfoilFrame synthesisedFrame(const std::string& name, double mach, double k, double meanDeg,
                              double ampDeg, const StaticCurveSet& curves,
                              const OneraCoefficients& truth, double noiseCl = 0,
                              double noiseCm = 0, unsigned seed = 1) {
    AirfoilFrame f;
    f.name = name;
    f.chord = 0.61;
    f.mach = mach;
    f.reducedFrequency = k;
    f.alphaMeanDeg = meanDeg;
    f.alphaAmplitudeDeg = ampDeg;
    const auto L = predictFrameLoop(f, curves, truth, kFitLoop);
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (std::size_t i = 0; i < L.alpha.size(); i += 8) {
        f.cl.push_back({radToDeg(L.alpha[i]), L.cl[i] + noiseCl * gauss(rng)});
        f.cm.push_back({radToDeg(L.alpha[i]), L.cm[i] + noiseCm * gauss(rng)});
    }
    return f;
}

// Static curves at two tunnel settings: the fitted M 0.036 set and the gentler 2-D set.
StaticCurveFamily twoSettings() {
    StaticCurveFamily f;
    f.name = "two-settings";
    MachCurves a, b;
    a.mach = 0.036;
    a.curves = naca0012McAlisterStatic();
    b.mach = 0.07;
    b.curves = naca0012TwoD();
    f.members = {a, b};
    return f;
}

// Frames at k = 0.1 and 0.25 and two Mach numbers, as the measured set has them.
std::vector<AirfoilFrame> knownFrames(const OneraCoefficients& truth, double noiseCl,
                                      double noiseCm) {
    const StaticCurveFamily fam = twoSettings();
    return {synthesisedFrame("syn-a", 0.036, 0.1, 15, 10, fam.members[0].curves, truth, noiseCl,
                             noiseCm, 11),
            synthesisedFrame("syn-b", 0.072, 0.25, 10, 10, fam.members[1].curves, truth, noiseCl,
                             noiseCm, 12),
            synthesisedFrame("syn-c", 0.036, 0.1, 10, 10, fam.members[0].curves, truth, noiseCl,
                             noiseCm, 13)};
}

double knownValue(const OneraCoefficients& c, const std::string& name) {
    const bool lift = name.rfind("lift.", 0) == 0;
    const OneraLinear& z = lift ? c.lift : c.moment;
    const StallLaw& l = lift ? c.liftHighRe : c.momentHighRe;
    const std::string p = name.substr(lift ? 5 : 7);
    const std::pair<const char*, double> v[] = {
        {"lambda", z.lambda}, {"alpha", z.alpha}, {"s", z.s},       {"sigma", z.sigma},
        {"law_a0", l.a0},     {"law_a2", l.a2},   {"law_r0", l.r0}, {"law_r2", l.r2},
        {"law_e0", l.e0},     {"law_e2", l.e2}};
    for (const auto& [n, x] : v)
        if (p == n) return x;
    ADD_FAILURE() << "unknown parameter " << name;
    return NAN;
}

const ParameterRange& rangeOf(const OneraParameterRanges& r, const std::string& name) {
    const bool lift = name.rfind("lift.", 0) == 0;
    const std::string p = name.substr(lift ? 5 : 7);
    for (int i = 0; i < kOneraParameters; ++i)
        if (p == oneraParameterName(i)) return (lift ? r.lift : r.moment)[std::size_t(i)];
    ADD_FAILURE() << "unknown parameter " << name;
    return r.lift[0];
}
}  // namespace

TEST(OneraIdentification, JointFitRecoversKnownCoefficientsFromNoiseFreeLoops) {
    // Three frames (k = 0.1 and 0.25, M 0.036 and 0.072) synthesised by the time marching with
    // known coefficients, fitted jointly from Appendix D: without scatter the truth has zero
    // loop error, so the fit must return it to the solver's precision (observed ~1e-13; 1e-8
    // asserted) with vanishing standard errors.
    const OneraCoefficients truth = knownCoefficients();
    const auto frames = knownFrames(truth, 0, 0);
    const StaticCurveFamily fam = twoSettings();
    // Each frame's own static curves are what makes the truth exact (to round-off in the
    // interpolation); with one set for all, the M 0.072 frame gets the wrong curve.
    EXPECT_LT(pooledLoopError(frames, fam, truth, kFitLoop).cl.rms, 1e-14);
    EXPECT_GT(pooledLoopError(frames, fam.members[0].curves, truth, kFitLoop).cl.rms, 0.02);
    OneraFitOptions opt;
    opt.starts = 1;
    opt.loop = kFitLoop;
    const auto r = fitOnera(frames, fam, appendixD(), opt);
    EXPECT_EQ(r.liftStatus.code, flutter::SolverReason::Converged) << r.liftStatus.reason;
    EXPECT_EQ(r.momentStatus.code, flutter::SolverReason::Converged) << r.momentStatus.reason;
    EXPECT_GT(r.before.cl.rms, 0.05);
    EXPECT_LT(r.after.cl.rms, 1e-10);
    EXPECT_LT(r.after.cm.rms, 1e-10);
    ASSERT_EQ(r.parameters.size(), 17u);  // lift: 10; moment: σ_M and its law
    for (const auto& p : r.parameters) {
        const double t = knownValue(truth, p.name);
        EXPECT_NEAR(p.value, t, 1e-8 * std::max(1.0, std::abs(t))) << p.name;
        EXPECT_FALSE(p.atBound) << p.name;
        EXPECT_LT(p.standardError, 1e-8) << p.name;
    }
    // The set states where it comes from, and says when it is asked outside that.
    const OneraProvenance& pv = r.set.provenance;
    EXPECT_TRUE(pv.known);
    EXPECT_EQ(pv.frames, (std::vector<std::string>{"syn-a", "syn-b", "syn-c"}));
    EXPECT_EQ(pv.machMin, 0.036);
    EXPECT_EQ(pv.machMax, 0.072);
    EXPECT_EQ(pv.kMin, 0.1);
    EXPECT_EQ(pv.kMax, 0.25);
    EXPECT_FALSE(checkProvenance(r.set, 0.05, 0.2).outside());
    EXPECT_TRUE(checkProvenance(r.set, 0.05, 0.4).kOutside);
    EXPECT_TRUE(checkProvenance(r.set, 0.3, 0.1).machOutside);
}

TEST(OneraIdentification, JointFitRecoversKnownCoefficientsWithinTheirStandardErrors) {
    // The same frames with Gaussian scatter (σ 0.02 in c_l, 0.005 in c_m: the digitising
    // scatter of the NASA frames). Each estimate must lie within 3 standard errors of the
    // truth; the standard errors must be of the right size: the residual scale
    // s = rms·√(m/(m − p)) within 25% of the scatter (its own spread is 1/√(2(m − p)) ≈ 4%),
    // and the mean of ((estimate − truth)/se)² within [1/4, 4], i.e. the standard errors right
    // to a factor of 2 (neither inflated so that the first check cannot fail, nor too small).
    const OneraCoefficients truth = knownCoefficients();
    const double noiseCl = 0.02, noiseCm = 0.005;
    const auto frames = knownFrames(truth, noiseCl, noiseCm);
    OneraFitOptions opt;
    opt.starts = 1;
    opt.loop = kFitLoop;
    const auto r = fitOnera(frames, twoSettings(), appendixD(), opt);
    EXPECT_EQ(r.liftStatus.code, flutter::SolverReason::Converged) << r.liftStatus.reason;
    EXPECT_EQ(r.momentStatus.code, flutter::SolverReason::Converged) << r.momentStatus.reason;
    const auto ranges = physicalOneraRanges();
    double z2 = 0;
    int nl = 0, nm = 0;
    for (const auto& p : r.parameters) {
        const ParameterRange& pr = rangeOf(ranges, p.name);
        const double t = knownValue(truth, p.name);
        EXPECT_GE(p.value, pr.lo) << p.name;
        EXPECT_LE(p.value, pr.hi) << p.name;
        ASSERT_FALSE(p.atBound) << p.name;
        EXPECT_LE(std::abs(p.value - t), 3 * p.standardError) << p.name;
        z2 += std::pow((p.value - t) / p.standardError, 2);
        ++(p.name.rfind("lift.", 0) == 0 ? nl : nm);
    }
    z2 /= double(r.parameters.size());
    EXPECT_GE(z2, 0.25);
    EXPECT_LE(z2, 4.0);
    const double ml = r.after.cl.points, mm = r.after.cm.points;
    EXPECT_NEAR(r.after.cl.rms * std::sqrt(ml / (ml - nl)), noiseCl, 0.25 * noiseCl);
    EXPECT_NEAR(r.after.cm.rms * std::sqrt(mm / (mm - nm)), noiseCm, 0.25 * noiseCm);
}

TEST(OneraIdentification, PhysicalRangesHoldTheThesisCoefficientsAndRefuseReversedOnes) {
    // Appendix D is the thesis' physical set: every value it gives a fitted parameter lies
    // in the physical ranges (both laws), and the moment's lag stays as linear theory has it.
    const auto r = physicalOneraRanges();
    const OneraCoefficients d = appendixD();
    const double sigmaL = d.sigmaLift(5.9);
    const double lift[4] = {d.lift.lambda, d.lift.alpha, d.lift.s, sigmaL};
    for (int i = 0; i < 4; ++i) {
        EXPECT_GE(lift[i], r.lift[std::size_t(i)].lo) << oneraParameterName(i);
        EXPECT_LE(lift[i], r.lift[std::size_t(i)].hi) << oneraParameterName(i);
    }
    for (const StallLaw& l : {d.liftLowRe, d.liftHighRe}) {
        const double law[6] = {l.a0, l.a2, l.r0, l.r2, l.e0, l.e2};
        for (int i = 0; i < 6; ++i) {
            EXPECT_GE(law[i], r.lift[std::size_t(kLawA0 + i)].lo) << oneraParameterName(kLawA0 + i);
            EXPECT_LE(law[i], r.lift[std::size_t(kLawA0 + i)].hi) << oneraParameterName(kLawA0 + i);
        }
    }
    EXPECT_FALSE(r.moment[kLambda].fitted);
    EXPECT_FALSE(r.moment[kAlphaZ].fitted);
    EXPECT_FALSE(r.moment[kS].fitted);
    EXPECT_TRUE(r.moment[kSigma].fitted);
    EXPECT_GE(d.moment.sigma, r.moment[kSigma].lo);
    EXPECT_LE(d.moment.sigma, r.moment[kSigma].hi);
    EXPECT_THROW(oneraParameterName(kOneraParameters), flutter::InputError);

    OneraFitOptions opt;
    opt.fitMoment = false;
    opt.ranges.lift[kLambda] = {0.5, 0.1};
    const auto frame =
        synthesisedFrame("syn", 0.036, 0.1, 10, 10, naca0012McAlisterStatic(), appendixD());
    try {
        fitOnera({frame}, naca0012McAlisterStatic(), appendixD(), opt);
        FAIL() << "a reversed range was accepted";
    } catch (const flutter::InputError& e) {
        EXPECT_EQ(e.field(), "lift.lambda range");
    }
}

TEST(OneraIdentification, LeaveOneFrameOutFitsEachFoldWithoutItsFrame) {
    // Noise-free frames of one known set, started at the truth: every fold must recover it, so
    // every frame left out is predicted as well as in the fit (to round-off).
    const OneraCoefficients truth = knownCoefficients();
    const auto frames = knownFrames(truth, 0, 0);
    OneraFitOptions opt;
    opt.starts = 1;
    opt.maxIterations = 3;
    opt.fitMoment = false;
    opt.loop = kFitLoop;
    const auto r = leaveOneFrameOut(frames, twoSettings(), truth, opt, kFitLoop);
    ASSERT_EQ(r.folds.size(), 3u);
    ASSERT_EQ(r.rows.size(), 3u);
    EXPECT_EQ(r.all.set.provenance.frames.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto& fr = r.folds[i].set.provenance.frames;
        EXPECT_EQ(fr.size(), 2u);
        EXPECT_EQ(std::count(fr.begin(), fr.end(), frames[i].name), 0) << i;
        EXPECT_EQ(r.rows[i].frame, frames[i].name);
        EXPECT_EQ(r.rows[i].reducedFrequency, frames[i].reducedFrequency);
        EXPECT_LT(r.rows[i].inFit.cl.rms, 1e-12) << i;
        EXPECT_LT(r.rows[i].leftOut.cl.rms, 1e-12) << i;
    }
    EXPECT_THROW(leaveOneFrameOut({frames[0]}, twoSettings(), truth, opt), flutter::InputError);
}

namespace {
std::string extraFramePath(const std::string& name) {
    return testpaths::sharedDir() + "/data/mcalister-extra/frame_" + name + ".csv";
}
bool haveExtraFrames() {
    struct stat st {};
    return stat(extraFramePath("8210").c_str(), &st) == 0;
}
#define REQUIRE_EXTRA_FRAMES()                                                                     \
    do {                                                                                           \
        REQUIRE_FRAMES();                                                                          \
        if (!haveExtraFrames())                                                                    \
            GTEST_SKIP() << "extra NASA frames not found beside " << testpaths::framesDir();       \
    } while (0)

std::vector<AirfoilFrame> quasiStaticFrames() {
    return {readAirfoilFrame(testpaths::framePath("13205")),
            readAirfoilFrame(testpaths::framePath("13217")),
            readAirfoilFrame(extraFramePath("13115")), readAirfoilFrame(extraFramePath("13120"))};
}

double staticRms(const StaticCurve& c, const std::vector<AirfoilFrame>& frames, bool lift) {
    double ss = 0;
    int n = 0;
    for (const auto& f : frames)
        for (const auto& p : lift ? f.cl : f.cm) {
            ss += std::pow(p.value - c.value(degToRad(p.alphaDeg)), 2);
            ++n;
        }
    return std::sqrt(ss / n);
}
}  // namespace

TEST(OneraIdentification, StaticCurvesPerTunnelSettingFitTheirOwnFramesBest) {
    REQUIRE_EXTRA_FRAMES();
    const auto qs = quasiStaticFrames();
    const auto fit = fitStaticCurveFamily(qs, naca0012TwoD());
    ASSERT_EQ(fit.family.members.size(), 2u);
    ASSERT_EQ(fit.fits.size(), 2u);
    const auto& lowM = fit.family.members[0];
    const auto& highM = fit.family.members[1];
    EXPECT_NEAR(lowM.mach, 0.036, 1e-12);
    EXPECT_NEAR(highM.mach, 0.070, 1e-12);
    EXPECT_EQ(lowM.frames, (std::vector<std::string>{"13205", "13217"}));
    EXPECT_EQ(highM.frames, (std::vector<std::string>{"13115", "13120"}));
    EXPECT_NEAR(highM.reynolds / lowM.reynolds, 0.070 / 0.036, 1e-12);
    // The M 0.036 member is the fit the built-in set pins.
    const auto b = naca0012McAlisterStatic();
    for (double d = -20; d <= 30; d += 0.5)
        EXPECT_NEAR(lowM.curves.lift.value(degToRad(d)), b.lift.value(degToRad(d)), 1e-4) << d;
    // Each setting's curves describe its own frames better than the other setting's do.
    const std::vector<AirfoilFrame> lowFrames{qs[0], qs[1]}, highFrames{qs[2], qs[3]};
    for (bool lift : {true, false}) {
        auto own = [&](const MachCurves& m) -> const StaticCurve& {
            return lift ? m.curves.lift : m.curves.moment;
        };
        EXPECT_LT(staticRms(own(lowM), lowFrames, lift), staticRms(own(highM), lowFrames, lift));
        EXPECT_LT(staticRms(own(highM), highFrames, lift), staticRms(own(lowM), highFrames, lift));
    }
    std::printf("static curves per setting: M %.3f cl rms %.3f cm rms %.3f; M %.3f cl rms %.3f "
                "cm rms %.3f\n",
                lowM.mach, fit.fits[0].liftAfter.rms, fit.fits[0].momentAfter.rms, highM.mach,
                fit.fits[1].liftAfter.rms, fit.fits[1].momentAfter.rms);
}

namespace {
void printLeaveOneOutTable(const LeaveOneOutResult& r, const StaticCurveFamily& fam) {
    std::printf("| frame | M | k | static curves | cl RMS in fit | cl RMS left out | cm RMS in "
                "fit | cm RMS left out |\n|---|---|---|---|---|---|---|---|\n");
    double sum = 0, worst = 0;
    for (const auto& row : r.rows) {
        std::printf("| %s | %.3f | %.3f | M %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                    row.frame.c_str(), row.mach, row.reducedFrequency, fam.nearest(row.mach).mach,
                    row.inFit.cl.rms, row.leftOut.cl.rms, row.inFit.cm.rms, row.leftOut.cm.rms);
        sum += row.leftOut.cl.rms;
        worst = std::max(worst, row.leftOut.cl.rms);
    }
    std::printf("left out: mean cl RMS %.3f, worst %.3f\n", sum / double(r.rows.size()), worst);
    for (std::size_t i = 0; i <= r.folds.size(); ++i) {
        const OneraFitResult& f = i == 0 ? r.all : r.folds[i - 1];
        std::printf("%s: pooled cl %.3f -> %.3f, cm %.3f -> %.3f; lift %s (%d it), moment %s "
                    "(%d it)\n",
                    f.set.name.c_str(), f.before.cl.rms, f.after.cl.rms, f.before.cm.rms,
                    f.after.cm.rms, toString(f.liftStatus.code).c_str(), f.liftStatus.iterations,
                    toString(f.momentStatus.code).c_str(), f.momentStatus.iterations);
    }
    std::printf("all frames: parameters\n");
    for (const auto& p : r.all.parameters)
        std::printf("  %-16s %9.4f +- %.3g%s\n", p.name.c_str(), p.value, p.standardError,
                    p.atBound ? " (at a bound)" : "");
    std::printf("%s\n", toJson(r.all.set).dump(2).c_str());
}
}  // namespace

TEST(OneraIdentification, LeaveOneFrameOutOverTheMeasuredFrames) {
    // docs/validation-aero.md's table: every dynamic frame at M <= 0.11, each predicted with
    // the static curves of the quasi-static frames nearest its Mach number; minutes of fitting,
    // so it runs only when asked (FLUTTERLAB_LONG_VALIDATION=1).
    REQUIRE_EXTRA_FRAMES();
    const char* on = std::getenv("FLUTTERLAB_LONG_VALIDATION");
    if (!on || std::string(on) != "1")
        GTEST_SKIP() << "minutes of fitting: run with FLUTTERLAB_LONG_VALIDATION=1";
    const StaticCurveFamily fam = fitStaticCurveFamily(quasiStaticFrames(), naca0012TwoD()).family;
    const std::vector<AirfoilFrame> frames{readAirfoilFrame(testpaths::framePath("8019")),
                                           readAirfoilFrame(testpaths::framePath("8102")),
                                           readAirfoilFrame(testpaths::framePath("8114")),
                                           readAirfoilFrame(extraFramePath("8210")),
                                           readAirfoilFrame(extraFramePath("8214"))};
    OneraFitOptions opt;
    opt.name = "onera-naca0012-k0.1-0.25";
    opt.progress = [](double f, const std::string& m) {
        static int last = -1;
        if (int(f * 20) != last) std::printf("  %3.0f%% %s\n", 100 * f, m.c_str());
        last = int(f * 20);
        std::fflush(stdout);
        return true;
    };
    const auto r = leaveOneFrameOut(frames, fam, appendixD(), opt);
    printLeaveOneOutTable(r, fam);
    for (const auto& f : r.folds) {
        EXPECT_LT(f.after.cl.rms, f.before.cl.rms) << f.set.name;
        EXPECT_LT(f.after.cm.rms, f.before.cm.rms) << f.set.name;
    }
    const auto far = readAirfoilFrame(testpaths::framePath("10022"));
    const auto check = checkProvenance(r.all.set, far.mach, far.reducedFrequency);
    EXPECT_TRUE(check.machOutside);
    std::printf("frame 10022: %s\n", check.message.c_str());
}
