#pragma once
// A calibration version of one bridge channel (double-click in the project tree): its points
// and fitted line with the confidence band, the earlier versions of the channel overlaid, the
// residuals against the output with the flagged outliers, and the fit's statistics (R²,
// standard errors, residual standard error). The plots are CalibrationPlots.h's, as in the
// report. A version is immutable: the view reads it once.
#include "db/Database.h"
#include "ui/plots/CalibrationPlots.h"

#include <QWidget>

class QLabel;

namespace flutter::ui {

class PlotView;

// The version's data from the database: its record, the specimen's other versions, the
// output unit of the static test it was fitted to ("output unit" when none is stored).
// InputError when the version is not stored.
CalibrationPlotData storedCalibrationPlotData(db::Database& d, std::int64_t calibrationId);

class CalibrationView : public QWidget {
    Q_OBJECT
public:
    CalibrationView(db::Database& d, std::int64_t calibrationId, QWidget* parent = nullptr);
    QString title() const { return title_; }
    PlotView& linePlot() { return *line_; }
    PlotView& residualPlot() { return *residuals_; }
    QString statisticsText() const;

private:
    QString title_;
    PlotView* line_ = nullptr;
    PlotView* residuals_ = nullptr;
    QLabel* statistics_ = nullptr;
};

}  // namespace flutter::ui
