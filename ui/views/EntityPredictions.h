#pragma once
// The predictions the static-test, vibration-test and airfoil-frame views overlay
// (docs/ui/application.md, Plots and Analyses), split so that they run on the AnalysisRunner: a
// PredictionRequest is read from the database on the GUI thread (inputs copied into the job, cache
// key = what the result depends on) and its job runs on a worker with no db and no Qt widgets.
// Results travel as JSON (so db::PredictionCache can keep them) and are turned back into curves by
// the plot functions of CorrelationPlots.h.
#include "core/structure/Specimen.h"
#include "db/Database.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/plots/PlotKinds.h"

namespace flutter::ui {

struct PredictionRequest {
    std::string kind;  // PredictionCache kind
    Json key;          // PredictionCache inputs
    AnalysisRunner::Job job;
};

// Static test: linear and (when the specimen has a K22^C) cubic-stiffening load sweeps up to
// the test's largest load. Result {"load_deflection": curves, "moment_twist": curves} (SI).
PredictionRequest staticTestPrediction(db::Database& d, std::int64_t staticTestId);

// Vibration test: free vibration with 5 modes. Result {"modes": [{"hz", "lines": [[x, y]...]}]}
// (node lines in metres, y chordwise from the leading edge).
PredictionRequest vibrationTestPrediction(db::Database& d, std::int64_t vibrationTestId);

// Airfoil frame: the ONERA loop of the frame's motion. Result {"loop": curves}.
PredictionRequest airfoilFramePrediction(db::Database& d, const std::string& frameName);

// Test series: the series' predictions (computeSeriesPrediction of seriesAnalysisInputs,
// CorrelationPlots.h). Result SeriesPrediction::toJson. The one request of the series view and
// the overlay view: both find what the other computed in the cache.
PredictionRequest seriesPredictionRequest(db::Database& d, std::int64_t seriesId);

// The specimen as stored; InputError("specimen", code, …) when it is not in the database.
structure::Specimen storedSpecimen(db::Database& d, const std::string& code);

// What a model of the specimen depends on, as a cache key: its definition and the materials
// it uses as stored (db::specimenToJson without its gauges, tests, calibrations and series,
// and without its notes), so that logging a test or a run does not invalidate the
// predictions of the others.
Json specimenModelJson(db::Database& d, const std::string& code);

Json curvesToJson(const std::vector<PredictedCurve>& curves);
std::vector<PredictedCurve> curvesFromJson(const Json& j);

}  // namespace flutter::ui
