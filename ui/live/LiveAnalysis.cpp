// The Live panel's damping estimate and flutter margin (LiveModalEstimate.h, LiveMargin.h).
#include "ui/live/LivePanel.h"

#ifdef FLUTTERLAB_HAVE_DAQ

#include "core/common/Units.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/analysis/ModelOptions.h"
#include "ui/data/DatabaseSession.h"
#include "ui/live/LivePanelState.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QtConcurrent/QtConcurrentRun>

namespace flutter::ui {

void LivePanel::buildRunControls(QFormLayout* form) {
    series_ = new QLineEdit;
    series_->setObjectName("liveSeries");
    series_->setPlaceholderText("default: [SIMULATED ]CODE acquisition");
    velocity_ = new QDoubleSpinBox;
    velocity_->setObjectName("liveVelocity");
    velocity_->setRange(0, 200);
    velocity_->setSuffix(" m/s");
    rootAngle_ = new QDoubleSpinBox;
    rootAngle_->setObjectName("liveRootAngle");
    rootAngle_->setRange(-90, 90);
    rootAngle_->setSuffix(" deg");
    rootAngle_->setToolTip("The run's root angle (the simulated rig's too); a stored series' "
                           "runs set it when the series is named.");
    duration_ = new QDoubleSpinBox;  // the simulated rig synthesises its record up front
    duration_->setObjectName("liveRigLength");
    duration_->setRange(1, 3600);
    duration_->setValue(60);
    duration_->setSuffix(" s");
    gust_ = new QCheckBox("gust");
    gust_->setObjectName("liveGust");
    gust_->setToolTip("The simulated rig shaken by a band-limited random gust (the demo "
                      "turbulence series' band), so that a run below flutter carries a response "
                      "to identify.");
    gustRms_ = new QDoubleSpinBox;
    gustRms_->setObjectName("liveGustRms");
    gustRms_->setDecimals(3);
    gustRms_->setRange(0.001, 5);
    gustRms_->setSingleStep(0.05);
    gustRms_->setValue(units::radToDeg(db::demoTurbulenceSeries().turbulence->rmsAngleRad));
    gustRms_->setSuffix(" deg RMS");
    tap_ = new QCheckBox("tip tap");
    tap_->setObjectName("liveTap");
    tap_->setToolTip("An impulse at the tip, 10% chord, into the simulated rig's record: after "
                     "it the record is a free decay of the wing's modes.");
    tapImpulse_ = new QDoubleSpinBox;
    tapImpulse_->setObjectName("liveTapImpulse");
    tapImpulse_->setDecimals(4);
    tapImpulse_->setRange(0.0001, 1);
    tapImpulse_->setSingleStep(0.001);
    tapImpulse_->setValue(0.002);
    tapImpulse_->setSuffix(" N s");
    tapTime_ = new QDoubleSpinBox;
    tapTime_->setObjectName("liveTapTime");
    tapTime_->setDecimals(2);
    tapTime_->setRange(0, 3600);
    tapTime_->setValue(0.1);
    tapTime_->setPrefix("at ");
    tapTime_->setSuffix(" s");
    auto* gustRow = new QHBoxLayout;
    gustRow->addWidget(gust_);
    gustRow->addWidget(gustRms_);
    auto* tapRow = new QHBoxLayout;
    tapRow->addWidget(tap_);
    tapRow->addWidget(tapImpulse_);
    tapRow->addWidget(tapTime_);
    form->addRow("Series", series_);
    form->addRow("Tunnel speed", velocity_);
    form->addRow("Root angle", rootAngle_);
    form->addRow("Rig length", duration_);
    form->addRow("Rig input", gustRow);
    form->addRow("", tapRow);
    for (QCheckBox* b : {gust_, tap_})
        connect(b, &QCheckBox::toggled, this, [this] { updateButtons(); });
    connect(series_, &QLineEdit::editingFinished, this, &LivePanel::rootAngleFromSeries);
    connect(velocity_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this] { updateMargin(); });
}

// A constant-root-angle series holds one angle: a stored series' first run gives it.
void LivePanel::rootAngleFromSeries() {
    if (!session_ || !session_->isOpen()) return;
    auto& c = session_->database().connection();
    const auto series = db::SeriesRepository(c).find(series_->text().trimmed().toStdString());
    if (!series) return;
    const auto runs = db::RunRepository(c).forSeries(series->id);
    if (!runs.empty()) rootAngle_->setValue(units::radToDeg(runs.front().rootAngle));
}

void LivePanel::setRunConditions(const QString& series, double velocity, double rigLengthS,
                                 bool gust) {
    series_->setText(series);
    rootAngleFromSeries();
    velocity_->setValue(velocity);
    duration_->setValue(rigLengthS);
    gust_->setChecked(gust);
}

void LivePanel::setGustRms(double degrees) { gustRms_->setValue(degrees); }

void LivePanel::setTap(double impulseNs, double timeS) {
    tap_->setChecked(impulseNs > 0);
    if (impulseNs > 0) tapImpulse_->setValue(impulseNs);
    tapTime_->setValue(timeS);
}

void LivePanel::setRootAngle(double degrees) { rootAngle_->setValue(degrees); }
double LivePanel::rootAngleDegrees() const { return rootAngle_->value(); }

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
    try {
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
        if (!st.specimen)
            st.noModel = "specimen '" + code + "' is not stored: no model for the bands";
        if (!(st.velocity > 0))
            st.noModel =
                "tunnel speed 0 m/s: the bands need the model's modes at a speed above zero";
        if (!st.noModel.empty()) st.specimen.reset();
        st.materials = db::MaterialRepository(c).library();
        st.config = loadPredictionOptions(c, s_->run.seriesId).config();
        s_->estimator = std::make_unique<LiveModalEstimator>(std::move(st));
        updateDamping();
    } catch (const std::exception& e) {  // the recording goes on without an estimate
        damping_->setText(QString("Damping estimate:\nnot identified: ") + e.what());
    }
}

void LivePanel::updateDamping() {
    if (!s_->estimator) return;  // before the first Record, or the reason it has none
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
        MarginReading r;
        try {
            r = marginReading(*s_->onset, velocity_->value());
        } catch (const std::exception& e) {
            r.text = QString("Flutter margin: ") + e.what();
        }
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
