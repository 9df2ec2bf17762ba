// The Live panel's acquisition: Start, Zero, Record, Stop and the repaint timer.
#include "ui/live/LivePanel.h"

#ifdef FLUTTERLAB_HAVE_DAQ

#include "core/aeroelastic/AeroelasticModel.h"
#include "core/calibration/AeroelasticResponse.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/lab/LabVocabulary.h"
#include "core/signal/Reduction.h"
#include "daq/SigrokSource.h"
#include "daq/SourceFactory.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/MaterialRepository.h"
#include "db/SimulatedCampaign.h"
#include "db/SpecimenRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/live/LivePanelState.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QPushButton>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include <exception>
#include <numeric>
#include <optional>

namespace flutter::ui {

namespace {
constexpr double kFlushSeconds = 0.5;  // a chunk is written every 0.5 s of data

double meanOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

int indexOf(const std::vector<signal::ChannelInfo>& ch, const std::string& name) {
    for (std::size_t i = 0; i < ch.size(); ++i)
        if (ch[i].name == name) return static_cast<int>(i);
    return -1;
}

// What Start hands the worker thread: the request, and the rig's response to an input (a gust,
// a tap) to build into it there — marched as the demo turbulence series is
// (db::demoTurbulenceSeries(): its model, settling time, step rate and gust band), read from the
// database on the GUI thread (db::seriesResponseInputs).
struct SourceJob {
    daq::SourceRequest request;
    std::optional<db::SeriesResponseInputs> input;
};

// The simulated rig's source, made on a worker thread: it synthesises its whole run when it is
// made (a second or more with the gust), which must not freeze the window. The GUI thread
// processes its events meanwhile (Start and the run's settings off, LivePanel::updateButtons);
// null when the panel went away while it waited. Throws what making the source throws.
std::unique_ptr<signal::SampleSource> makeSourceOffThread(LivePanel* panel, SourceJob job) {
    struct Outcome {
        std::unique_ptr<signal::SampleSource> source;
        std::exception_ptr error;
    };
    auto out = std::make_shared<Outcome>();
    QFutureWatcher<void> watcher;
    QEventLoop loop;
    QObject::connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run([out, job = std::move(job)]() mutable {
        try {
            if (job.input) job.request.rig->response = job.input->build();
            out->source = daq::makeSource(job.request);
        } catch (...) {
            out->error = std::current_exception();
        }
    }));
    const QPointer<LivePanel> alive(panel);
    if (!watcher.isFinished()) loop.exec();
    watcher.waitForFinished();  // the loop also ends when the application quits
    if (!alive) return nullptr;
    if (out->error) std::rethrow_exception(out->error);
    return std::move(out->source);
}
}  // namespace

// The request of the source chosen, read on the GUI thread (settings and the database).
void LivePanel::start() {
    if (running() || s_->starting) return;
    try {
        SourceJob job;
        daq::SourceRequest& req = job.request;
        req.spec = daq::parseSourceSpec(source_->currentText().trimmed().toStdString());
        if (req.spec.kind == daq::SourceKind::Sigrok && !map_->text().trimmed().isEmpty())
            req.map = daq::parseChannelMap(map_->text().trimmed().toStdString());
        req.sampleRateHz = rate_->value();
        s_->thresholdV = 0.004;
        s_->calibration.reset();
        const std::string code = specimen_->currentText().toStdString();
        if (session_ && session_->isOpen() && !code.empty()) {
            auto& c = session_->database().connection();
            s_->calibration = db::calibrationInForce(c, code);
            if (req.spec.kind == daq::SourceKind::Simulated) {
                auto rig = db::rigSourceSetup(c, code);
                const bool gust = gust_->isChecked(), tap = tap_->isChecked();
                if (tap && !(tapTime_->value() < duration_->value()))
                    throw InputError("tap time [s]", InputError::str(tapTime_->value()),
                                     "must lie before the end of the rig's record (rig length " +
                                         InputError::str(duration_->value()) + " s)");
                if (gust || tap) {
                    db::SeriesRigOptions d = db::demoTurbulenceSeries();
                    if (gust)
                        d.turbulence->rmsAngleRad = units::degToRad(gustRms_->value());
                    else
                        d.turbulence.reset();
                    d.tapImpulseNs = tap ? tapImpulse_->value() : 0.0;
                    d.tapTimeS = tapTime_->value();
                    job.input = db::seriesResponseInputs(c, code, d);
                }
                s_->thresholdV =
                    gust ? db::demoTurbulenceSeries().amplitudeThresholdV : rig.amplitudeThresholdV;
                calibration::RunRigOptions ro;
                ro.velocity = velocity_->value();
                ro.rootAngle = units::degToRad(rootAngle_->value());
                ro.durationS = duration_->value();
                ro.startedAt = lab::nowIso();
                req.rig = daq::RigInputs{rig.response, rig.instrument, ro};
            }
        }
        if (req.spec.kind != daq::SourceKind::Simulated) {  // opened at once, as always
            acquireFrom(daq::makeSource(req));
        } else {
            s_->starting = true;
            updateButtons();
            setStatus(QString("synthesising the simulated rig's run (%1 s)…")
                          .arg(duration_->value(), 0, 'g', 4));
            const QPointer<LivePanel> alive(this);
            std::unique_ptr<signal::SampleSource> src;
            try {
                src = makeSourceOffThread(this, std::move(job));
            } catch (...) {
                if (alive) s_->starting = false;
                throw;
            }
            if (!alive) return;  // the panel was closed while the rig synthesised
            s_->starting = false;
            acquireFrom(std::move(src));
        }
    } catch (const std::exception& e) {
        s_->recorder.reset();
        setStatus(QString("cannot start: ") + e.what(), true);
    }
    updateButtons();
}

// Start's second half, on the GUI thread: the channels, the acquisition thread, the timer.
void LivePanel::acquireFrom(std::unique_ptr<signal::SampleSource> src) {
    s_->channels = src->channels();
    s_->bendingIndex = indexOf(s_->channels, "bending");
    s_->torsionIndex = indexOf(s_->channels, "torsion");
    if (s_->bendingIndex < 0 || s_->torsionIndex < 0)
        throw InputError("channel map", map_->text().toStdString(),
                         "must name bending and torsion");
    s_->rateHz = src->sampleRateHz();
    s_->simulated = src->simulated();
    daq::RecordOptions o;
    o.keepHistory = false;  // the panel keeps the recorded part itself
    o.onChunk = [state = s_.get()](const signal::SampleChunk& k) {
        if (!state->recording) return;
        std::lock_guard<std::mutex> l(state->pendingMutex);
        state->pending.push_back(k);
    };
    s_->recorder = std::make_unique<daq::LiveRecorder>(std::move(src), o, kScopeSeconds);
    s_->recorder->start();
    s_->zeroBending.reset();
    s_->zeroTorsion.reset();
    s_->sinceReadout.start();
    saveBench();
    timer_->start();
    setStatus(QString::fromStdString("acquiring: " + s_->recorder->source().description()));
}

void LivePanel::zero() {
    if (!running()) return;
    const auto h = s_->recorder->recent(1.0);
    if (h.frames() == 0) return setStatus("zero: no samples yet", true);
    s_->zeroBending = meanOf(h.channels[s_->bendingIndex].samples);
    s_->zeroTorsion = meanOf(h.channels[s_->torsionIndex].samples);
    setStatus(QString("wind-off zero: bending %1 V, torsion %2 V (mean of %3 samples)")
                  .arg(*s_->zeroBending, 0, 'g', 6)
                  .arg(*s_->zeroTorsion, 0, 'g', 6)
                  .arg(h.frames()));
    updateButtons();
}

void LivePanel::record() {
    if (!running() || recording() || !session_ || !session_->isOpen()) return;
    try {
        auto& c = session_->database().connection();
        db::RecordedRunSpec spec;
        spec.specimen = specimen_->currentText().toStdString();
        spec.series = series_->text().trimmed().toStdString();
        spec.velocity = velocity_->value();
        spec.rootAngleRad = units::degToRad(rootAngle_->value());
        spec.simulated = s_->simulated;
        const std::string unit = s_->channels[s_->bendingIndex].unit;
        spec.outputUnit =
            unit == "mV/V" ? lab::OutputUnit::MilliVoltPerVolt : lab::OutputUnit::Volt;
        s_->run = db::beginRecordedRun(c, spec);
        s_->run.zeroBendingBefore = s_->zeroBending;
        s_->run.zeroTorsionBefore = s_->zeroTorsion;
        const auto flush = static_cast<std::size_t>(std::max(1.0, kFlushSeconds * s_->rateHz));
        s_->writer =
            std::make_unique<db::RecordingWriter>(c, s_->run.id, s_->channels, s_->rateHz, flush);
        s_->recorded = {};
        s_->recorded.sampleRateHz = s_->rateHz;
        s_->recorded.simulated = s_->simulated;
        for (const auto& ch : s_->channels) s_->recorded.channels.push_back({ch.name, ch.unit, {}});
        s_->recording = true;
        startEstimate();
        startSeriesOnset(s_->run.seriesId);
        session_->notifyChanged();  // the run appears, running
        setStatus(QString("recording run %1").arg(s_->run.id));
    } catch (const std::exception& e) {
        setStatus(QString("cannot record: ") + e.what(), true);
    }
    updateButtons();
}

void LivePanel::drainRecorded() {
    std::vector<signal::SampleChunk> chunks;
    {
        std::lock_guard<std::mutex> l(s_->pendingMutex);
        chunks.swap(s_->pending);
    }
    for (const auto& k : chunks) {
        if (s_->estimator) s_->estimator->append(k);  // queued for its worker thread
        s_->writer->append(k);  // a chunk per channel every 0.5 s of data, one transaction each
        for (std::size_t i = 0; i < k.channels.size(); ++i) {
            auto& v = s_->recorded.channels[i].samples;
            v.insert(v.end(), k.channels[i].begin(), k.channels[i].end());
        }
    }
}

void LivePanel::stop() {
    if (!s_->recorder) return;
    timer_->stop();
    s_->recorder->stop();
    std::string failure;
    try {
        s_->recorder->result();  // a Stop ends the stream: not an interruption of the run
    } catch (const std::exception& e) {
        failure = e.what();
    }
    repaintScope();
    if (recording())
        finishRecording(failure);
    else if (!failure.empty())
        setStatus(QString("the source stopped: ") + QString::fromStdString(failure), true);
    s_->recorder.reset();
    updateButtons();
}

void LivePanel::finishRecording(const std::string& failure) {
    s_->recording = false;
    try {
        drainRecorded();
        s_->writer->flush();
        auto& c = session_->database().connection();
        s_->run.notes = "recorded in the Live panel from " + s_->recorder->source().description() +
                        ": " + std::to_string(s_->writer->frames()) + " frames";
        const auto f = db::finishRecordedRun(c, s_->run, s_->recorded, s_->thresholdV, failure);
        lastRunId_ = f.reduced.run.id;
        QString text = QString("run %1 stored: %2 frames, %3")
                           .arg(lastRunId_)
                           .arg(s_->writer->frames())
                           .arg(QString::fromStdString(lab::toString(f.reduced.run.status)));
        if (f.isReduced)
            text += QString(", reduced: twist %1 deg mean")
                        .arg(units::radToDeg(*f.reduced.run.tipTwistMean), 0, 'g', 4);
        else if (!f.notReduced.empty())
            text += ", not converted: " + QString::fromStdString(f.notReduced);
        setStatus(text, !failure.empty());
        session_->notifyChanged();  // the tree and the series plots show the run at once
        updateDamping();
        startSeriesOnset(s_->run.seriesId);  // the series with this run
        emit runStored(lastRunId_);
    } catch (const std::exception& e) {
        setStatus(QString("storing the run failed: ") + e.what(), true);
    }
    s_->writer.reset();
}

void LivePanel::tick() {
    if (!s_->recorder) return;
    if (recording()) {
        try {
            drainRecorded();
        } catch (const std::exception& e) {
            setStatus(QString("writing the record failed: ") + e.what(), true);
        }
    }
    repaintScope();
    if (s_->sinceReadout.elapsed() >= 1000) {
        s_->sinceReadout.restart();
        updateReadouts();
        updateDamping();
    }
    if (s_->recorder->finished()) stop();  // the source ended (rig length, device error)
}

}  // namespace flutter::ui

#endif
