#pragma once
// The stored time history of a wind-tunnel run, one plot per channel (bending and torsion
// bridge outputs in their recorded unit against time), with what the run's reduction
// (core/signal/Reduction.h) read from it marked: the record mean (dashed), mean ± amplitude R
// (dotted) and the fitted sine y = C + R sin(2π f (t − t0) + φ) at the common frequency f
// (dashed, thin; C its least-squares offset given R, f, φ); the legend gives the mean, R and
// f. PlotSpec factories: screen, exports and report draw the same plots.
#include "core/signal/Reduction.h"
#include "core/signal/TimeHistory.h"
#include "ui/plots/PlotSpec.h"

#include <optional>
#include <vector>

namespace flutter::ui {

struct TimeHistoryPlotData {
    QString title;  // e.g. "Run 7 (P-0290)"; each plot adds its channel
    signal::TimeHistory history;
    std::optional<signal::RunReduction> reduction;  // none: the signal alone, a badge says why
    QString reductionNote;  // why there is no reduction (the reduction's own error)
    QStringList badges;
};

// The reduction every time-history view marks: reference channel "torsion" when present
// (as the run's reduction, db/Acquisition.h), threshold 0 (the marks do not depend on it).
// nullopt, with the reason in `note`, when the record cannot be reduced.
std::optional<signal::RunReduction> reduceForDisplay(const signal::TimeHistory& h,
                                                     QString* note = nullptr);

// One plot per channel of data.history, in channel order.
std::vector<PlotSpec> timeHistoryPlots(const TimeHistoryPlotData& data);

}  // namespace flutter::ui
