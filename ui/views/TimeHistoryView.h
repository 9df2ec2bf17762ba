#pragma once
// A run's stored time history (the run's tree node, "Time history"): one zoomable plot per
// stored channel (bending and torsion outputs against time) with the reduction's record mean,
// mean ± amplitude and fitted sine at the common frequency marked (TimeHistoryPlots.h), and
// one line of the reduction's numbers. A run with no stored history shows one line saying so.
#include "db/Database.h"
#include "ui/plots/TimeHistoryPlots.h"

#include <QWidget>
#include <vector>

class QLabel;

namespace flutter::ui {

class PlotView;

// The run's stored history and its reduction (reduceForDisplay). InputError when the run is
// not stored; data.history without channels when it has no stored time history.
TimeHistoryPlotData storedTimeHistoryPlotData(db::Database& d, std::int64_t runId);

class TimeHistoryView : public QWidget {
    Q_OBJECT
public:
    TimeHistoryView(db::Database& d, std::int64_t runId, QWidget* parent = nullptr);
    QString title() const { return title_; }
    const std::vector<PlotView*>& plots() const { return plots_; }
    QString summaryText() const;  // the reduction's numbers, or why there is nothing to plot

private:
    QString title_;
    std::vector<PlotView*> plots_;
    QLabel* summary_ = nullptr;
};

}  // namespace flutter::ui
