#include "core/aero/OneraIdentification.h"
#include "TestPaths.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;
using flutter::units::degToRad;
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
