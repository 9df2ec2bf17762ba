#pragma once
// Several test series in one set of plots (docs/ui/plots-and-reports.md, Overlay of series):
// two days of the same series (same specimen and root angle), or the flutter boundaries of two
// specimens such as P-0290 and P+1520.
//
// OverlayChooser (View ▸ Overlay series…, a tab, no dialog) lists every test series of the open
// database that has a specimen, as a checkable list; "Overlay" with two or more checked asks for
// an OverlayView, fewer is refused with a message in the panel (and nothing opens).
//
// OverlayView has the series view's plot tabs (steady deflection and twist, U-g, U-f, flutter
// boundary, LCO mean deflection, total tip angle and amplitudes), each with every chosen series'
// measured runs and its own prediction (overlaySeriesPlots, PlotOverlay.h: colour and symbol by
// series, legend entries prefixed by the series' name). The predictions are the series view's
// (seriesPredictionRequest on the same AnalysisRunner and cache): a series already predicted in
// its own view arrives at once, and until a prediction is in its badge says it is pending.
#include "ui/analysis/SeriesAnalysis.h"

#include <QList>
#include <QWidget>
#include <optional>
#include <string>
#include <vector>

class QLabel;
class QListWidget;
class QPushButton;
class QTabWidget;

namespace flutter::ui {

class AnalysisRunner;
class DatabaseSession;
class PlotView;

class OverlayChooser : public QWidget {
    Q_OBJECT
public:
    explicit OverlayChooser(DatabaseSession& session, QWidget* parent = nullptr);

    QListWidget& list() { return *list_; }
    QPushButton& overlayButton() { return *button_; }
    // Lists the series again (the database changed), keeping the checks of those still there.
    void reload();
    // Checks exactly those series (by id); ids not listed are ignored.
    void setChecked(const std::vector<qint64>& seriesIds);
    std::vector<qint64> checkedSeries() const;
    // The Overlay button: emits overlayRequested with the checked series (list order) when
    // there are two or more; otherwise the message says why and nothing is emitted.
    bool requestOverlay();
    QString message() const;

signals:
    void overlayRequested(const QList<qint64>& seriesIds);

private:
    DatabaseSession& session_;
    QListWidget* list_ = nullptr;
    QPushButton* button_ = nullptr;
    QLabel* message_ = nullptr;
};

class OverlayView : public QWidget {
    Q_OBJECT
public:
    // InputError when fewer than two series are given.
    OverlayView(DatabaseSession& session, AnalysisRunner& runner,
                const std::vector<qint64>& seriesIds, QWidget* parent = nullptr);
    ~OverlayView() override;

    const std::vector<qint64>& seriesIds() const { return ids_; }
    QStringList labels() const;  // the series' names, as the legend entries begin
    QTabWidget& plotTabs() { return *plots_; }
    // In the series view's tab order: steady deflection, steady twist, U-g, U-f, flutter
    // boundary, LCO mean deflection, total tip angle, deflection and twist amplitudes.
    const std::vector<PlotView*>& plotViews() const { return views_; }
    PlotView& boundaryPlot() { return *views_[4]; }
    bool hasPredictions() const;  // every series' prediction has arrived
    QString message() const;      // what could not be shown (a series deleted meanwhile)

    void refresh();  // reload the runs and redraw (and re-request changed predictions)

private:
    struct Part {
        qint64 id = 0;
        QString label, owner;
        std::string key;  // cache key text of the prediction / the running job
        std::optional<SeriesPrediction> prediction;
        QString state = "pending";
    };
    void request(Part& p);
    void received(const QString& owner, const Json* result, const QString& state);

    DatabaseSession& session_;
    AnalysisRunner& runner_;
    std::vector<qint64> ids_;
    std::vector<Part> parts_;
    QTabWidget* plots_ = nullptr;
    QLabel* message_ = nullptr;
    std::vector<PlotView*> views_;
    bool refreshing_ = false;
};

// The tab title of an overlay: "Overlay: A, B".
QString overlayTitle(const QStringList& labels);

}  // namespace flutter::ui
