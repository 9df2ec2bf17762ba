#pragma once
// The Live panel (docs/acquisition.md, "Live panel"): records a run from an instrument
// (libsigrok), the demo device or the simulated rig while showing it.
//
// Source and channel map (remembered per bench in QSettings), Zero (the wind-off mean of the
// last second), Start (acquire and show, nothing stored), Record (from now on the run is stored
// `running` and its samples written in chunks), Stop (the run completed, reduced and converted
// through the calibration in force; the window's tree and plots refresh). A scrolling scope of
// both channels in output units and, through the calibration in force, tip deflection [mm] and
// twist [deg]; readouts of mean, amplitude and frequency about once a second from the
// reduction (core/signal/Reduction.h) of the last two seconds; a dropped-sample counter.
//
// Start makes the simulated rig on a worker thread (it synthesises its whole run when it
// is made, a second or more with the gust); the GUI thread keeps processing its events
// meanwhile, the status saying so and the buttons and the run's settings off.
// Acquisition runs on its own thread (daq::LiveRecorder, bounded ring buffer); the GUI thread
// repaints at most 30 times a second from a QTimer, copies the scope window under a lock the
// acquisition holds only to append, and writes the recorded chunks to the database itself
// (its connection), so the acquisition never waits for the GUI or the disk.
//
// While a run is recorded, its damping estimate updates as the data arrive (LiveModalEstimate.h,
// on a worker thread) and the series' extrapolated onset with the margin of the tunnel speed to
// it is shown in bands (LiveMargin.h; the series analysed in the background when recording
// starts and after each completed run). The simulated rig can carry the demo turbulence
// series' gust (its runs below flutter then carry a response to identify).
#include "ui/live/MarginBand.h"

#include <QWidget>

#include <cstdint>
#include <memory>
#include <optional>

// Only with acquisition built in (flutter_daq linked): moc sees the same definition.
#ifdef FLUTTERLAB_HAVE_DAQ

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QTimer;
class QwtPlot;
class QwtPlotCurve;

namespace flutter::signal {
class SampleSource;
}

namespace flutter::ui {

class DatabaseSession;
class LiveModalEstimator;
struct SeriesOnset;

class LivePanel : public QWidget {
    Q_OBJECT
public:
    explicit LivePanel(DatabaseSession* session, QWidget* parent = nullptr);
    ~LivePanel() override;

    // The bench whose remembered source, map and rate fill the controls (default: this host).
    void setBench(const QString& bench);
    QString bench() const;
    void setSource(const QString& source, const QString& map, double sampleRateHz);
    void setSpecimen(const QString& code);
    void refreshSpecimens();  // from the open database
    // The run's series ("" = the default; a stored series with runs sets the root angle to
    // theirs), tunnel speed [m/s], the simulated rig's record length [s] and whether the rig
    // carries the demo turbulence series' gust.
    void setRunConditions(const QString& series, double velocity, double rigLengthS, bool gust);
    // The simulated rig's gust intensity [deg RMS] (with the gust on; default the demo
    // turbulence series') and a tap at the tip, impulse [N·s] at timeS into the rig's record
    // (a free decay; impulse 0: none), as the CLI's simulate series --gust-rms-deg / --tap-ns.
    void setGustRms(double degrees);
    void setTap(double impulseNs, double timeS);
    void setRootAngle(double degrees);
    double rootAngleDegrees() const;

    bool running() const;
    bool recording() const;
    std::int64_t lastRunId() const { return lastRunId_; }
    std::uint64_t droppedFrames() const { return dropped_; }
    int repaints() const { return repaints_; }
    double lastRepaintMs() const { return lastRepaintMs_; }
    double meanRepaintMs() const { return repaints_ ? totalRepaintMs_ / repaints_ : 0.0; }
    QString readoutText() const;
    QString statusText() const;
    bool zeroed() const;
    QString dampingText() const;
    QString marginText() const;
    std::optional<MarginBand> currentMarginBand() const { return marginBand_; }
    const LiveModalEstimator* estimator() const;  // of the run recorded last, or null
    bool seriesOnsetPending() const;              // the series' analysis is running
    const SeriesOnset* seriesOnset() const;       // its last result, or null

    static constexpr int kRepaintIntervalMs = 34;  // <= 30 Hz
    static constexpr double kScopeSeconds = 5.0;

public slots:
    void start();
    void zero();
    void record();
    void stop();

signals:
    void runStored(qint64 runId);

private:
    void buildControls();
    void buildRunControls(QFormLayout* form);
    void rootAngleFromSeries();
    void buildScope();
    void acquireFrom(std::unique_ptr<signal::SampleSource> source);
    void tick();
    void drainRecorded();
    void repaintScope();
    void updateReadouts();
    void finishRecording(const std::string& failure);
    void setStatus(const QString& text, bool error = false);
    void saveBench() const;
    void updateButtons();
    void startEstimate();
    void updateDamping();
    void startSeriesOnset(std::int64_t seriesId);
    void seriesOnsetDone();
    void updateMargin();

    struct State;
    std::unique_ptr<State> s_;
    DatabaseSession* session_;
    QLineEdit *bench_ = nullptr, *map_ = nullptr, *series_ = nullptr;
    QComboBox *source_ = nullptr, *specimen_ = nullptr;
    QDoubleSpinBox *rate_ = nullptr, *velocity_ = nullptr, *rootAngle_ = nullptr,
                   *duration_ = nullptr;
    QPushButton *zeroButton_ = nullptr, *startButton_ = nullptr, *recordButton_ = nullptr,
                *stopButton_ = nullptr;
    QCheckBox *gust_ = nullptr, *tap_ = nullptr;
    QDoubleSpinBox *gustRms_ = nullptr, *tapImpulse_ = nullptr, *tapTime_ = nullptr;
    QLabel *readouts_ = nullptr, *status_ = nullptr, *counter_ = nullptr, *damping_ = nullptr,
           *margin_ = nullptr;
    std::optional<MarginBand> marginBand_;
    QwtPlot *outputPlot_ = nullptr, *physicalPlot_ = nullptr;
    QwtPlotCurve *bendingCurve_ = nullptr, *torsionCurve_ = nullptr, *deflectionCurve_ = nullptr,
                 *twistCurve_ = nullptr;
    QTimer* timer_ = nullptr;
    std::int64_t lastRunId_ = 0;
    std::uint64_t dropped_ = 0;
    int repaints_ = 0;
    double lastRepaintMs_ = 0, totalRepaintMs_ = 0;
};

}  // namespace flutter::ui

#endif  // FLUTTERLAB_HAVE_DAQ
