// The GUI's model options of a series live in the series' model_options_json, the object the
// report reads: what the options panel stores is what the report predicts with.
#include "ui/analysis/ModelOptions.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "db/Database.h"
#include "db/MetadataRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "ui/analysis/SeriesAnalysis.h"
#include "ui/report/ReportComposer.h"
#include "ui/support/ReportTestDatabase.h"
#include "ui/views/ModelOptionsPanel.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <optional>

using namespace flutter;
using namespace flutter::ui;

namespace {
QString titleValue(const ReportDocument& doc, const QString& key) {
    for (const auto& [k, v] : doc.titleBlock)
        if (k == key) return v;
    return {};
}
}  // namespace

TEST(ModelOptions, StoredInTheSeriesRowMergedWithKeysTheGuiDoesNotShowAndUsedByTheReport) {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.flab");
    test::buildReportTestDatabase(path);
    db::Database database(path.toStdString());
    auto& c = database.connection();
    const auto series =
        db::SeriesRepository(c).find("P-0290 no boundary");  // {"newton_max_iterations": 1}
    ASSERT_TRUE(series);

    ModelOptions o = loadModelOptions(c, series->id);
    EXPECT_EQ(o.modes, ModelOptions{}.modes);  // the row's object has no GUI key: defaults
    o.modes = 3;
    o.spanwiseDrop = false;
    o.exactAngle = true;
    storeModelOptions(c, series->id, o);

    const Json stored = Json::parse(db::SeriesRepository(c).find(series->id)->modelOptionsJson);
    EXPECT_EQ(stored.at("newton_max_iterations").asNumber(), 1);  // kept
    EXPECT_EQ(stored.at("modes").asNumber(), 3);
    EXPECT_FALSE(stored.at("spanwise_lift_drop").asBool());  // the report's key
    EXPECT_FALSE(stored.contains("spanwise_drop"));
    EXPECT_FALSE(db::MetadataRepository(c).get("test_series", series->id, "model_options"));
    const ModelOptions back = loadModelOptions(c, series->id);
    EXPECT_EQ(back.modes, 3);
    EXPECT_FALSE(back.spanwiseDrop);
    EXPECT_TRUE(back.exactAngle);

    const auto doc = composeReport(database, {ReportScope::Series, "P-0290 no boundary"},
                                   {"2024-06-01", "lab.flab", {}});
    const QString model = titleValue(doc, "Model options");
    EXPECT_TRUE(model.contains("3 modes")) << model.toStdString();
    EXPECT_TRUE(model.contains("spanwise lift drop off")) << model.toStdString();
}

TEST(ModelOptions, OptionsKeptInTheMetadataBySession1sGuiAreStillRead) {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.flab");
    test::buildReportTestDatabase(path);
    db::Database database(path.toStdString());
    auto& c = database.connection();
    const auto series = db::SeriesRepository(c).find("P-0290 empty");  // model_options_json "{}"
    ASSERT_TRUE(series);
    Json legacy{Json::Object{}};
    legacy["modes"] = Json(4);
    legacy["spanwise_drop"] = Json(false);
    db::MetadataRepository(c).set("test_series", series->id, "model_options", legacy);
    const ModelOptions o = loadModelOptions(c, series->id);
    EXPECT_EQ(o.modes, 4);
    EXPECT_FALSE(o.spanwiseDrop);
}

// The harmonic balance of the model options reaches both predictions: the GUI's series
// prediction (SeriesAnalysis) draws the LCO line the core's lcoLine gives with the same
// settings (3 harmonics by AFT), which differs from the thesis' one-harmonic line; the report
// names the balance in the model options; the panel shows and returns them.
TEST(ModelOptions, HarmonicBalanceOfTheOptionsReachesThePredictionsAndThePanel) {
    ModelOptions o;
    o.harmonics = 3;
    o.hbMethod = "aft";
    SeriesAnalysisInputs in;
    in.specimen = structure::bundledSpecimen("P-0290");
    in.materials = laminate::MaterialLibrary::bundled();
    in.options = o;
    in.options.flutterBoundary = false;
    in.lcoRootAngles = {units::degToRad(6.0)};
    const auto p = computeSeriesPrediction(in, {});
    ASSERT_EQ(p.lco.size(), 1u);
    ASSERT_GE(p.lco[0].velocity.size(), 3u) << p.lco[0].note;
    const aeroelastic::AeroelasticModel model(in.specimen, in.materials, o.config());
    std::vector<double> amps;
    for (int i = 1; i <= 32; ++i) amps.push_back(units::degToRad(0.25 * i));
    aeroelastic::FlutterBoundaryOptions fo;
    fo.hb = o.hbSettings();
    const auto line = aeroelastic::lcoLine(model, aeroelastic::AmplitudeParameter::TipTwist,
                                           aeroelastic::LcoLine::ConstantRootAngle,
                                           units::degToRad(6.0), amps, fo);
    ASSERT_TRUE(line.points.front().status.converged);
    EXPECT_DOUBLE_EQ(p.lco[0].velocity.front(), line.points.front().state.velocity);
    in.options.harmonics = 1;
    in.options.hbMethod = "thesis";
    const auto thesis = computeSeriesPrediction(in, {});
    ASSERT_FALSE(thesis.lco[0].velocity.empty());
    EXPECT_NE(thesis.lco[0].velocity.back(), p.lco[0].velocity.back());
    EXPECT_NE(in.cacheKey().dump(), [&] {
        auto k = in;
        k.options = o;
        return k.cacheKey().dump();
    }());

    ModelOptionsPanel panel;
    panel.setOptions(o);
    EXPECT_EQ(panel.options().harmonics, 3);
    EXPECT_EQ(panel.options().hbMethod, "aft");
    EXPECT_EQ(panel.options().toJson(), o.toJson());
}

// One air density for everything that predicts a series (seriesAirDensity): the series' own
// option, else the mean of its runs' recorded densities, else the default, said to be assumed;
// it reaches the model, the cache key and the panel, which keeps the option it does not show.
TEST(ModelOptions, TheAirDensityIsTheSeriesOptionElseItsRunsMeanElseAssumed) {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.flab");
    test::buildReportTestDatabase(path);
    db::Database database(path.toStdString());
    auto& c = database.connection();
    std::optional<lab::TestSeries> series;
    for (const auto& s : db::SeriesRepository(c).all())
        if (!db::RunRepository(c).forSeries(s.id).empty()) series = s;
    ASSERT_TRUE(series);
    auto runs = db::RunRepository(c).forSeries(series->id);
    ASSERT_GE(runs.size(), 2u);

    for (auto& r : runs) {
        r.airDensity.reset();
        r.rowVersion = db::RunRepository(c).update(r);
    }
    const ModelOptions none;
    const auto assumed = seriesAirDensity(none, runs);
    EXPECT_TRUE(assumed.assumed);
    EXPECT_EQ(assumed.runs, 0);
    EXPECT_EQ(assumed.value, aeroelastic::AeroelasticConfig{}.airDensity);

    // two densities a day apart in the tunnel (cold morning, warm afternoon); one run has none
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
        runs[i].airDensity = i % 2 ? 1.10 : 1.20;
        sum += *runs[i].airDensity, ++n;
        db::RunRepository(c).update(runs[i]);
    }
    const auto mean = seriesAirDensity(none, runs);
    EXPECT_FALSE(mean.assumed);
    EXPECT_EQ(mean.runs, n);
    EXPECT_DOUBLE_EQ(mean.value, sum / n);
    const ModelOptions predicted = loadPredictionOptions(c, series->id);
    ASSERT_TRUE(predicted.airDensity);
    EXPECT_DOUBLE_EQ(*predicted.airDensity, sum / n);
    EXPECT_DOUBLE_EQ(predicted.config().airDensity, sum / n);
    EXPECT_DOUBLE_EQ(predicted.toJson().at("air_density").asNumber(), sum / n);  // cache keys
    EXPECT_FALSE(loadModelOptions(c, series->id).airDensity);  // nothing was stored

    // the series' own option wins over its runs, and the panel keeps it through an edit
    ModelOptions own = loadModelOptions(c, series->id);
    own.airDensity = 1.30;
    storeModelOptions(c, series->id, own);
    EXPECT_EQ(seriesAirDensity(loadModelOptions(c, series->id), runs).value, 1.30);
    EXPECT_EQ(seriesAirDensity(loadModelOptions(c, series->id), runs).runs, 0);
    ModelOptionsPanel panel;
    panel.setOptions(loadModelOptions(c, series->id));
    storeModelOptions(c, series->id, panel.options());
    EXPECT_EQ(*loadPredictionOptions(c, series->id).airDensity, 1.30);

    // a density that is not one is refused naming the key, as the report's reading refuses it
    try {
        ModelOptions::fromJson(Json::parse(R"({"air_density": -1.2})"), "series 'x' ");
        ADD_FAILURE() << "a negative air density was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "series 'x' air_density");
        EXPECT_EQ(e.rule(), "must be positive");
    }
}
