#include "ui/plots/TimeHistoryPlots.h"

#include "core/common/Units.h"

#include <cmath>
#include <exception>

namespace flutter::ui {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QString channelTitle(const std::string& name) {
    QString t = q(name);
    if (!t.isEmpty()) t[0] = t[0].toUpper();
    return t + " output";
}

// The reduction's marks over the record [t0, t1] of channel c.
void addReductionMarks(PlotSpec& spec, const signal::TimeHistory& h, const signal::RunReduction& r,
                       const signal::ChannelReduction& c) {
    if (h.frames() == 0 || !(h.sampleRateHz > 0)) return;
    const double t0 = h.startTimeS, t1 = h.timeOf(h.frames() - 1);
    const QString unit = q(c.unit);
    PredictionSeries mean, band, sine;
    mean.name = QString("record mean %1 %2").arg(c.mean, 0, 'g', 4).arg(unit);
    mean.style = LineStyle::Dashed;
    mean.color = QColor(0, 0, 0);
    mean.parts = {{{t0, c.mean}, {t1, c.mean}}};
    band.name = QString("mean ± amplitude %1 %2").arg(c.amplitude, 0, 'g', 4).arg(unit);
    band.style = LineStyle::Dotted;
    band.color = paletteColor(1);
    band.parts = {{{t0, c.mean + c.amplitude}, {t1, c.mean + c.amplitude}},
                  {{t0, c.mean - c.amplitude}, {t1, c.mean - c.amplitude}}};
    spec.predictions.push_back(mean);
    spec.predictions.push_back(band);
    if (!(r.frequencyHz > 0)) return;
    sine.name = QString("fitted sine, f = %1 Hz").arg(r.frequencyHz, 0, 'f', 3);
    sine.color = paletteColor(1);
    sine.style = LineStyle::Dashed;  // over the record it fits: the record shows between dashes
    sine.width = 1.0;
    const double omega = units::hzToRadPerS(r.frequencyHz);
    auto wave = [&](std::size_t i) {  // the phase is at sample 0
        return c.amplitude * std::sin(omega * static_cast<double>(i) / h.sampleRateHz + c.phaseRad);
    };
    // The sine's own offset, the least-squares one given R, f and phi: the mean of the record
    // less the wave. (The record mean differs from it by the part of a cycle left over.)
    const auto& y = h.channels[static_cast<std::size_t>(h.channelIndex(c.name))].samples;
    double offset = 0;
    for (std::size_t i = 0; i < h.frames(); ++i) offset += y[i] - wave(i);
    offset /= static_cast<double>(h.frames());
    std::vector<XY> pts;
    pts.reserve(h.frames());
    for (std::size_t i = 0; i < h.frames(); ++i) pts.push_back({h.timeOf(i), offset + wave(i)});
    sine.parts = {pts};
    spec.predictions.push_back(sine);
}

}  // namespace

std::optional<signal::RunReduction> reduceForDisplay(const signal::TimeHistory& h, QString* note) {
    signal::ReductionOptions o;
    o.amplitudeThreshold = 0.0;
    if (h.channelIndex("torsion") >= 0) o.referenceChannel = "torsion";
    try {
        return signal::reduceTimeHistory(h, o);
    } catch (const std::exception& e) {
        if (note) *note = QString::fromStdString(e.what());
        return std::nullopt;
    }
}

std::vector<PlotSpec> timeHistoryPlots(const TimeHistoryPlotData& d) {
    std::vector<PlotSpec> out;
    const auto& h = d.history;
    for (const auto& ch : h.channels) {
        PlotSpec spec;
        spec.title = (d.title.isEmpty() ? QString() : d.title + ": ") + q(ch.name);
        spec.x = {"Time", "s"};
        spec.y = {channelTitle(ch.name), q(ch.unit)};
        spec.badges = d.badges;
        if (h.simulated) spec.badges << "simulated record";
        PredictionSeries signal;
        signal.name = "recorded " + q(ch.name);
        signal.color = paletteColor(0);
        signal.width = 1.0;
        std::vector<XY> pts;
        pts.reserve(ch.samples.size());
        for (std::size_t i = 0; i < ch.samples.size(); ++i)
            pts.push_back({h.timeOf(i), ch.samples[i]});
        signal.parts = {pts};
        spec.predictions.push_back(signal);
        const signal::ChannelReduction* c = d.reduction ? d.reduction->channel(ch.name) : nullptr;
        if (c)
            addReductionMarks(spec, h, *d.reduction, *c);
        else
            spec.badges << "not reduced: " + (d.reductionNote.isEmpty()
                                                  ? QStringLiteral("no reduction")
                                                  : d.reductionNote);
        spec.emptyText = QString("Channel %1 has no samples.").arg(q(ch.name));
        out.push_back(spec);
    }
    return out;
}

}  // namespace flutter::ui
