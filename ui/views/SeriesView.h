#pragma once
// A test series at work (docs/ui/application.md, Run logging to Analyses): the run log form and the
// model options (on the left, or in the window's Run log dock once detachControls() gave them
// away), and the series' plots (steady tip deflection and twist against root angle, U-g, U-f,
// flutter boundary, LCO mean deflection, total tip angle and amplitudes). Every save reloads the
// measured runs at once; the runs grid under the plots lists them (RunsGrid); the predictions are
// computed in the background (AnalysisRunner, cached by input hash) and overlaid when they arrive;
// until then a badge says they are pending.
#include "ui/analysis/SeriesAnalysis.h"

#include <QPointer>
#include <QWidget>
#include <memory>
#include <optional>

class QTabWidget;
class QUndoStack;

namespace flutter::ui {

class AnalysisRunner;
class DatabaseSession;
class ModelOptionsPanel;
class PlotView;
class RunLogForm;
class RunsGrid;

class SeriesView : public QWidget {
    Q_OBJECT
public:
    SeriesView(DatabaseSession& session, QUndoStack& undo, AnalysisRunner& runner,
               std::int64_t seriesId, QWidget* parent = nullptr);
    ~SeriesView() override;

    std::int64_t seriesId() const { return seriesId_; }
    RunLogForm& runForm() { return *form_; }
    ModelOptionsPanel& optionsPanel() { return *options_; }
    QTabWidget& plotTabs() { return *plots_; }
    // The series' runs as a table under the plots (RunsGrid: edit, copy, paste, selection).
    RunsGrid& runsGrid() { return *grid_; }
    PlotView& steadyPlot() { return *steadyDeflection_; }
    PlotView& lcoPlot(int quantity) { return *lco_[quantity]; }  // LcoQuantity order
    std::vector<PlotView*> plotViews() const;
    // The run form and the model options (left of the plots until a window docks them: then
    // the plots fill the view). The view deletes them with itself wherever they live.
    QWidget* detachControls();
    bool hasPrediction() const { return prediction_.has_value(); }

    void refresh();            // reload runs and redraw (and recompute when the inputs changed)
    void requestPrediction();  // (re)start the background analysis for the current inputs

private:
    void linkSelection();
    void connectOptionsAndPredictions(QUndoStack& undo);
    DatabaseSession& session_;
    AnalysisRunner& runner_;
    std::int64_t seriesId_;
    QString owner_;
    QPointer<QWidget> controls_;
    RunLogForm* form_ = nullptr;
    ModelOptionsPanel* options_ = nullptr;
    QTabWidget* plots_ = nullptr;
    RunsGrid* grid_ = nullptr;
    PlotView *steadyDeflection_ = nullptr, *steadyTwist_ = nullptr, *vg_ = nullptr, *vf_ = nullptr,
             *boundary_ = nullptr;
    PlotView* lco_[4] = {};  // mean deflection, total tip angle, deflection and twist amplitudes
    std::optional<SeriesPrediction> prediction_;
    std::string predictionKey_;  // cache key text of prediction_ / the running job
    QString state_ = "pending";
};

}  // namespace flutter::ui
