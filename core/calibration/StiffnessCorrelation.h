#pragma once
// Stiffness correlation (docs/calibration.md §7; thesis §2.2, §3.2, §4.2): the empirical cubic
// torsional stiffening K22^C of (2-13), K22 = K22^L + K22^C q_t², fitted to a specimen's static
// test points by nonlinear least squares on the Ritz static model, and measured versus predicted
// bending and torsion stiffness.
//
// Fit. For each point i with tip load (F_i, M_i) the model's tip twist θ_i(K) comes from
// solveStatic (Newton–Raphson on K q + K22^C q_t³ e_t = Q, (2-22)-(2-23)) on a copy of the linear
// model with cubicTorsion = K. K minimises Σ (θ_i(K) − θ_i,meas)² (twist residuals only: K22^C
// enters the torsion row alone, the deflection hardly depends on it). Levenberg–Marquardt
// (core/numerics/LevenbergMarquardt.h) on the scaled parameter p = K / K_ref,
// K_ref = K22^L / q_ref², q_ref the linear torsion coordinate at the point of largest linear
// twist (so p = 1 doubles the torsional stiffness there). K is not bounded below (so its
// standard error exists and a linear specimen gives K ≈ 0 within it); the SE is the Gauss–Newton
// s √((JᵀJ)⁻¹), s² = SSE/(n − 1).
//
// Stiffness. Bending: the line w = a + b F through the pure-force points (M = 0), measured
// stiffness 1/b [N/m]; torsion: θ = a + b M through the pure-moment points (F = 0), 1/b
// [N m/rad]. Predicted: the same line fitted through the model's outputs at the same loads,
// once linear (K22^C = 0) and once with the fitted K22^C. Percent difference
// 100 (measured − predicted) / predicted.
#include "core/calibration/LineFit.h"
#include "core/calibration/StaticReadings.h"
#include "core/numerics/SolverStatus.h"
#include "core/structure/StaticSolver.h"
#include "core/structure/StructuralModel.h"

#include <optional>
#include <vector>

namespace flutter::calibration {

struct StiffnessCorrelationOptions {
    double initialCubicTorsion = 0;  // start of the fit [N/m³]
    structure::StaticOptions staticOptions;
    int maxIterations = 60;
};

struct StiffnessComparison {
    int n = 0;                   // points on the line
    double measured = 0;         // 1/slope of the measured line [N/m or N m/rad]
    double measuredSE = 0;       // slopeSE / slope²
    double predictedLinear = 0;  // model without cubic stiffening
    double predictedFitted = 0;  // model with the fitted K22^C
    double percentDifferenceLinear = 0, percentDifferenceFitted = 0;
};

struct StiffnessCorrelation {
    double cubicTorsion = 0;    // fitted K22^C [N/m³] (generalised, on the 1st torsion coordinate)
    double cubicTorsionSE = 0;  // its standard error
    double referenceCubicTorsion = 0;                     // K_ref (scale of the fit, see above)
    int n = 0;                                            // points in the fit
    double rmsTwistLinearRad = 0, rmsTwistFittedRad = 0;  // RMS twist residual without / with K22^C
    std::vector<double> predictedTwistRad;                // per point, with the fitted K22^C
    std::optional<StiffnessComparison> bending;  // needs >= 3 pure-force points with varied F
    std::optional<StiffnessComparison> torsion;  // needs >= 3 pure-moment points with varied M
    SolverStatus status;
};

// `linearModel` is the specimen's Ritz model (its own cubicTorsion is ignored). Needs at least 2
// points with a load and a non-zero predicted twist (InputError otherwise).
StiffnessCorrelation correlateStiffness(const structure::StructuralModel& linearModel,
                                        const std::vector<StaticReading>& points,
                                        const StiffnessCorrelationOptions& options = {});

// The model's tip deflection and twist for a point's loads with a given K22^C.
structure::StaticResult predictStaticPoint(const structure::StructuralModel& linearModel,
                                           double cubicTorsion, const StaticReading& point,
                                           const structure::StaticOptions& options = {});

}  // namespace flutter::calibration
