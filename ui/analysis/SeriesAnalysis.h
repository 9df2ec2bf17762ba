#pragma once
// The predictions a test series' plots overlay on its runs (thesis Figures
// 18-20), computed from plain inputs so that it runs on a worker thread (no db, no Qt):
// steady tip deflection/twist against root angle on each velocity line (core/aeroelastic
// steadyOverRootAngle, or the linear strip-theory solution when nonlinear aerodynamics is off),
// the U-g/U-f branches (analyzeUg), the stability boundary (stabilityBoundary: the first
// instability per root angle and every branch started there, model.md §11) and, for a
// constant-root-angle series, the harmonic-balance limit cycles on each of its root angles
// (lcoLine, Figures 21-24: mean tip deflection, total tip angle = root angle + mean tip twist,
// amplitudes against U). Results go through JSON so that db::PredictionCache can keep them.
#include "core/correlation/AeroelasticCorrelation.h"
#include "core/io/Json.h"
#include "core/laminate/Material.h"
#include "core/numerics/SolverStatus.h"
#include "core/structure/Specimen.h"
#include "ui/analysis/ModelOptions.h"

#include <string>
#include <vector>

namespace flutter::ui {

struct SeriesAnalysisInputs {
    structure::Specimen specimen;
    laminate::MaterialLibrary materials;
    ModelOptions options;
    std::vector<double> velocities;  // velocity lines [m/s]
    std::vector<double> rootAngles;  // [rad], ascending from 0
    std::vector<double>
        lcoRootAngles;  // [rad], lines of constant root angle for the LCO; empty: none
    Json specimenJson;  // the specimen as stored (cache key)

    Json cacheKey() const;  // what the prediction depends on
};

struct SteadyLine {
    double velocity = 0;
    std::vector<double> rootAngle, tipDeflection, tipTwist;  // SI; non-converged points left out
};
struct Branch {
    std::string name;
    std::vector<double> velocity, damping, frequencyHz;
};
// The HB limit cycles on one line of constant root angle: converged near-branch cycles only,
// in amplitude order; none (and `note` says why) when the continuation found none.
struct LcoPrediction {
    double rootAngle = 0;  // [rad]
    std::vector<double> velocity, meanTipDeflection, totalTipAngle, deflectionAmplitude,
        twistAmplitude;  // SI
    std::string note;    // why cycles are missing (empty when the whole line converged)
};
struct SeriesPrediction {
    std::vector<SteadyLine> steady;
    std::vector<Branch> ug;
    // Every branch of the stability boundary per root angle, `first` on the first instability.
    std::vector<correlation::BoundaryCurvePoint> boundary;
    std::vector<LcoPrediction> lco;
    std::vector<std::string> notes;  // what did not converge, what was left out

    Json toJson() const;
    static SeriesPrediction fromJson(const Json& j);
};

// Throws Cancelled when progress returns false, InputError on bad inputs.
SeriesPrediction computeSeriesPrediction(const SeriesAnalysisInputs& in,
                                         const ProgressCallback& progress);

}  // namespace flutter::ui
