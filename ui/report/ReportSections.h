#pragma once
// The sections of a correlation report, one builder per section, from correlation results
// (ReportComposer reads the database and calls them). Numbers are SI in, lab units out (mm,
// deg, Hz, m/s, N/m, N·m/rad), converted through core/common/Units.h.
#include "core/correlation/AeroelasticCorrelation.h"
#include "core/correlation/ModeCorrelation.h"
#include "core/correlation/StaticStiffness.h"
#include "core/lab/LabRecords.h"
#include "core/structure/StructuralModel.h"
#include "ui/plots/MarginPlots.h"
#include "ui/report/ReportDocument.h"

#include <map>
#include <vector>

namespace flutter::ui::reportsections {

// "n/a — " + reason (the text written in place of a missing number).
QString missingText(const std::string& reason);

void addStaticSection(ReportDocument& doc, const std::vector<correlation::StaticCorrelation>& tests,
                      const QStringList& badges);

struct VibrationTestRows {
    QString title;  // "sweep 2024-05-01"
    std::vector<correlation::ModeComparison> modes;
    std::vector<lab::VibrationMode> measured;
};
void addVibrationSection(ReportDocument& doc, const structure::StructuralModel& model,
                         const std::vector<VibrationTestRows>& tests, const QStringList& badges);

// Divergence, flutter per root angle, LCO amplitudes and their plots for one series.
void addAeroelasticSections(ReportDocument& doc, const QString& series,
                            const correlation::AeroelasticCorrelation& c,
                            const QStringList& badges);

// "Flutter margin: <series>" (docs/modal-identification.md §8): the method, the modes identified
// at each run beside the model's roots there (table), the onsets (the data's with their
// intervals, the model's first instability, the observed onset; table), the damping and the
// frequency trend (plots) and the runs left out.
void addFlutterMarginSection(ReportDocument& doc, const MarginTrend& trend,
                             const QStringList& badges);

void addRunsSection(ReportDocument& doc, const QString& series,
                    const std::vector<lab::WindTunnelRun>& runs);

// Calibration versions (all given), with the number of the runs that used each, and for the
// newest given version of each specimen channel its plot (CalibrationPlots.h: points, fitted
// line and confidence band, the earlier versions found in `history` overlaid) and statistics.
// outputUnits: the bridge output unit of a version, by id ("output unit" when absent).
void addCalibrationSection(ReportDocument& doc, const std::vector<lab::Calibration>& calibrations,
                           const std::vector<lab::WindTunnelRun>& runs,
                           const std::vector<lab::Calibration>& history = {},
                           const std::map<std::int64_t, QString>& outputUnits = {});

}  // namespace flutter::ui::reportsections
