// The Live panel's scope and readouts.
#include "ui/live/LivePanel.h"

#ifdef FLUTTERLAB_HAVE_DAQ

#include "core/common/Units.h"
#include "core/signal/Reduction.h"
#include "daq/SigrokSource.h"
#include "ui/live/LivePanelState.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QVector>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

namespace flutter::ui {

namespace {
constexpr std::size_t kMaxScopePoints = 2000;  // per curve and repaint: about the scope's width

// A bridge output converted through a calibration line (output = intercept + slope x): the
// change from the wind-off zero (the line's no-load output when none was taken) over the
// slope, as the run's reduction converts its zeroed means (docs/calibration.md §8).
double physical(const calibration::ChannelCalibration& ch, double output,
                const std::optional<double>& zero) {
    return (output - zero.value_or(ch.line.intercept)) / ch.line.slope;
}
}  // namespace

void LivePanel::repaintScope() {
    if (!s_->recorder) return;
    QElapsedTimer clock;
    clock.start();
    const daq::ScopeWindow w = s_->recorder->window();
    dropped_ = w.missingFrames;
    if (const auto* sig = dynamic_cast<const daq::SigrokSource*>(&s_->recorder->source()))
        dropped_ = std::max<std::uint64_t>(dropped_, sig->droppedFrames());
    counter_->setText(QString("dropped samples: %1 (of %2)").arg(dropped_).arg(w.frames));
    counter_->setStyleSheet(dropped_ ? "color: #b00020; font-weight: bold;" : "");
    const std::size_t n = w.samples.empty() ? 0 : w.samples[0].size();
    const std::size_t stride = std::max<std::size_t>(1, n / kMaxScopePoints);
    QVector<double> t, b, q, d, th;
    const auto& B = n ? w.samples[s_->bendingIndex] : std::vector<double>{};
    const auto& T = n ? w.samples[s_->torsionIndex] : std::vector<double>{};
    const auto& cal = s_->calibration;
    for (std::size_t i = 0; i < n; i += stride) {
        t.push_back(double(w.firstFrame + i) / w.sampleRateHz);
        b.push_back(B[i]);
        q.push_back(T[i]);
        if (!cal) continue;
        d.push_back(1e3 * physical(cal->fit.bending, B[i], s_->zeroBending));  // [mm]
        th.push_back(units::radToDeg(physical(cal->fit.torsion, T[i], s_->zeroTorsion)));
    }
    bendingCurve_->setSamples(t, b);
    torsionCurve_->setSamples(t, q);
    deflectionCurve_->setSamples(t, d);
    twistCurve_->setSamples(t, th);
    physicalPlot_->setTitle(cal ? QString() : QString("no calibration in force"));
    outputPlot_->replot();
    physicalPlot_->replot();
    ++repaints_;
    lastRepaintMs_ = double(clock.nsecsElapsed()) / 1e6;
    totalRepaintMs_ += lastRepaintMs_;
}

namespace {
// At most kReadoutFrames frames for the readouts (the GUI thread reduces them once a second):
// block means of k samples at rate / k. A block mean attenuates a sine of frequency f by
// sin(pi f k / fs) / (k sin(pi f / fs)), e.g. 0.07 % at 40 Hz for 20 kHz (k = 10): the wing's
// frequencies read right; a signal near fs / (2k) does not (the stored record is never
// decimated).
constexpr std::size_t kReadoutFrames = 4096;
signal::TimeHistory forReadouts(signal::TimeHistory h) {
    const std::size_t n = h.frames(), k = (n + kReadoutFrames - 1) / kReadoutFrames;
    if (k <= 1) return h;
    for (auto& ch : h.channels) {
        std::vector<double> m(n / k);
        for (std::size_t i = 0; i < m.size(); ++i) {
            double sum = 0;
            for (std::size_t j = 0; j < k; ++j) sum += ch.samples[i * k + j];
            m[i] = sum / double(k);
        }
        ch.samples = std::move(m);
    }
    h.sampleRateHz /= double(k);
    return h;
}
}  // namespace

void LivePanel::updateReadouts() {
    if (!s_->recorder) return;
    const auto h = forReadouts(s_->recorder->recent(2.0));
    if (h.frames() < 16) return;
    signal::ReductionOptions o;
    o.amplitudeThreshold = s_->thresholdV;
    o.referenceChannel = "torsion";
    if (s_->zeroBending) o.windOffZeros = {{"bending", *s_->zeroBending}};
    if (s_->zeroTorsion) o.windOffZeros["torsion"] = *s_->zeroTorsion;
    QString text;
    try {
        const auto r = signal::reduceTimeHistory(h, o);
        for (const auto& ch : r.channels) {
            text += QString("%1: mean %2 %3, amplitude %4 %3, %5 Hz\n")
                        .arg(QString::fromStdString(ch.name))
                        .arg(ch.zeroedMean, 0, 'f', 4)  // the bridges read to 0.1 mV
                        .arg(QString::fromStdString(ch.unit))
                        .arg(ch.amplitude, 0, 'f', 4)
                        .arg(ch.peakFrequencyHz, 0, 'f', 2);
        }
        if (s_->calibration) {
            const auto& f = s_->calibration->fit;
            const auto& b = r.channels[s_->bendingIndex];
            const auto& t = r.channels[s_->torsionIndex];
            text +=
                QString("tip deflection %1 mm mean, %2 mm amplitude; twist %3 deg mean, %4 "
                        "deg amplitude")
                    .arg(1e3 * physical(f.bending, b.mean, s_->zeroBending), 0, 'f', 2)
                    .arg(1e3 * b.amplitude / std::abs(f.bending.line.slope), 0, 'f', 2)
                    .arg(units::radToDeg(physical(f.torsion, t.mean, s_->zeroTorsion)), 0, 'f', 2)
                    .arg(units::radToDeg(t.amplitude / std::abs(f.torsion.line.slope)), 0, 'f', 2);
        }
    } catch (const std::exception& e) {
        text = QString("readouts: ") + e.what();
    }
    readouts_->setText(text.trimmed());
}

}  // namespace flutter::ui

#endif
