// The time-history plots of a record made of known sines: the marks of the reduction (record
// mean, mean ± amplitude, fitted sine and its frequency) are the generating parameters.
#include "ui/plots/TimeHistoryPlots.h"
#include "core/common/Units.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

constexpr double kRate = 1000.0, kF = 12.5;  // Hz; 2 s hold exactly 25 cycles
struct Sine {
    double mean, amplitude, phase;
};
const Sine kBending{0.5, 0.2, 0.3}, kTorsion{-0.1, 0.05, 1.1};  // mV/V, rad

signal::TimeHistory record(int frames = 2000) {
    signal::TimeHistory h;
    h.sampleRateHz = kRate;
    h.channels = {{"bending", "mV/V", {}}, {"torsion", "mV/V", {}}};
    for (int i = 0; i < frames; ++i) {
        const double t = i / kRate, w = units::hzToRadPerS(kF);
        h.channels[0].samples.push_back(kBending.mean +
                                        kBending.amplitude * std::sin(w * t + kBending.phase));
        h.channels[1].samples.push_back(kTorsion.mean +
                                        kTorsion.amplitude * std::sin(w * t + kTorsion.phase));
    }
    return h;
}

const PredictionSeries* startingWith(const PlotSpec& s, const QString& start) {
    for (const auto& p : s.predictions)
        if (p.name.startsWith(start)) return &p;
    return nullptr;
}

}  // namespace

TEST(TimeHistoryPlots, MarksAreTheMeanAmplitudeAndFrequencyOfTheRecord) {
    TimeHistoryPlotData d;
    d.title = "Run 3 (P-0290 root 2 deg)";
    d.history = record();
    d.reduction = reduceForDisplay(d.history);
    ASSERT_TRUE(d.reduction.has_value());
    const auto plots = timeHistoryPlots(d);
    ASSERT_EQ(plots.size(), 2u);
    const Sine* sines[2] = {&kBending, &kTorsion};
    for (int k = 0; k < 2; ++k) {
        const PlotSpec& p = plots[k];
        const Sine& s = *sines[k];
        EXPECT_EQ(p.x.label(), "Time [s]");
        EXPECT_EQ(p.y.label(), k == 0 ? "Bending output [mV/V]" : "Torsion output [mV/V]");
        EXPECT_EQ(p.title, QString("Run 3 (P-0290 root 2 deg): ") + (k ? "torsion" : "bending"));
        const auto* rec = startingWith(p, "recorded ");
        ASSERT_TRUE(rec && rec->parts[0].size() == 2000u);
        EXPECT_DOUBLE_EQ(rec->parts[0].back().x, 1.999);
        // Amplitude tolerance: the fit's on an exact sine is far below 1e-6 of it.
        const double tol = 1e-6 * s.amplitude;
        const auto* mean = startingWith(p, "record mean");
        ASSERT_NE(mean, nullptr);
        EXPECT_NEAR(mean->parts[0][0].y, s.mean, tol);
        const auto* band = startingWith(p, "mean ± amplitude");
        ASSERT_TRUE(band && band->parts.size() == 2);
        EXPECT_NEAR(band->parts[0][0].y, s.mean + s.amplitude, 2 * tol);
        EXPECT_NEAR(band->parts[1][0].y, s.mean - s.amplitude, 2 * tol);
        const auto* sine = startingWith(p, "fitted sine, f = ");
        ASSERT_NE(sine, nullptr);
        EXPECT_EQ(sine->name, "fitted sine, f = 12.500 Hz");
        double worst = 0;  // the drawn sine lies on the recorded samples
        for (std::size_t i = 0; i < rec->parts[0].size(); ++i)
            worst = std::max(worst, std::abs(sine->parts[0][i].y - rec->parts[0][i].y));
        EXPECT_LT(worst, 1e-5 * s.amplitude);
    }
}

// A record of 25.5 cycles: its mean is off the sine's centre by the half cycle left over, and
// the drawn sine still lies on the samples (it has its own offset).
TEST(TimeHistoryPlots, FittedSineLiesOnARecordOfPartCycles) {
    TimeHistoryPlotData d;
    d.history = record(2040);
    d.reduction = reduceForDisplay(d.history);
    ASSERT_TRUE(d.reduction.has_value());
    const PlotSpec p = timeHistoryPlots(d).at(0);
    const auto* rec = startingWith(p, "recorded ");
    const auto* sine = startingWith(p, "fitted sine, f = ");
    ASSERT_TRUE(rec && sine);
    // Mean of the 0.5 cycle left over: R (cos(phi) - cos(phi + pi)) / (omega T).
    const double w = units::hzToRadPerS(kF), T = 2040 / kRate;
    EXPECT_NEAR(startingWith(p, "record mean")->parts[0][0].y - kBending.mean,
                kBending.amplitude * 2 * std::cos(kBending.phase) / (w * T), 1e-4);
    double worst = 0;
    for (std::size_t i = 0; i < rec->parts[0].size(); ++i)
        worst = std::max(worst, std::abs(sine->parts[0][i].y - rec->parts[0][i].y));
    EXPECT_LT(worst, 1e-5 * kBending.amplitude);
}

TEST(TimeHistoryPlots, AnUnreducibleRecordIsDrawnAndSaysWhy) {
    TimeHistoryPlotData d;
    d.history.sampleRateHz = kRate;
    d.history.channels = {{"bending", "V", {0.1, 0.1, 0.1}}};
    d.reduction = reduceForDisplay(d.history, &d.reductionNote);
    ASSERT_FALSE(d.reduction.has_value()) << "three samples are too short to reduce";
    const auto plots = timeHistoryPlots(d);
    ASSERT_EQ(plots.size(), 1u);
    EXPECT_EQ(plots[0].predictions.size(), 1u);  // the signal only
    ASSERT_FALSE(plots[0].badges.isEmpty());
    EXPECT_TRUE(plots[0].badges.last().startsWith("not reduced: "));
    EXPECT_GT(plots[0].badges.last().size(), QString("not reduced: ").size());
}
