#pragma once
// Identification of model coefficients from measured frames (model.md §11, parameter
// identification): first the static curves from quasi-static frames (per flow condition,
// StaticCurveFamily.h), then the ONERA coefficients from dynamic frames, jointly over frames of
// several reduced frequencies and Mach numbers, each frame predicted with the static curves
// measured nearest its Mach number; by bounded Levenberg–Marquardt
// (core/numerics/LevenbergMarquardt.h) within physically meaningful ranges, with multiple
// starts; residuals are the loop-error residuals (LoopError.h), so "error after" is exactly
// what the fit minimised. Leave-one-frame-out validation at the end.
#include "core/aero/AirfoilFrame.h"
#include "core/aero/FrameLoop.h"
#include "core/aero/LoopError.h"
#include "core/aero/OneraCoefficients.h"
#include "core/aero/StaticCurve.h"
#include "core/aero/StaticCurveFamily.h"
#include "core/numerics/SolverStatus.h"

#include <array>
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

// Static curves per flow condition: the quasi-static frames grouped by Mach number
// (groupByMach), one fitStaticCurves per group; member i of the family is fits[i]'s curves,
// named `opt.name` plus "-M" and the group's mean Mach number.
struct StaticFamilyFit {
    StaticCurveFamily family;
    std::vector<StaticFitResult> fits;
};
StaticFamilyFit fitStaticCurveFamily(const std::vector<AirfoilFrame>& quasiStatic,
                                     const StaticCurveSet& initial,
                                     const StaticFitOptions& opt = {}, double machTolerance = 0.01);

// The ten ONERA parameters of one coefficient z, in this order: λ_z, α_z, s_z, σ_z (the linear
// part, OneraLinear) and a0, a2, r0, r2, e0, e2 (the stall law, StallLaw). k_v is never fitted.
enum OneraParameterIndex {
    kLambda = 0,
    kAlphaZ,
    kS,
    kSigma,
    kLawA0,
    kLawA2,
    kLawR0,
    kLawR2,
    kLawE0,
    kLawE2,
    kOneraParameters
};
// "lambda", "alpha", "s", "sigma", "law_a0", ... (ParameterEstimate names: "lift.lambda", ...).
const char* oneraParameterName(int index);

// The range a parameter may take in a fit, or fitted = false: kept at the initial set's value.
struct ParameterRange {
    double lo = 0, hi = 0;
    bool fitted = true;
};
struct OneraParameterRanges {
    std::array<ParameterRange, kOneraParameters> lift, moment;
};
// Physically meaningful ranges (docs/validation-aero.md, "Identification across reduced
// frequency and Mach number", gives the reasoning and the literature values):
//   lift:  λ_L ∈ [0.05, 0.5], α_L ∈ [0.4, 1] (the lag C_L(k) = (λ + iαk)/(λ + ik) is a lift
//          deficiency between Theodorsen's C(∞) ≈ 0.5 and none; published single-lag fits:
//          λ 0.15–0.2, α 0.53–0.55); s_L ∈ [0, 2π] (apparent mass: thin airfoil π, Appendix D
//          5.16); σ_L ∈ [0, 4π] (thin airfoil σ_L = a0L ≈ 2π);
//   law:   a0 ∈ [0.05, 1], a2 ∈ [0, 2]: a = 2dw > 0, a damped (stable) stall mode;
//          r0 ∈ [0.05, 0.6], r2 ∈ [0, 1]: √r > 0, the stall mode's reduced frequency;
//          e0 ∈ [−3, 0], e2 ∈ [−5, 0]: e ≤ 0, so that ΔC + e dΔC/dτ ≈ ΔC(τ + e) is a delay —
//          the stall cannot respond before its cause (Appendix D: e = −2.7 or −0.6 ΔC_L²);
//   moment: λ_M = 0, α_M = 1 and s_M kept (not fitted): about the quarter chord thin-airfoil
//          theory has no circulatory moment, hence no lag, and for pitch about the quarter chord
//          (every frame) s_M α' and α_M σ_M θ' are the same term, so only σ_M ∈ [−π, 0] is
//          fitted (linear theory −π/4: a pitch-damping moment); the moment's own law in the
//          lift's ranges.
OneraParameterRanges physicalOneraRanges();

// ONERA parameters fitted per coefficient (the moment equations do not involve the lift's
// ONERA parameters, so the two fits are independent), those of `ranges` that are fitted.
// The law fitted is the one for the frames' Reynolds regime (all frames must lie on the same
// side of criticalReynolds); the other is kept. A parameter that ends on a bound is held there
// and the others are refitted from that point (an active set: the projected
// Levenberg–Marquardt steps alone crawl when the optimum lies on a bound); it is reported with
// atBound and no standard error.
struct OneraFitOptions {
    bool fitLift = true, fitMoment = true;
    int starts = 3;
    int maxIterations = 40;
    FrameLoopOptions loop{LoopMethod::TimeMarching, 720, 4};
    std::string name = "onera-fitted";
    OneraParameterRanges ranges = physicalOneraRanges();
    ProgressCallback progress;
};
struct FrameErrors {
    std::string frame;
    LoopError before, after;
};
struct OneraFitResult {
    OneraCoefficients set;  // with its provenance: the frames, their Mach and k ranges
    std::vector<ParameterEstimate> parameters;  // the fitted ones, lift first
    std::vector<FrameErrors> frames;
    LoopError before, after;  // pooled over all fitted frames' points
    SolverStatus liftStatus, momentStatus;
};
// Joint fit over all `frames`, each predicted with curves.nearest(frame.mach).curves.
OneraFitResult fitOnera(const std::vector<AirfoilFrame>& frames, const StaticCurveFamily& curves,
                        const OneraCoefficients& initial, const OneraFitOptions& opt = {});
// The same with one curve set for every frame.
OneraFitResult fitOnera(const std::vector<AirfoilFrame>& frames, const StaticCurveSet& curves,
                        const OneraCoefficients& initial, const OneraFitOptions& opt = {});

// Pooled loop error of several frames (RMS over all points, max over all points).
LoopError pooledLoopError(const std::vector<AirfoilFrame>& frames, const StaticCurveSet& curves,
                          const OneraCoefficients& onera, const FrameLoopOptions& opt = {});
LoopError pooledLoopError(const std::vector<AirfoilFrame>& frames, const StaticCurveFamily& curves,
                          const OneraCoefficients& onera, const FrameLoopOptions& opt = {});

// Leave-one-frame-out validation: the set fitted to all frames, and for each frame the set
// fitted to all the others. Row i: frame i's loop error with the set fitted to all frames
// (inFit) and with the set fitted without it (leftOut), both predicted with `report`
// (default: as `analyze loop` predicts, 720 steps × 6 cycles).
struct LeaveOneOutRow {
    std::string frame;
    double mach = 0, reducedFrequency = 0;
    LoopError inFit, leftOut;
};
struct LeaveOneOutResult {
    OneraFitResult all;
    std::vector<OneraFitResult> folds;  // folds[i] was fitted without frame i
    std::vector<LeaveOneOutRow> rows;
};
LeaveOneOutResult leaveOneFrameOut(const std::vector<AirfoilFrame>& frames,
                                   const StaticCurveFamily& curves,
                                   const OneraCoefficients& initial,
                                   const OneraFitOptions& opt = {},
                                   const FrameLoopOptions& report = {});

}  // namespace flutter::aero
