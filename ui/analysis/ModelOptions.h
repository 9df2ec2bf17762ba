#pragma once
// The model options of a test series' predictions (docs/ui/application.md, Analyses): modes, cubic
// stiffening, nonlinear aerodynamics (static stall curves + ONERA; off = linear strip theory for
// the steady lines and no harmonic-balance boundary), spanwise lift drop (C-2), finite-span
// reduction (C-3), exact angle, curve and ONERA sets. Kept in the series' own `model_options_json`
// (SeriesRepository), the object the report reads too (ReportComposer's configFor, keys in
// docs/cli/report.md), so the GUI and the report predict with the same options. Storing
// merges: keys the GUI does not show (air_density, ug_k_min, ...) are kept. Databases whose
// GUI kept them in the metadata table (session 1: MetadataRepository "test_series"/id/
// "model_options") are read from there when the series has none.
#include "core/aeroelastic/AeroelasticConfig.h"
#include "core/aeroelastic/HarmonicBalanceResidual.h"
#include "core/io/Json.h"
#include "core/lab/RunRecords.h"
#include "db/Connection.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace flutter::ui {

struct ModelOptions {
    int modes = 2;
    bool cubicStiffening = false;
    bool nonlinearAerodynamics = true;
    bool spanwiseDrop = true;
    bool finiteSpanReduction = false;
    bool exactAngle = false;
    bool flutterBoundary = true;  // the harmonic-balance boundary (slowest part)
    std::string curveSet = "appendix-c-wing";
    std::string oneraSet = "appendix-d";
    // The harmonic balance (core/aeroelastic/HarmonicBalanceResidual.h HbSettings): harmonics
    // 1..7 and "thesis" | "aft". Written to the JSON (and so to the prediction-cache key) only
    // when they differ from the defaults, so today's options keep today's keys.
    int harmonics = 1;
    std::string hbMethod = "thesis";
    aeroelastic::HbSettings hbSettings() const;  // validated (InputError naming the field)
    // ρ [kg/m³] when the series states it (key "air_density", not edited in the GUI); unset:
    // the series' runs decide (seriesAirDensity).
    std::optional<double> airDensity;

    Json toJson() const;
    // The one reading of these keys, for the GUI, the report (ReportComposer, which reads the
    // keys only it uses on top: drag, newton_max_iterations, ug_k_min, ug_k_max)
    // and `flutterlab analyze margin`. Missing keys keep the defaults; "spanwise_drop" is read
    // as "spanwise_lift_drop" (which wins when both are given). A value of the wrong type is an
    // InputError whose field is `field` followed by the key.
    static ModelOptions fromJson(const Json& j, const std::string& field = {});
    static bool reads(const std::string& key);  // whether fromJson reads this key
    aeroelastic::AeroelasticConfig config() const;
};

// The air density of a series' predictions, one rule for the GUI's plots and damping trend, the
// live panel, the report and `flutterlab analyze margin`: the series' own option when it states
// one, else the mean of the densities its runs record (the tunnel's ρ of q = ½ρU²), else
// AeroelasticConfig's default, `assumed`.
struct SeriesAirDensity {
    double value = 0;      // [kg/m³]
    int runs = 0;          // how many runs' densities were averaged
    bool assumed = false;  // no option and no run records one: the default
};
SeriesAirDensity seriesAirDensity(const ModelOptions& o,
                                  const std::vector<lab::WindTunnelRun>& runs);

ModelOptions loadModelOptions(db::Connection& c, std::int64_t seriesId);
// The options a series' predictions use: loadModelOptions with airDensity set by
// seriesAirDensity from the series' stored runs (so that it is part of every cache key).
ModelOptions loadPredictionOptions(db::Connection& c, std::int64_t seriesId);
// Returns the series' new row version (db/RowVersion.h).
std::int64_t storeModelOptions(db::Connection& c, std::int64_t seriesId, const ModelOptions& o);

}  // namespace flutter::ui
