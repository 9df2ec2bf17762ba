// The model options of a series as the report reads them (docs/cli/report.md, "Model options"):
// the keys the GUI shows are read as the GUI reads them (ModelOptions::fromJson, one parser),
// the keys only the report uses (air density, drag, Newton and U-g limits) on top; a key the
// GUI turns off that the report computes anyway, and an unknown key, are notes; a value of the
// wrong type is refused naming the series, the key and the rule. The title block's "Model
// options" line states what was used.
#include "db/Database.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/analysis/ModelOptions.h"
#include "ui/report/ReportComposer.h"
#include "ui/support/LabFixture.h"
#include "ui/support/ReportTestDatabase.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

const char* kSeries = "P-0290 root 2 deg";

// The report of the series with its options replaced by `json`, composed in a fresh database;
// the error when composing refuses it.
ReportDocument reportWith(const std::string& json, QString* error = nullptr) {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.flab");
    test::buildReportTestDatabase(path);
    db::Database d(path.toStdString());
    auto s = db::SeriesRepository(d.connection()).find(kSeries);
    EXPECT_TRUE(s);
    s->modelOptionsJson = json;
    db::SeriesRepository(d.connection()).update(*s);
    try {
        return composeReport(d, {ReportScope::Series, kSeries}, {"2024-06-01", "lab.flab", {}});
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return {};
    }
}

QString titleValue(const ReportDocument& doc, const QString& key) {
    for (const auto& [k, v] : doc.titleBlock)
        if (k == key) return v;
    return {};
}

}  // namespace

TEST(ReportModelOptions, EveryKeyIsReadAndStatedAndTheGuiKeysAsTheGuiReadsThem) {
    const std::string json =
        R"({"air_density": 1.1, "colour": "red", "cubic_stiffening": false, "curve_set":
            "naca0012-2d", "drag": false, "exact_angle": true, "finite_span_reduction": true,
            "hb": "aft", "modes": 2, "nonlinear_aerodynamics": false, "spanwise_drop": true,
            "spanwise_lift_drop": false, "ug_k_min": 0.01})";
    const auto doc = reportWith(json);
    const QString options = titleValue(doc, "Model options");
    EXPECT_TRUE(options.contains(
        "P-0290 root 2 deg: 2 modes, curves naca0012-2d, ONERA appendix-d, spanwise lift drop "
        "off, finite-span reduction on, drag off, cubic stiffening off, air density 1.1000 kg/m³, "
        "harmonic balance with 1 harmonic (stall coefficients evaluated in time, AFT)"))
        << options.toStdString();
    // The GUI's reading of the same object agrees on every key it shows.
    const ModelOptions gui = ModelOptions::fromJson(Json::parse(json));
    EXPECT_EQ(gui.modes, 2);
    EXPECT_FALSE(gui.spanwiseDrop);  // spanwise_lift_drop wins over session 1's spanwise_drop
    EXPECT_TRUE(gui.finiteSpanReduction);
    EXPECT_EQ(gui.curveSet, "naca0012-2d");
    EXPECT_EQ(gui.hbMethod, "aft");
    const QString notes = doc.notes.join("\n");
    EXPECT_TRUE(notes.contains("Series 'P-0290 root 2 deg' has 'nonlinear_aerodynamics' off in "
                               "the GUI; the report computes it"))
        << notes.toStdString();
    EXPECT_TRUE(notes.contains(
        "Model option 'colour' of series 'P-0290 root 2 deg' is not known and was ignored"))
        << notes.toStdString();
    EXPECT_FALSE(notes.contains("'air_density'") || notes.contains("'ug_k_min'"));
    EXPECT_FALSE(notes.contains("Assumed air density"));  // the options give one
}

TEST(ReportModelOptions, AValueOfTheWrongTypeIsRefusedNamingTheSeriesAndTheKey) {
    for (const char* json : {R"({"modes": "two"})", R"({"drag": 1})", R"({"hb": 3})"}) {
        QString error;
        reportWith(json, &error);
        EXPECT_TRUE(error.contains("series 'P-0290 root 2 deg' model options "))
            << json << ": " << error.toStdString();
    }
}

// With cubic stiffening on, the model options name the K22^C the model takes: the value and
// standard error of the calibration's record and the static tests it was fitted to (the demo's
// campaign: 25 tests, in 2 Ritz modes, the series' basis).
TEST(ReportModelOptions, CubicStiffeningStatesTheK22cTheModelTakesAndWhereItCameFrom) {
    QTemporaryDir dir;
    const QString path = test::demoDatabaseCopy(dir);
    db::Database d(path.toStdString());
    auto& c = d.connection();
    const std::string name = "SIMULATED W-0290 root angle 2 deg";
    const auto series = db::SeriesRepository(c).find(name);
    ASSERT_TRUE(series);
    ASSERT_TRUE(loadModelOptions(c, series->id).cubicStiffening);
    const auto rec = db::SpecimenRepository(c).cubicTorsionRecord(series->specimenCode);
    ASSERT_TRUE(rec);
    ASSERT_EQ(rec->staticTests.size(), 25u);
    const auto doc = composeReport(d, {ReportScope::Series, QString::fromStdString(name)},
                                   {"2026-12-18", "x", "0"});
    const QString options = titleValue(doc, "Model options");
    const QString expected =
        "cubic stiffening on (K22^C " + QString::number(rec->value, 'g', 5) + " ± " +
        QString::number(rec->standardError, 'g', 3) + " N/m³, fitted to static tests " +
        QString::number(rec->staticTests.front()) + "–" + QString::number(rec->staticTests.back()) +
        ", " + QString::number(rec->points) + " points, 2 Ritz modes)";
    EXPECT_TRUE(options.contains(expected)) << options.toStdString();
    EXPECT_EQ(rec->staticTests.back() - rec->staticTests.front(), 24);  // consecutive ids
}
