#include "ui/views/TimeHistoryView.h"

#include "core/common/Error.h"
#include "db/Acquisition.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/TimeHistoryRepository.h"
#include "ui/plots/PlotView.h"

#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

namespace flutter::ui {

TimeHistoryPlotData storedTimeHistoryPlotData(db::Database& d, std::int64_t runId) {
    auto& c = d.connection();
    db::requireStoredRun(c, runId);
    const auto run = db::RunRepository(c).find(runId);
    const auto series = db::SeriesRepository(c).find(run->seriesId);
    TimeHistoryPlotData data;
    data.title = QString("Run %1").arg(run->sequence);
    if (series) data.title += QString(" (%1)").arg(QString::fromStdString(series->name));
    if (db::TimeHistoryRepository(c).channels(runId).empty()) return data;
    data.history = db::loadRunHistory(c, runId);
    data.history.simulated = data.history.simulated || run->simulated;
    data.reduction = reduceForDisplay(data.history, &data.reductionNote);
    return data;
}

namespace {

QString summary(const TimeHistoryPlotData& data) {
    if (data.history.channels.empty())
        return QString("%1 has no stored time history: nothing to plot.").arg(data.title);
    if (!data.reduction) return "Not reduced: " + data.reductionNote;
    const auto& r = *data.reduction;
    QStringList parts{
        QString("%1 s at %2 Hz")
            .arg(r.durationS, 0, 'f', 2)
            .arg(data.history.sampleRateHz, 0, 'g', 6),
        QString("f = %1 ± %2 Hz").arg(r.frequencyHz, 0, 'f', 3).arg(r.frequencySE, 0, 'g', 2),
        r.steady ? QStringLiteral("steady") : QStringLiteral("oscillating")};
    for (const auto& ch : r.channels)
        parts << QString("%1: mean %2, amplitude %3 %4")
                     .arg(QString::fromStdString(ch.name))
                     .arg(ch.mean, 0, 'g', 4)
                     .arg(ch.amplitude, 0, 'g', 4)
                     .arg(QString::fromStdString(ch.unit));
    return parts.join("; ");
}

}  // namespace

TimeHistoryView::TimeHistoryView(db::Database& d, std::int64_t runId, QWidget* parent)
    : QWidget(parent) {
    const TimeHistoryPlotData data = storedTimeHistoryPlotData(d, runId);
    title_ = data.title + ": time history";
    auto* layout = new QVBoxLayout(this);
    auto* split = new QSplitter(Qt::Vertical);
    for (const auto& spec : timeHistoryPlots(data)) {
        auto* view = new PlotView(spec);
        plots_.push_back(view);
        split->addWidget(view);
    }
    if (!plots_.empty()) layout->addWidget(split, 1);
    summary_ = new QLabel(summary(data));
    summary_->setObjectName("TimeHistorySummary");
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(summary_, plots_.empty() ? 1 : 0);
    if (plots_.empty()) delete split;
}

QString TimeHistoryView::summaryText() const { return summary_->text(); }

}  // namespace flutter::ui
