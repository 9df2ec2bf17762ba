#pragma once
// A test series at work (docs/ui/application.md, Run logging to Analyses): the run log form and the
// model options (on the left, or in the window's Run log dock once detachControls() gave them
// away), and the series' plots (steady tip deflection and twist against root angle, U-g, U-f,
// flutter boundary, LCO mean deflection, total tip angle and amplitudes). Every save reloads the
// measured runs at once; the runs grid under the plots lists them (RunsGrid); the predictions are
// computed in the background (AnalysisRunner, cached by input hash) and overlaid when they arrive;
// until then a badge says they are pending. The "Damping trend" tab (a constant-root-angle series
// with stored time histories; otherwise one sentence says why there is nothing to show): the
// damping and frequency trends of the modes identified from the runs' responses beside the
// model's roots, with the predicted onset (MarginPlots.h), computed in the background too.
#include "ui/analysis/SeriesAnalysis.h"
#include "ui/plots/MarginPlots.h"

#include <QPointer>
#include <QWidget>
#include <memory>
#include <optional>

class QLabel;
class QStackedWidget;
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
    // Every plot, in tab order (the damping and the frequency trend last, both in its tab).
    std::vector<PlotView*> plotViews() const;
    PlotView& dampingTrendPlot() { return *dampingTrend_; }
    PlotView& frequencyTrendPlot() { return *frequencyTrend_; }
    QLabel& dampingTrendNote() { return *trendNote_; }        // why there is no trend
    QLabel& dampingTrendSummary() { return *trendSummary_; }  // onsets and runs left out
    bool dampingTrendShown() const;  // the plots (true) or the sentence (false)
    bool hasDampingTrend() const { return trend_.has_value(); }
    QWidget& dampingTrendTab() { return *trendTab_; }
    // The run form and the model options (left of the plots until a window docks them: then
    // the plots fill the view). The view deletes them with itself wherever they live.
    QWidget* detachControls();
    bool hasPrediction() const { return prediction_.has_value(); }

    void refresh();            // reload runs and redraw (and recompute when the inputs changed)
    void requestPrediction();  // (re)start the background analysis for the current inputs

private:
    void buildDampingTrendTab();
    void refreshDampingTrend();
    void showDampingTrend();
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
    QPointer<AnalysisRunner> runnerGuard_;  // cancels the trend's job on close if still there
    QString trendOwner_;
    QWidget* trendTab_ = nullptr;
    QStackedWidget* trendStack_ = nullptr;
    QLabel *trendNote_ = nullptr, *trendSummary_ = nullptr;
    PlotView *dampingTrend_ = nullptr, *frequencyTrend_ = nullptr;
    std::optional<MarginTrend> trend_;
    std::string trendKey_;  // cache key text of trend_ / the running job
    QString trendState_ = "pending";
};

}  // namespace flutter::ui
