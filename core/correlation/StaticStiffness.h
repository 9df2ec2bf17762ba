#pragma once
// Static stiffnesses of a static test against the structural model (the correlation report,
// docs/cli/report.md, "What a report contains"; thesis Figures 14-15): the slopes of the
// measured load–deflection and moment–twist points against the linear Ritz solution for the
// same tip load (core/structure, model.md §5).
//
// A tip load F applied at the chord fraction a from the leading edge acts at y = c(1/2 − a)
// (y from mid-chord, positive toward the leading edge), i.e. a force F at mid-chord plus the
// nose-up moment M = F c (1/2 − a) about the mid-chord (model.md §5's TipLoad). The measured
// stiffnesses are the reciprocal least-squares slopes (with intercept, so a pointer zero offset
// does not bias them):  k_b = 1 / (dδ/dF),  k_t = 1 / (dθ/dM) with M = F c (1/2 − a).
// A couple test (lab::StaticLoadKind::Couple: ±F at the leading and trailing edges) has no
// tip force and M = F c: it gives k_t only.
// The predicted ones are the same quotients of the linear solution for F = 1 N (the model is
// linear without K22^C, so the quotient is the slope): k_b = 1/δ(1 N), k_t = M(1 N)/θ(1 N).
#include "core/lab/LabRecords.h"
#include "core/structure/StructuralModel.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flutter::correlation {

struct StiffnessValue {
    std::optional<double> predicted, measured;  // N/m (bending) or N·m/rad (torsion)
    std::string missingReason;                  // why a value is absent ("" when both present)
};

struct CubicTorsionStiffness {
    std::optional<double> predicted;  // [N·m/rad]
    std::string missingReason;
    std::vector<std::pair<double, double>> momentTwist;  // (M [N·m], θ [rad]) of the model
};

struct StaticCorrelation {
    std::string testLabel;
    double loadChordPosition = 0.25;
    lab::StaticLoadKind loadKind = lab::StaticLoadKind::Force;
    StiffnessValue bending;  // F / δ [N/m]
    StiffnessValue torsion;  // M / θ [N·m/rad]
    // Measured points (SI) for the plots: (F [N], δ [m]) and (M [N·m], θ [rad]).
    std::vector<std::pair<double, double>> loadDeflection, momentTwist;
    // Predicted lines through the measured load range: (F, δ) and (M, θ).
    std::vector<std::pair<double, double>> predictedLoadDeflection, predictedMomentTwist;
    // With the specimen's K22^C (cubicTorsionStiffness below), when the report has one.
    std::optional<CubicTorsionStiffness> withCubic;
};

// The tip load of a point: `load`, else g · `weights`; nullopt when neither is given.
std::optional<double> pointLoad(const lab::StaticTestPoint& p);

// Correlates one static test with the model (linear: the model's K22^C is not used).
StaticCorrelation correlateStaticTest(const structure::StructuralModel& model,
                                      const lab::StaticTest& test);

// The torsional stiffness of a model with cubic stiffening (its cubicTorsion, (2-13)) as the
// test measures it: the reciprocal least-squares slope of the model's tip twist (nonlinear static
// solve, model.md §5) against the tip moment at every measured load — a secant over the measured
// range, like the measured one — and the model's (M, θ) points for the plot. Absent with the
// reason when the test has no tip moment or a solve does not converge.
CubicTorsionStiffness cubicTorsionStiffness(const structure::StructuralModel& cubicModel,
                                            const lab::StaticTest& test);

}  // namespace flutter::correlation
