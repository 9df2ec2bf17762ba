#pragma once
// Identification of model coefficients from measured frames (model.md §11, parameter
// identification): first the static curves from quasi-static frames, then the ONERA
// coefficients from dynamic frames, by bounded Levenberg–Marquardt
// (core/numerics/LevenbergMarquardt.h) with multiple starts; residuals are the loop-error
// residuals (LoopError.h), so "error after" is exactly what the fit minimised.
#include "core/aero/AirfoilFrame.h"
#include "core/aero/FrameLoop.h"
#include "core/aero/LoopError.h"
#include "core/aero/OneraCoefficients.h"
#include "core/aero/StaticCurve.h"
#include "core/numerics/SolverStatus.h"

#include <string>
#include <vector>

namespace flutter::aero {

struct ParameterEstimate {
    std::string name;
    double value = 0, standardError = 0;  // NaN standard error when the value sits at a bound
    bool atBound = false;
};

// Static curve model: C = a0 α below the break α_1, piecewise linear through the values at
// the fixed knots above it (StaticCurve::fromTable), odd in α. Fitted parameters per
// coefficient: a0, α_1, and one value per knot. Residuals: C_m − C(α_m) over all points of
// the quasi-static frames (both branches: their small hysteresis is averaged).
struct StaticFitOptions {
    std::vector<double> knotsDeg{12.5, 13.5, 15, 20, 25, 30};
    double breakMinDeg = 6, breakMaxDeg = 12.4;
    int starts = 3;
    std::string name = "naca0012-mcalister-static";
};
struct StaticFitResult {
    StaticCurveSet curves;
    std::vector<ParameterEstimate> lift, moment;
    ErrorStats liftBefore, liftAfter, momentBefore, momentAfter;
    SolverStatus liftStatus, momentStatus;
};
StaticFitResult fitStaticCurves(const std::vector<AirfoilFrame>& quasiStatic,
                                const StaticCurveSet& initial, const StaticFitOptions& opt = {});

// ONERA parameters fitted per coefficient (the moment equations do not involve the lift's
// ONERA parameters, so the two fits are independent):
//   lift:   λ_L, α_L, s_L, σ_L and the law constants a0, a2, r0, r2, e0, e2;
//   moment: λ_M, α_M, s_M, σ_M and the moment's own law constants.
// k_v stays at its linear-theory value. The law fitted is the one for the frames' Reynolds
// regime (all frames must lie on the same side of criticalReynolds); the other is kept.
struct OneraFitOptions {
    bool fitLift = true, fitMoment = true;
    int starts = 3;
    int maxIterations = 40;
    FrameLoopOptions loop{LoopMethod::TimeMarching, 720, 4};
    std::string name = "onera-fitted";
    ProgressCallback progress;
};
struct FrameErrors {
    std::string frame;
    LoopError before, after;
};
struct OneraFitResult {
    OneraCoefficients set;
    std::vector<ParameterEstimate> parameters;
    std::vector<FrameErrors> frames;
    LoopError before, after;  // pooled over all fitted frames' points
    SolverStatus liftStatus, momentStatus;
};
OneraFitResult fitOnera(const std::vector<AirfoilFrame>& frames, const StaticCurveSet& curves,
                        const OneraCoefficients& initial, const OneraFitOptions& opt = {});

// Pooled loop error of several frames (RMS over all points, max over all points).
LoopError pooledLoopError(const std::vector<AirfoilFrame>& frames, const StaticCurveSet& curves,
                          const OneraCoefficients& onera, const FrameLoopOptions& opt = {});

}  // namespace flutter::aero
