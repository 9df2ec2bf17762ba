#pragma once
// The Live panel's flutter margin (docs/acquisition.md, "Damping estimate and flutter margin"):
// the extrapolated onset of the series the run is logged to (db/SeriesMargin.h
// analyzeSeriesMargin, computed on a thread of its own with its own connection) and the margin
// of the current speed to it and to the lower end of its interval (MarginBand.h).
#include "core/correlation/FlutterMargin.h"
#include "db/SeriesMargin.h"
#include "ui/live/MarginBand.h"

#include <QString>

#include <cstdint>
#include <optional>
#include <string>

namespace flutter::ui {

// What the panel shows of a series' margin analysis.
struct SeriesOnset {
    std::int64_t seriesId = 0;
    std::string seriesName;
    std::string error;  // the analysis refused (e.g. not a constant-root-angle series)
    std::optional<correlation::OnsetPrediction> predicted;  // SeriesMargin::predicted()
    std::string noPrediction;                               // why there is none
    std::optional<double> modelOnset, observedOnset;        // [m/s]
    int analysedRuns = 0, skippedRuns = 0;
};
SeriesOnset summarizeSeriesOnset(const db::SeriesMargin& m);
// Opens its own read-only connection to the database file (for a worker thread) and analyses
// the series with its stored model options (as `flutterlab analyze margin` does); never throws.
SeriesOnset analyzeSeriesOnset(const std::string& databasePath, std::int64_t seriesId);

// The onset and the margins to it and to its interval's lower end, or why there are none.
struct MarginReading {
    QString text;
    std::optional<MarginBand> band;  // of the margin to the onset (none: no onset)
};
MarginReading marginReading(const SeriesOnset& s, double speed);

}  // namespace flutter::ui
