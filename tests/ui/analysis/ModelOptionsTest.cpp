// The GUI's model options of a series live in the series' model_options_json, the object the
// report reads: what the options panel stores is what the report predicts with.
#include "ui/analysis/ModelOptions.h"
#include "db/Database.h"
#include "db/MetadataRepository.h"
#include "db/SeriesRepository.h"
#include "ui/report/ReportComposer.h"
#include "ui/support/ReportTestDatabase.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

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
