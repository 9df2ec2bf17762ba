// The Live panel's damping estimate and flutter margin (LiveModalEstimate.h, LiveMargin.h).
#include "ui/live/LivePanel.h"

#ifdef FLUTTERLAB_HAVE_DAQ

#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/analysis/ModelOptions.h"
#include "ui/data/DatabaseSession.h"
#include "ui/live/LivePanelState.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QtConcurrent/QtConcurrentRun>

namespace flutter::ui {

void LivePanel::setRunConditions(const QString& series, double velocity, double rigLengthS,
                                 bool gust) {
    series_->setText(series);
    velocity_->setValue(velocity);
    duration_->setValue(rigLengthS);
    gust_->setChecked(gust);
}

QString LivePanel::dampingText() const { return damping_->text(); }
QString LivePanel::marginText() const { return margin_->text(); }
const LiveModalEstimator* LivePanel::estimator() const { return s_->estimator.get(); }
bool LivePanel::seriesOnsetPending() const { return s_->onsetJob != nullptr; }
const SeriesOnset* LivePanel::seriesOnset() const { return s_->onset ? &*s_->onset : nullptr; }

// The estimator of the run just begun (s_->run): the bands from the model of the series'
// stored options at the run's speed and the series' root angle, as the series analysis sets
// them (analyzeSeriesMargin: the root angle of the series' first run).
void LivePanel::startEstimate() {
    s_->estimator.reset();
    auto& c = session_->database().connection();
    LiveModalSetup st;
    st.sampleRateHz = s_->rateHz;
    st.bendingIndex = s_->bendingIndex;
    st.torsionIndex = s_->torsionIndex;
    st.velocity = s_->run.velocity;
    const auto runs = db::RunRepository(c).forSeries(s_->run.seriesId);
    st.rootAngleRad = runs.empty() ? s_->run.rootAngle : runs.front().rootAngle;
    const std::string code = specimen_->currentText().toStdString();
    st.specimen = db::SpecimenRepository(c).find(code);
    if (!st.specimen) st.noModel = "specimen '" + code + "' is not stored: no model for the bands";
    if (!(st.velocity > 0))
        st.noModel = "tunnel speed 0 m/s: the bands need the model's modes at a speed above zero";
    if (!st.noModel.empty()) st.specimen.reset();
    st.materials = db::MaterialRepository(c).library();
    st.config = loadModelOptions(c, s_->run.seriesId).config();
    s_->estimator = std::make_unique<LiveModalEstimator>(std::move(st));
    updateDamping();
}

void LivePanel::updateDamping() {
    if (!s_->estimator) {
        damping_->setText("Damping estimate: starts with Record");
        return;
    }
    damping_->setText(ui::dampingText(s_->estimator->snapshot()));
}

// Analyses the series on a worker thread with its own read-only connection (the GUI thread's
// writes the run meanwhile); a request while one runs is made again when it finishes.
void LivePanel::startSeriesOnset(std::int64_t seriesId) {
    if (s_->onsetSeries != seriesId) s_->onset.reset();
    s_->onsetSeries = seriesId;
    if (s_->onsetJob) {
        s_->onsetAgain = true;
        return;
    }
    s_->onsetAgain = false;
    const std::string path = session_ ? session_->path().toStdString() : std::string();
    s_->onsetJob = new QFutureWatcher<SeriesOnset>(this);
    connect(s_->onsetJob, &QFutureWatcher<SeriesOnset>::finished, this,
            &LivePanel::seriesOnsetDone);
    s_->onsetJob->setFuture(
        QtConcurrent::run([path, seriesId] { return analyzeSeriesOnset(path, seriesId); }));
    updateMargin();
}

void LivePanel::seriesOnsetDone() {
    auto* job = s_->onsetJob;
    s_->onsetJob = nullptr;
    const SeriesOnset result = job->result();
    job->deleteLater();
    if (result.seriesId == s_->onsetSeries) s_->onset = result;
    if (s_->onsetAgain) startSeriesOnset(s_->onsetSeries);
    updateMargin();
}

void LivePanel::updateMargin() {
    marginBand_.reset();
    QString style;
    if (s_->onset) {
        const MarginReading r = marginReading(*s_->onset, velocity_->value());
        marginBand_ = r.band;
        QString text = r.text;
        if (s_->onsetJob) text += "\n(analysing the series again)";
        margin_->setText(text);
        if (r.band == MarginBand::Caution)
            style = "background: #ffbf00; color: black; font-weight: bold;";  // amber
        else if (r.band == MarginBand::Warning)
            style = "background: #b00020; color: white; font-weight: bold;";  // red
    } else {
        margin_->setText(s_->onsetJob ? "Flutter margin: analysing the series' runs"
                                      : "Flutter margin: the series is analysed at Record");
    }
    margin_->setStyleSheet(style);
}

}  // namespace flutter::ui

#endif
