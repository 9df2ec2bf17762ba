#include "ui/views/CalibrationView.h"

#include "core/common/Error.h"
#include "db/CalibrationRepository.h"
#include "db/StaticTestRepository.h"
#include "ui/plots/PlotView.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace flutter::ui {

CalibrationPlotData storedCalibrationPlotData(db::Database& d, std::int64_t id) {
    auto& c = d.connection();
    db::CalibrationRepository repo(c);
    const auto cal = repo.find(id);
    if (!cal) throw InputError("calibration id", std::to_string(id), "is not in the database");
    QString unit = "output unit";
    if (cal->staticTestId)
        if (const auto t = db::StaticTestRepository(c).find(cal->staticTestId))
            unit = QString::fromStdString(lab::toString(t->outputUnit));
    CalibrationPlotData data = calibrationPlotData(*cal, repo.forSpecimen(cal->specimenCode), unit);
    data.badges << (cal->supersededBy ? QString("superseded by version %1").arg(cal->supersededBy)
                                      : QStringLiteral("in force"));
    return data;
}

CalibrationView::CalibrationView(db::Database& d, std::int64_t id, QWidget* parent)
    : QWidget(parent) {
    const CalibrationPlotData data = storedCalibrationPlotData(d, id);
    title_ = data.title;
    auto* layout = new QVBoxLayout(this);
    auto* plots = new QHBoxLayout;
    line_ = new PlotView(calibrationPlot(data));
    residuals_ = new PlotView(calibrationResidualPlot(data));
    plots->addWidget(line_, 3);
    plots->addWidget(residuals_, 2);
    layout->addLayout(plots, 1);
    statistics_ = new QLabel(calibrationStatistics(data).join("\n"));
    statistics_->setObjectName("CalibrationStatistics");
    statistics_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(statistics_);
}

QString CalibrationView::statisticsText() const { return statistics_->text(); }

}  // namespace flutter::ui
