#pragma once
// The damping trend of a test series (docs/modal-identification.md §8): db::analyzeSeriesMargin
// (the modes identified at each run below flutter, the extrapolated onsets, the model's first
// instability, the observed onset) and the model's linearised roots dense in velocity, as a
// MarginTrend (ui/plots/MarginPlots.h) for the series view's "Damping trend" tab and the
// report's "Flutter margin" section.
#include "core/aeroelastic/AeroelasticConfig.h"
#include "core/numerics/SolverStatus.h"
#include "db/Connection.h"
#include "ui/plots/MarginPlots.h"
#include "ui/views/EntityPredictions.h"

#include <QString>

namespace flutter::ui {

// Why a series has no damping trend, in one sentence ("" when it has one): not at a constant
// root angle, no runs, or no run with a stored time history.
QString dampingTrendUnavailable(db::Connection& c, std::int64_t seriesId);

// analyzeSeriesMargin of the series with `config`, and the model's roots on kTrendModelPoints
// velocities from 0.85 × the lowest analysed run's velocity to 1.01 × the larger of the first
// instability and the highest run. Throws what analyzeSeriesMargin throws, Cancelled when
// progress asks.
inline constexpr int kTrendModelPoints = 80;
MarginTrend computeMarginTrend(db::Connection& c, std::int64_t seriesId,
                               const aeroelastic::AeroelasticConfig& config,
                               const ProgressCallback& progress = {});

// The series view's background request (kind "series_margin_v1"): the job opens its own
// read-only connection to databasePath (the GUI's never leaves its thread); the cache key is
// the specimen's model, the series' model options and, per run, what the analysis reads (its
// velocity, root angle, status, flutter flag and its stored channels' headers).
PredictionRequest seriesMarginRequest(db::Database& d, std::int64_t seriesId);

}  // namespace flutter::ui
