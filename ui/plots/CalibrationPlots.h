#pragma once
// The plots of one calibration version of a bridge channel (docs/calibration.md, "Static
// calibration"; the fit and its statistics are core/calibration/LineFit.h): its points and
// fitted line with the confidence band of the line, the earlier versions of the same channel
// overlaid, the flagged outliers marked, and the residuals against the output. PlotSpec
// factories, so the screen, the exports and the report draw the same plots.
//
// The fit of a version is output = a + b * physical (core/calibration/CalibrationFit.h), and
// the stored record its classical inverse with the points it used (CalibrationRecord.h). The
// plots refit a + b x from the stored points exactly as calibrationInForce does, so they show
// the fit, its residuals and outlier flags as the lab made them; the band is the confidence
// band of the line:
//   y_hat(x) +- t_{1-alpha/2, n-2} s sqrt(1/n + (x - x_bar)^2 / Sxx).
// x: the tip deflection [mm] or twist [deg]; y: the bridge output in its unit.
#include "core/calibration/LineFit.h"
#include "core/lab/GaugeRecords.h"
#include "ui/plots/PlotSpec.h"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace flutter::ui {

// One stored version (SI, as lab::Calibration).
struct CalibrationVersion {
    std::int64_t id = 0;
    bool twist = false;  // torsion channel: y is the tip twist [rad]; bending: deflection [m]
    QString date;
    bool simulated = false;
    double slope = 0, intercept = 0;                // stored: physical = intercept + slope output
    std::vector<std::pair<double, double>> points;  // (output, physical)
};

struct CalibrationPlotData {
    QString title;  // e.g. "P-0290 bending, version 4"; empty: made from the version
    CalibrationVersion version;
    std::vector<CalibrationVersion> previous;  // earlier versions of the channel, oldest first
    QString outputUnit = "V";                  // of the bridge output (x)
    double confidence = 0.95;                  // of the band
    double flagThreshold = 3.0;                // |studentised residual| flagged
    QStringList badges;
};

CalibrationVersion calibrationVersion(const lab::Calibration& c);
// The plots' data of `version` with the earlier versions (lower ids) of the same specimen and
// channel found in `all` overlaid, oldest first; a simulated version is badged.
CalibrationPlotData calibrationPlotData(const lab::Calibration& version,
                                        const std::vector<lab::Calibration>& all,
                                        const QString& outputUnit);

// The fit output = a + b physical (SI physical) refitted from the version's points, with its
// diagnostics; nullopt (and why in `reason`) when the points cannot carry a line (fewer than
// 3, all at one load, non-finite).
struct CalibrationAnalysis {
    calibration::LineFit fit;
    calibration::LineFitDiagnostics diagnostics;
};
std::optional<CalibrationAnalysis>
analyseCalibration(const CalibrationVersion& v, double flagThreshold, QString* reason = nullptr);

// Points (hollow), flagged points (filled diamonds), fitted line (solid), confidence band
// (dashed), earlier versions (dotted, their stored lines inverted to output = (x - c) / m).
PlotSpec calibrationPlot(const CalibrationPlotData& data);
// Residuals y_i - y_hat(x_i) [output unit] against the output y_i, the zero line, ±3 s
// (dotted), and the flagged points.
PlotSpec calibrationResidualPlot(const CalibrationPlotData& data);
// "R² = 0.999870", "slope = … ± … V per mm (standard error)", "intercept = … ± … V (standard
// error)", "residual standard error s = … V, n = 8", "flagged (|t| > 3): none".
QStringList calibrationStatistics(const CalibrationPlotData& data);

}  // namespace flutter::ui
