#pragma once
// Experiment against theory for the entities of the tree (docs/ui/application.md, Plots): builds
// the PlotSpecs through the plot factories of PlotKinds.h from the database (repositories) and the
// cores. Provenance: a specimen built from a material that is not measured gets a badge on every
// plot of its numbers (provenanceBadges, ui/common/Provenance.h, the same as in the reports);
// simulated records' points are PlotPoint::simulated (PlotBuilder badges them).
#include "db/Database.h"
#include "ui/analysis/SeriesAnalysis.h"
#include "ui/plots/PlotKinds.h"

#include <QStringList>

namespace flutter::ui {

// The plots of one entity, measured (read from the database) over its prediction: the JSON
// result of the entity's PredictionRequest (EntityPredictions.h) computed in the background;
// `prediction` null while it is being computed or when it failed (`state` says which, in a
// badge). Never computes a prediction itself.

// Figures 14-15: load-deflection and moment-twist of a static test against the linear model
// and, when the specimen has a fitted K22^C, the model with cubic stiffening (dashed).
struct StaticPlots {
    PlotSpec loadDeflection, momentTwist;
};
StaticPlots staticTestPlots(db::Database& d, std::int64_t staticTestId,
                            const Json* prediction = nullptr, const QString& state = "computing…");

// Table 1 and Figure 16: measured against predicted frequencies (rows: mode, measured Hz,
// predicted Hz) and node lines (free vibration with 5 modes + ModeShape::nodeLines).
struct VibrationPlots {
    PlotSpec nodeLines;
    std::vector<QStringList> frequencyRows;
};
VibrationPlots vibrationTestPlots(db::Database& d, std::int64_t vibrationTestId,
                                  const Json* prediction = nullptr,
                                  const QString& state = "computing…");

// Figure 17: a measured 2-D frame's C_L loop against the ONERA model (time marching of the
// frame's own motion; McAlister static curves, Appendix D coefficients).
PlotSpec airfoilFramePlot(db::Database& d, const std::string& frameName,
                          const Json* prediction = nullptr, const QString& state = "computing…");

// Figures 18-20 and 21-24: the series' runs (measured) over the predictions; `prediction` null
// while it is being computed (a badge says so). LCO (SeriesPlots.cpp): mean tip deflection,
// total tip angle (root angle + mean twist), deflection and twist amplitudes against U, the
// HB cycles of each constant root angle dotted (thesis style); a line whose continuation
// found no cycle is absent and its note is a badge.
struct SeriesPlots {
    PlotSpec steadyDeflection, steadyTwist, vg, vf, flutterBoundary;
    PlotSpec lco[4];  // LcoQuantity order: mean deflection, total tip angle, deflection and twist
                      // amplitudes
};
SeriesPlots seriesPlots(db::Database& d, std::int64_t seriesId, const SeriesPrediction* prediction,
                        const QString& predictionState);

// Several series (of one or several specimens) in one set of plots, kind by kind
// (PlotOverlay.h): each series' runs and its own prediction, named by the label given.
SeriesPlots overlaySeriesPlots(const std::vector<std::pair<QString, SeriesPlots>>& series);

// The inputs of a series' prediction: velocity lines from its runs (0.5 m/s bins; 15 m/s
// when there is none yet), root angles 0..max(10°, largest run angle) by 1°.
SeriesAnalysisInputs seriesAnalysisInputs(db::Database& d, std::int64_t seriesId);

}  // namespace flutter::ui
