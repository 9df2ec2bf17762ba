#include "ui/views/SeriesView.h"

#include "db/MaterialRepository.h"
#include "db/PredictionCache.h"
#include "db/SeriesRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/common/Provenance.h"
#include "ui/data/DatabaseSession.h"
#include "ui/data/ModelOptionsCommand.h"
#include "ui/editors/RunLogForm.h"
#include "ui/plots/PlotView.h"
#include "ui/views/CorrelationPlots.h"
#include "ui/views/DampingTrend.h"
#include "ui/views/EntityPredictions.h"
#include "ui/views/ModelOptionsPanel.h"
#include "ui/views/RunsGrid.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QUndoStack>
#include <QVBoxLayout>

namespace flutter::ui {

SeriesView::SeriesView(DatabaseSession& session, QUndoStack& undo, AnalysisRunner& runner,
                       std::int64_t seriesId, QWidget* parent)
    : QWidget(parent), session_(session), runner_(runner), seriesId_(seriesId),
      owner_(QString("series:%1").arg(seriesId)), runnerGuard_(&runner),
      trendOwner_(QString("series-margin:%1").arg(seriesId)) {
    setObjectName("SeriesView");
    auto* split = new QSplitter(this);
    auto* left = new QWidget();
    auto* lv = new QVBoxLayout(left);
    form_ = new RunLogForm(session, undo, seriesId);
    auto* optBox = new QGroupBox(tr("Model options"));
    auto* ov = new QVBoxLayout(optBox);
    options_ = new ModelOptionsPanel();
    ov->addWidget(options_);
    lv->addWidget(form_);
    lv->addWidget(optBox);
    auto* scroll = new QScrollArea();
    controls_ = scroll;
    scroll->setWidget(left);
    scroll->setWidgetResizable(true);
    scroll->setMinimumWidth(340);
    split->addWidget(scroll);
    plots_ = new QTabWidget();
    auto add = [&](const QString& title) {
        auto* v = new PlotView(PlotSpec{});
        plots_->addTab(v, title);
        return v;
    };
    steadyDeflection_ = add(tr("Steady deflection"));
    steadyTwist_ = add(tr("Steady twist"));
    vg_ = add(tr("U-g"));
    vf_ = add(tr("U-f"));
    boundary_ = add(tr("Flutter boundary"));
    const QString lcoTabs[4] = {tr("LCO mean deflection"), tr("LCO total tip angle"),
                                tr("LCO deflection amplitude"), tr("LCO twist amplitude")};
    for (int k = 0; k < 4; ++k) lco_[k] = add(lcoTabs[k]);
    buildDampingTrendTab();
    // The runs grid under the plots: the plots keep the width and two thirds of the height.
    auto* column = new QSplitter(Qt::Vertical);
    column->setObjectName("PlotsOverRuns");
    column->addWidget(plots_);
    grid_ = new RunsGrid(session, undo, seriesId);
    column->addWidget(grid_);
    column->setStretchFactor(0, 2);
    column->setStretchFactor(1, 1);
    column->setSizes({500, 250});
    split->addWidget(column);
    split->setStretchFactor(1, 1);
    split->setSizes({360, 1000});  // the plots get the room
    auto* h = new QHBoxLayout(this);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(split);

    linkSelection();
    connectOptionsAndPredictions(undo);
    refresh();
}

// One run selection for the grid and every plot: rows selected in the grid are ringed in each
// plot; a point clicked in a plot selects its row and is ringed everywhere.
void SeriesView::linkSelection() {
    for (PlotView* v : plotViews()) {
        connect(grid_, &RunsGrid::runsSelected, v, &PlotView::setHighlightedRuns);
        connect(v, &PlotView::runClicked, this, [this](qint64 id) {
            grid_->selectRun(id);
            for (PlotView* w : plotViews()) w->setHighlightedRuns(grid_->selectedRunIds());
        });
    }
}

// The model options panel as undoable commands, and the background predictions' results.
void SeriesView::connectOptionsAndPredictions(QUndoStack& undo) {
    if (session_.isOpen())
        options_->setOptions(loadModelOptions(session_.database().connection(), seriesId_));
    // A change in the panel is an undoable command; undo / redo show what is stored (not
    // while the panel already does: keeps the cursor and the typing of an editable field).
    connect(options_, &ModelOptionsPanel::optionsChanged, this, [this, &undo] {
        if (!session_.isOpen()) return;
        try {
            auto& c = session_.database().connection();
            const ModelOptions before = loadModelOptions(c, seriesId_);
            const ModelOptions after = options_->options();
            if (before.toJson() == after.toJson()) return;
            const auto series = db::SeriesRepository(c).find(seriesId_);
            undo.push(new ModelOptionsCommand(session_, seriesId_,
                                              series ? QString::fromStdString(series->name)
                                                     : QString::number(seriesId_),
                                              before, after));
        } catch (const std::exception& e) {
            form_->showGeneralError(QString::fromStdString(e.what()));
        }
    });
    connect(&ModelOptionsNotifier::instance(), &ModelOptionsNotifier::changed, this,
            [this](qint64 id) {
                if (id != seriesId_ || !session_.isOpen()) return;
                const ModelOptions stored = loadModelOptions(session_.database().connection(), id);
                if (!(stored.toJson() == options_->options().toJson()))
                    options_->setOptions(stored);
                refresh();
            });
    connect(&session_, &DatabaseSession::changed, this, &SeriesView::refresh);
    connect(&runner_, &AnalysisRunner::finished, this,
            [this](const QString& owner, const Json& result, bool) {
                if (owner != owner_) return;
                prediction_ = SeriesPrediction::fromJson(result);
                state_ = "ready";
                refresh();
            });
    connect(&runner_, &AnalysisRunner::finished, this,
            [this](const QString& owner, const Json& result, bool) {
                if (owner != trendOwner_) return;
                trend_ = MarginTrend::fromJson(result);
                trendState_ = "ready";
                showDampingTrend();
            });
    connect(&runner_, &AnalysisRunner::failed, this,
            [this](const QString& owner, const QString& message) {
                if (owner != trendOwner_) return;
                trendState_ = "not available: " + message;
                trend_.reset();
                showDampingTrend();
            });
    connect(&runner_, &AnalysisRunner::failed, this,
            [this](const QString& owner, const QString& message) {
                if (owner != owner_) return;
                state_ = "not available: " + message;
                prediction_.reset();
                refresh();
            });
}

// The damping trend's tab: the sentence why there is none, or the two trends side by side over
// a summary of the onsets and the runs left out.
void SeriesView::buildDampingTrendTab() {
    trendTab_ = new QWidget();
    trendTab_->setObjectName("DampingTrendTab");
    trendStack_ = new QStackedWidget();
    trendNote_ = new QLabel();
    trendNote_->setObjectName("DampingTrendNote");
    trendNote_->setWordWrap(true);
    trendNote_->setAlignment(Qt::AlignCenter);
    trendNote_->setMargin(24);
    trendStack_->addWidget(trendNote_);
    auto* page = new QWidget();
    auto* pv = new QVBoxLayout(page);
    pv->setContentsMargins(0, 0, 0, 0);
    auto* pair = new QSplitter(Qt::Horizontal);
    dampingTrend_ = new PlotView(PlotSpec{});
    frequencyTrend_ = new PlotView(PlotSpec{});
    pair->addWidget(dampingTrend_);
    pair->addWidget(frequencyTrend_);
    pv->addWidget(pair, 1);
    trendSummary_ = new QLabel();
    trendSummary_->setObjectName("DampingTrendSummary");
    trendSummary_->setWordWrap(true);
    trendSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    pv->addWidget(trendSummary_);
    trendStack_->addWidget(page);
    auto* v = new QVBoxLayout(trendTab_);
    v->setContentsMargins(0, 0, 0, 0);
    v->addWidget(trendStack_);
    plots_->addTab(trendTab_, tr("Damping trend"));
}

bool SeriesView::dampingTrendShown() const { return trendStack_->currentIndex() == 1; }

// On the GUI thread: whether there is a trend to show, and its request when its inputs changed.
void SeriesView::refreshDampingTrend() {
    auto& d = session_.database();
    const QString why = dampingTrendUnavailable(d.connection(), seriesId_);
    if (!why.isEmpty()) {
        runner_.cancel(trendOwner_);
        trend_.reset();
        trendKey_.clear();
        trendNote_->setText(why);
        trendStack_->setCurrentIndex(0);
        return;
    }
    trendStack_->setCurrentIndex(1);
    auto r = seriesMarginRequest(d, seriesId_);
    if (r.key.dump() != trendKey_) {
        trendKey_ = r.key.dump();
        trend_.reset();
        trendState_ = "computing…";
        runner_.start(trendOwner_, r.kind, r.key, std::move(r.job));  // a cache hit: at once
    }
    showDampingTrend();
}

void SeriesView::showDampingTrend() {
    if (!trend_) {
        PlotSpec pending;
        pending.title = tr("Damping trend");
        pending.emptyText = tr("Damping trend: %1").arg(trendState_);
        dampingTrend_->setSpec(pending);
        pending.title = tr("Frequency trend");
        frequencyTrend_->setSpec(pending);
        trendSummary_->setText({});
        return;
    }
    if (const QString why = unusableRecordsSummary(*trend_); !why.isEmpty()) {
        // No run's record could be identified: say why instead of plots of nothing found.
        trendNote_->setText(why);
        trendStack_->setCurrentIndex(0);
        return;
    }
    trendStack_->setCurrentIndex(1);
    QStringList badges;
    if (const auto s = db::SeriesRepository(session_.database().connection()).find(seriesId_))
        badges =
            provenanceBadges(storedSpecimen(session_.database(), s->specimenCode),
                             db::MaterialRepository(session_.database().connection()).library());
    dampingTrend_->setSpec(ui::dampingTrendPlot(*trend_, badges));
    frequencyTrend_->setSpec(ui::frequencyTrendPlot(*trend_, badges));
    trendSummary_->setText(marginSummary(*trend_));
}

SeriesView::~SeriesView() {
    if (runnerGuard_) runnerGuard_->cancel(trendOwner_);
    delete controls_.data();
}

QWidget* SeriesView::detachControls() {
    controls_->setParent(nullptr);
    controls_->setMinimumWidth(0);
    return controls_;
}

std::vector<PlotView*> SeriesView::plotViews() const {
    return {steadyDeflection_, steadyTwist_, vg_,     vf_,           boundary_,      lco_[0],
            lco_[1],           lco_[2],      lco_[3], dampingTrend_, frequencyTrend_};
}

void SeriesView::requestPrediction() {
    if (!session_.isOpen()) return;
    try {
        auto r = seriesPredictionRequest(session_.database(), seriesId_);
        predictionKey_ = r.key.dump();
        state_ = "computing…";
        prediction_.reset();
        runner_.start(owner_, r.kind, r.key, std::move(r.job));
    } catch (const std::exception& e) {
        state_ = QString("not available: %1").arg(e.what());
    }
}

void SeriesView::refresh() {
    if (!session_.isOpen()) return;
    try {
        const auto in = seriesAnalysisInputs(session_.database(), seriesId_);
        if (in.cacheKey().dump() != predictionKey_) requestPrediction();
    } catch (const std::exception& e) {
        state_ = QString("not available: %1").arg(e.what());
    }
    try {
        const auto p = seriesPlots(session_.database(), seriesId_,
                                   prediction_ ? &*prediction_ : nullptr, state_);
        steadyDeflection_->setSpec(p.steadyDeflection);
        steadyTwist_->setSpec(p.steadyTwist);
        vg_->setSpec(p.vg);
        vf_->setSpec(p.vf);
        boundary_->setSpec(p.flutterBoundary);
        for (int k = 0; k < 4; ++k) lco_[k]->setSpec(p.lco[k]);
    } catch (const std::exception& e) {
        form_->showGeneralError(QString::fromStdString(e.what()));
    }
    try {
        refreshDampingTrend();
    } catch (const std::exception& e) {
        trendNote_->setText(tr("No damping trend: %1").arg(QString::fromStdString(e.what())));
        trendStack_->setCurrentIndex(0);
    }
}

}  // namespace flutter::ui
