#include "ui/views/OverlayView.h"

#include "core/common/Error.h"
#include "core/lab/LabVocabulary.h"
#include "db/SeriesRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/data/DatabaseSession.h"
#include "ui/plots/PlotView.h"
#include "ui/views/CorrelationPlots.h"
#include "ui/views/EntityPredictions.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPointer>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <set>

namespace flutter::ui {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

// "constant_root_angle" -> "constant root angle"
QString kindWords(lab::SeriesKind k) { return q(toString(k)).replace('_', ' '); }

// "A, B: flutter boundary" as long as it fits over the canvas of a tab (about 80 characters at
// the title's size in a 1280 px window); longer, "2 series: flutter boundary" (the legend names
// them).
PlotSpec shortTitled(PlotSpec spec, std::size_t n) {
    constexpr int kFits = 80;
    const int colon = spec.title.lastIndexOf(": ");
    if (spec.title.size() > kFits && colon > 0)
        spec.title = OverlayView::tr("%1 series: %2").arg(n).arg(spec.title.mid(colon + 2));
    return spec;
}

}  // namespace

QString overlayTitle(const QStringList& labels) {
    return OverlayView::tr("Overlay: %1").arg(labels.join(", "));
}

OverlayChooser::OverlayChooser(DatabaseSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    setObjectName("OverlayChooser");
    auto* v = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Check two or more test series, of one specimen or several (two "
                                "days of one series, or P-0290 and P+1520), and press Overlay: "
                                "their plots open in one tab, kind by kind, each series with its "
                                "own runs and its own prediction."));
    intro->setWordWrap(true);
    v->addWidget(intro);
    list_ = new QListWidget();
    list_->setObjectName("OverlaySeriesList");
    v->addWidget(list_, 1);
    auto* row = new QHBoxLayout();
    button_ = new QPushButton(tr("Overlay"));
    button_->setObjectName("OverlayButton");
    row->addWidget(button_);
    message_ = new QLabel();
    message_->setObjectName("OverlayMessage");
    message_->setWordWrap(true);
    row->addWidget(message_, 1);
    v->addLayout(row);
    connect(button_, &QPushButton::clicked, this, [this] { requestOverlay(); });
    connect(&session_, &DatabaseSession::changed, this, &OverlayChooser::reload);
    reload();
}

void OverlayChooser::reload() {
    const auto checked = checkedSeries();
    list_->clear();
    if (!session_.isOpen()) {
        message_->setText(tr("No database is open."));
        return;
    }
    // Airfoil-frame series have no specimen and no series predictions: not listed.
    for (const auto& s : db::SeriesRepository(session_.database().connection()).all()) {
        if (s.specimenCode.empty()) continue;
        QString text = QString("%1 — %2, %3").arg(q(s.name), q(s.specimenCode), kindWords(s.kind));
        if (!s.date.empty()) text += ", " + q(s.date);
        auto* item = new QListWidgetItem(text, list_);
        item->setData(Qt::UserRole, static_cast<qlonglong>(s.id));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        const bool on = std::find(checked.begin(), checked.end(), s.id) != checked.end();
        item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
}

void OverlayChooser::setChecked(const std::vector<qint64>& ids) {
    for (int i = 0; i < list_->count(); ++i) {
        QListWidgetItem* item = list_->item(i);
        const qint64 id = item->data(Qt::UserRole).toLongLong();
        const bool on = std::find(ids.begin(), ids.end(), id) != ids.end();
        item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
}

std::vector<qint64> OverlayChooser::checkedSeries() const {
    std::vector<qint64> ids;
    for (int i = 0; i < list_->count(); ++i)
        if (list_->item(i)->checkState() == Qt::Checked)
            ids.push_back(list_->item(i)->data(Qt::UserRole).toLongLong());
    return ids;
}

bool OverlayChooser::requestOverlay() {
    const auto ids = checkedSeries();
    if (ids.size() < 2) {
        QString chosen = tr("none");
        for (int i = 0; i < list_->count(); ++i)
            if (list_->item(i)->checkState() == Qt::Checked) chosen = list_->item(i)->text();
        message_->setText(tr("Series to overlay: %1 chosen (%2); an overlay needs two or more "
                             "test series checked.")
                              .arg(ids.size())
                              .arg(chosen));
        return false;
    }
    message_->clear();
    emit overlayRequested(QList<qint64>(ids.begin(), ids.end()));
    return true;
}

QString OverlayChooser::message() const { return message_->text(); }

OverlayView::OverlayView(DatabaseSession& session, AnalysisRunner& runner,
                         const std::vector<qint64>& seriesIds, QWidget* parent)
    : QWidget(parent), session_(session), runner_(runner), ids_(seriesIds) {
    const std::set<qint64> distinct(ids_.begin(), ids_.end());
    if (distinct.size() < 2 || distinct.size() != ids_.size())
        throw InputError("series to overlay", std::to_string(ids_.size()) + " given",
                         "need two or more different test series");
    setObjectName("OverlayView");
    static int views = 0;  // owners of the runner's jobs: one per view and series
    const int view = ++views;
    for (qint64 id : ids_) {
        Part p;
        p.id = id;
        p.label = tr("series %1").arg(id);
        p.owner = QString("overlay%1:series:%2").arg(view).arg(id);
        parts_.push_back(p);
    }
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    message_ = new QLabel();
    message_->setObjectName("OverlayViewMessage");
    message_->setWordWrap(true);
    message_->hide();
    v->addWidget(message_);
    plots_ = new QTabWidget();
    v->addWidget(plots_, 1);
    const QString titles[9] = {tr("Steady deflection"),
                               tr("Steady twist"),
                               tr("U-g"),
                               tr("U-f"),
                               tr("Flutter boundary"),
                               tr("LCO mean deflection"),
                               tr("LCO total tip angle"),
                               tr("LCO deflection amplitude"),
                               tr("LCO twist amplitude")};
    for (const QString& t : titles) {
        auto* pv = new PlotView(PlotSpec{});
        plots_->addTab(pv, t);
        views_.push_back(pv);
    }
    // A point clicked in one plot is ringed in every plot of the overlay.
    for (PlotView* pv : views_)
        connect(pv, &PlotView::runClicked, this, [this](qint64 run) {
            for (PlotView* w : views_) w->setHighlightedRuns({run});
        });
    connect(&session_, &DatabaseSession::changed, this, &OverlayView::refresh);
    connect(&runner_, &AnalysisRunner::finished, this,
            [this](const QString& owner, const Json& result, bool) {
                received(owner, &result, "ready");
            });
    connect(&runner_, &AnalysisRunner::failed, this,
            [this](const QString& owner, const QString& m) {
                received(owner, nullptr, "not available: " + m);
            });
    refresh();
}

OverlayView::~OverlayView() {
    // Nobody waits for these any more: free the worker (a finished one stays in the cache).
    for (const Part& p : parts_)
        if (runner_.isRunning(p.owner)) runner_.cancel(p.owner);
}

QStringList OverlayView::labels() const {
    QStringList out;
    for (const Part& p : parts_) out << p.label;
    return out;
}

bool OverlayView::hasPredictions() const {
    return std::all_of(parts_.begin(), parts_.end(),
                       [](const Part& p) { return p.prediction.has_value(); });
}

QString OverlayView::message() const { return message_->text(); }

void OverlayView::request(Part& p) {
    try {
        auto r = seriesPredictionRequest(session_.database(), p.id);
        p.key = r.key.dump();
        p.state = "computing…";
        p.prediction.reset();
        runner_.start(p.owner, r.kind, r.key, std::move(r.job));  // a cache hit: received() now
    } catch (const std::exception& e) {
        p.state = QString("not available: %1").arg(e.what());
    }
}

void OverlayView::received(const QString& owner, const Json* result, const QString& state) {
    for (Part& p : parts_) {
        if (p.owner != owner) continue;
        p.state = state;
        p.prediction.reset();
        try {
            if (result) p.prediction = SeriesPrediction::fromJson(*result);
        } catch (const std::exception& e) {
            p.state = QString("not available: %1").arg(e.what());
        }
        if (!refreshing_) refresh();  // inside refresh (a cache hit): it draws it next
        return;
    }
}

void OverlayView::refresh() {
    if (!session_.isOpen() || refreshing_) return;
    refreshing_ = true;
    auto& d = session_.database();
    std::vector<std::pair<QString, SeriesPlots>> series;
    QStringList problems;
    for (Part& p : parts_) {
        try {
            const auto s = db::SeriesRepository(d.connection()).find(p.id);
            if (!s) throw InputError("test series", std::to_string(p.id), "is not in the database");
            p.label = q(s->name);
            try {
                if (seriesAnalysisInputs(d, p.id).cacheKey().dump() != p.key) request(p);
            } catch (const std::exception& e) {
                p.state = QString("not available: %1").arg(e.what());
            }
            series.emplace_back(
                p.label, seriesPlots(d, p.id, p.prediction ? &*p.prediction : nullptr, p.state));
        } catch (const std::exception& e) {
            problems << QString("%1: %2").arg(p.label, e.what());
        }
    }
    try {
        const SeriesPlots o = series.empty() ? SeriesPlots{} : overlaySeriesPlots(series);
        const PlotSpec* specs[9] = {
            &o.steadyDeflection, &o.steadyTwist, &o.vg,     &o.vf,    &o.flutterBoundary,
            &o.lco[0],           &o.lco[1],      &o.lco[2], &o.lco[3]};
        for (int k = 0; k < 9; ++k) views_[k]->setSpec(shortTitled(*specs[k], series.size()));
    } catch (const std::exception& e) {
        problems << QString::fromStdString(e.what());
    }
    message_->setText(problems.join("\n"));
    message_->setVisible(!problems.isEmpty());
    refreshing_ = false;
}

}  // namespace flutter::ui
