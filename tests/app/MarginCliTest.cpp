// flutterlab analyze margin on the test demo database: the stable JSON keys, the same figures
// as the database layer (SeriesMarginTest), the text form, and the refusals.
#include "CliRunner.h"

#include <QJsonArray>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace clitest;

namespace {
const std::string kSeries = "SIMULATED W-0290 turbulence root angle 2 deg";
}

// The turbulence series: five runs, each with 1B and 1T beside the model's roots; the torsion
// damping trend predicts the onset within 5% of the model's first instability (the series' own
// model options) and its interval is closed; no flutter margin (1B is never found, ζ ≈ 0.4).
TEST(MarginCli, JsonOfTheDemoTurbulenceSeries) {
    const auto r = runCli({"analyze", "margin", "--db", FLUTTERLAB_TEST_DEMO_DB, "--specimen",
                           "W-0290", "--series", kSeries, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = jsonObject(r);
    EXPECT_EQ(o["series"].toString().toStdString(), kSeries);
    EXPECT_NEAR(o["root_angle_deg"].toDouble(), 2.0, 1e-9);
    const QJsonArray runs = o["runs"].toArray();
    ASSERT_EQ(runs.size(), 5);
    for (const auto& v : runs) {
        const QJsonArray modes = v.toObject()["modes"].toArray();
        ASSERT_EQ(modes.size(), 2);
        EXPECT_EQ(modes[0].toObject()["label"].toString(), "1B");
        const QJsonObject t = modes[1].toObject();
        EXPECT_EQ(t["label"].toString(), "1T");
        EXPECT_TRUE(t["found"].toBool());
        for (const char* k : {"frequency_hz", "damping_ratio", "damping_std_error",
                              "damping_half_width", "model_frequency_hz", "model_damping_ratio"})
            EXPECT_TRUE(t[k].isDouble()) << k;
        EXPECT_EQ(v.toObject()["method"].toString(), "ssi_cov");
        EXPECT_EQ(v.toObject()["identification"].toString(), "stored") << "stored by the demo";
    }
    EXPECT_TRUE(o["flutter_margin"].isNull());
    const QJsonObject p = o["predicted_onset"].toObject();
    EXPECT_EQ(p["quantity"].toString(), "damping of 1T");
    const double model = o["model_first_instability"].toObject()["velocity_mps"].toDouble();
    EXPECT_GT(model, 30);
    EXPECT_NEAR(p["velocity_mps"].toDouble(), model, 0.05 * model);
    EXPECT_LT(p["lower_velocity_mps"].toDouble(), p["velocity_mps"].toDouble());
    EXPECT_GT(p["upper_velocity_mps"].toDouble(), p["velocity_mps"].toDouble());
    EXPECT_TRUE(o["observed_onset_mps"].isNull());
}

TEST(MarginCli, TextNamesTheOnsetsAndTheCampaignSeriesItsObservedOnset) {
    const auto r = runCli({"analyze", "margin", "--db", FLUTTERLAB_TEST_DEMO_DB, "--specimen",
                           "W-0290", "--series", "SIMULATED W-0290 root angle 2 deg"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("model's first instability: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("observed onset: 35.50 m/s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("left out: run 6: flutter observed"), std::string::npos) << r.out;
}

TEST(MarginCli, RefusesAnotherSpecimensSeriesAnUnknownSeriesAndMissingOptions) {
    auto r = runCli({"analyze", "margin", "--db", FLUTTERLAB_TEST_DEMO_DB, "--specimen", "P-0290",
                     "--series", kSeries});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("belongs to specimen W-0290, not P-0290"), std::string::npos) << r.err;
    r = runCli({"analyze", "margin", "--db", FLUTTERLAB_TEST_DEMO_DB, "--specimen", "W-0290",
                "--series", "no such series"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("no such series: is not a series in this database"), std::string::npos)
        << r.err;
    r = runCli({"analyze", "margin", "--db", FLUTTERLAB_TEST_DEMO_DB, "--specimen", "W-0290"});
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find("--series is required"), std::string::npos) << r.err;
}

// The demo stores the turbulence runs' identifications; --identify-again --store identifies them
// afresh and stores them again; the next analysis reads them (marked "stored") and gives the
// same onset; --identify-again alone identifies afresh and stores nothing.
TEST(MarginCli, StoreKeepsTheIdentificationsAndTheNextAnalysisReadsThem) {
    TempDb db("margin-store");
    std::filesystem::copy_file(FLUTTERLAB_TEST_DEMO_DB, db.path);
    auto args = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = {"analyze", "margin",   "--db",  db.path, "--specimen",
                                      "W-0290",  "--series", kSeries, "--json"};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    const auto first = runCli(args({"--identify-again", "--store"}));
    ASSERT_EQ(first.code, 0) << first.err;
    const auto second = runCli(args({}));
    ASSERT_EQ(second.code, 0) << second.err;
    const auto again = runCli(args({"--identify-again"}));
    ASSERT_EQ(again.code, 0) << again.err;
    const QJsonObject a = jsonObject(first), b = jsonObject(second), c = jsonObject(again);
    for (const auto& v : a["runs"].toArray())
        EXPECT_EQ(v.toObject()["identification"].toString(), "identified");
    for (const auto& v : b["runs"].toArray())
        EXPECT_EQ(v.toObject()["identification"].toString(), "stored");
    for (const auto& v : c["runs"].toArray())
        EXPECT_EQ(v.toObject()["identification"].toString(), "identified");
    EXPECT_EQ(a["predicted_onset"].toObject()["velocity_mps"].toDouble(),
              b["predicted_onset"].toObject()["velocity_mps"].toDouble());
    EXPECT_EQ(a["predicted_onset"].toObject()["velocity_mps"].toDouble(),
              c["predicted_onset"].toObject()["velocity_mps"].toDouble());
    const auto text =
        runCli({"analyze", "margin", "--db", db.path, "--specimen", "W-0290", "--series", kSeries});
    EXPECT_NE(text.out.find("(stored identification)"), std::string::npos) << text.out;
}
