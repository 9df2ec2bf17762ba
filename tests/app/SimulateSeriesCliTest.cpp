// `flutterlab simulate series` with the simulated rig's gust and tap (docs/cli/acquisition.md,
// "Gust and tap"): what they do to the stored records, checked through the identification
// (`analyze margin`) against no-gust records and against the model's own linearised roots (the
// rig's truth: core's linearisedModes), and the refusals, which leave the database as it was.
#include "CliRunner.h"

#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/LinearisedModes.h"
#include "core/common/Units.h"
#include "core/structure/Specimen.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>
#include <map>

using namespace flutter;
using clitest::runCli;

namespace {

class SimulateSeriesCli : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir_.isValid());
        // A copy of the test demo database: W-0290 with its calibration in force.
        db_ = dir_.filePath("demo.flab").toStdString();
        ASSERT_TRUE(QFile::copy(FLUTTERLAB_TEST_DEMO_DB, QString::fromStdString(db_)));
    }
    QJsonObject simulate(std::vector<std::string> extra) {
        std::vector<std::string> a{"simulate",   "series", "--db",  db_,
                                   "--specimen", "W-0290", "--json"};
        a.insert(a.end(), extra.begin(), extra.end());
        const auto r = runCli(a);
        EXPECT_EQ(r.code, 0) << r.err;
        return clitest::jsonObject(r);
    }
    QJsonObject margin(const std::string& series) {
        const auto r = runCli({"analyze", "margin", "--db", db_, "--specimen", "W-0290", "--series",
                               series, "--json"});
        EXPECT_EQ(r.code, 0) << r.err;
        return clitest::jsonObject(r);
    }
    // Every file `db export` writes, by name.
    std::map<QString, QByteArray> exported(const std::string& tag) {
        const QString out = dir_.filePath(QString::fromStdString("export-" + tag));
        const auto r = runCli({"db", "export", "--db", db_, "--out", out.toStdString()});
        EXPECT_EQ(r.code, 0) << r.err;
        std::map<QString, QByteArray> files;
        for (QDirIterator it(out, QDir::Files); it.hasNext();) {
            QFile f(it.next());
            if (f.open(QIODevice::ReadOnly)) files[QFileInfo(f).fileName()] = f.readAll();
        }
        return files;
    }
    QTemporaryDir dir_;
    std::string db_;
};

// The demo turbulence series' settings (docs/modal-identification.md, "Simulated turbulence")
// at two of its speeds below the onset, the series' model options.
const std::vector<std::string> kGustRuns{
    "--velocities",       "32.5:34:1.5",
    "--duration",         "20",
    "--sample-rate",      "250",
    "--settle",           "1",
    "--steps-per-second", "2000",
    "--threshold",        "0.04",
    "--model-options",    R"({"cubic_stiffening":true,"harmonics":3,"hb":"aft","modes":2})"};

}  // namespace

// A 0.1° RMS gust in 2–100 Hz shakes the wing: the stored records' tip-twist oscillation is
// more than 20 times that of the same runs without it (there only the decayed start and the
// bridges' noise are left), the series and its runs say so, and the output-only
// identification finds the torsion-like mode in every run beside the model's root (within
// 1 Hz: the identification's band is the model's, the root moves 1.4 Hz between the runs).
TEST_F(SimulateSeriesCli, GustShakesTheRecordsAndTheIdentificationFinds1T) {
    auto withGust = kGustRuns;
    withGust.insert(withGust.end(), {"--name", "gust", "--gust-rms-deg", "0.1", "--gust-band",
                                     "2:100", "--gust-seed", "5"});
    const QJsonObject g = simulate(withGust);
    auto without = kGustRuns;
    without.insert(without.end(), {"--name", "no gust"});
    const QJsonObject n = simulate(without);
    const QJsonObject gust = g["gust"].toObject();
    EXPECT_DOUBLE_EQ(gust["rms_deg"].toDouble(), 0.1);
    EXPECT_EQ(gust["min_frequency_hz"].toDouble(), 2);
    EXPECT_EQ(gust["max_frequency_hz"].toDouble(), 100);
    EXPECT_EQ(gust["seed"].toInt(), 5);
    EXPECT_TRUE(g["tap"].isNull());
    EXPECT_TRUE(n["gust"].isNull());
    EXPECT_NE(g["series_notes"].toString().indexOf("SIMULATED"), -1);
    EXPECT_NE(g["series_notes"].toString().indexOf("random gust of 0.1 deg RMS in 2-100 Hz"), -1)
        << g["series_notes"].toString().toStdString();
    const QJsonArray gr = g["runs"].toArray(), nr = n["runs"].toArray();
    ASSERT_EQ(gr.size(), 2);
    ASSERT_EQ(nr.size(), 2);
    for (int i = 0; i < 2; ++i) {
        const QJsonObject a = gr[i].toObject(), b = nr[i].toObject();
        EXPECT_TRUE(a["simulated"].toBool());
        EXPECT_TRUE(a["steady"].toBool()) << "below the onset";
        EXPECT_NE(a["notes"].toString().indexOf("turbulence 0.1 deg RMS in 2-100 Hz"), -1)
            << a["notes"].toString().toStdString();
        EXPECT_EQ(b["notes"].toString().indexOf("turbulence"), -1);
        EXPECT_GT(a["tip_twist_amplitude_deg"].toDouble(),
                  20 * b["tip_twist_amplitude_deg"].toDouble())
            << "run " << i;
    }
    const QJsonArray runs = margin("gust")["runs"].toArray();
    ASSERT_EQ(runs.size(), 2);
    for (const auto& v : runs) {
        const QJsonObject t = v.toObject()["modes"].toArray()[1].toObject();
        EXPECT_EQ(t["label"].toString(), "1T");
        ASSERT_TRUE(t["found"].toBool()) << t["note"].toString().toStdString();
        EXPECT_NEAR(t["frequency_hz"].toDouble(), t["model_frequency_hz"].toDouble(), 1.0);
        EXPECT_GT(t["damping_std_error"].toDouble(), 0);
    }
}

// A tap at the tip (2 mN s at 10% chord, 0.05 s into the record), no gust, at 20 m/s and 0°
// root angle: the record is a free decay, and the torsion-like mode identified from it has the
// damping ratio of the model's linearised root there (core's linearisedModes on the rig's own
// model: 2 modes, 8 Gauss points; at 0° the steady branch is undeflected, so the rig's K22^C
// does not enter the linearisation) within the identification's stated 95% half-width, and
// its frequency within its half-width too.
TEST_F(SimulateSeriesCli, TapGivesAFreeDecayWithTheModelsLinearisedDamping) {
    const QJsonObject s = simulate({"--name",
                                    "tap",
                                    "--root-angle-deg",
                                    "0",
                                    "--velocities",
                                    "20",
                                    "--duration",
                                    "2",
                                    "--sample-rate",
                                    "2000",
                                    "--settle",
                                    "0.5",
                                    "--steps-per-second",
                                    "4000",
                                    "--threshold",
                                    "1",
                                    "--tap-ns",
                                    "0.002",
                                    "--tap-time",
                                    "0.05"});
    const QJsonObject tap = s["tap"].toObject();
    EXPECT_DOUBLE_EQ(tap["impulse_ns"].toDouble(), 0.002);
    EXPECT_DOUBLE_EQ(tap["time_s"].toDouble(), 0.05);
    EXPECT_DOUBLE_EQ(tap["chord_position"].toDouble(), 0.1);
    EXPECT_NE(s["series_notes"].toString().indexOf("a tap at the tip of 0.002 N s at 10% chord"),
              -1)
        << s["series_notes"].toString().toStdString();
    const QJsonObject run = s["runs"].toArray()[0].toObject();
    EXPECT_NE(run["notes"].toString().indexOf("tip tap 0.002 N s at 0.05 s"), -1)
        << run["notes"].toString().toStdString();

    const QJsonArray runs = margin("tap")["runs"].toArray();
    ASSERT_EQ(runs.size(), 1);
    const QJsonObject t = runs[0].toObject()["modes"].toArray()[1].toObject();
    ASSERT_TRUE(t["found"].toBool()) << t["note"].toString().toStdString();
    ASSERT_GT(t["damping_half_width"].toDouble(), 0) << "an uncertainty is stated";

    aeroelastic::AeroelasticConfig cfg;
    cfg.modes = 2;
    cfg.gaussPoints = 8;
    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("W-0290"), cfg);
    const auto lm = aeroelastic::linearisedModes(m, 0.0, {20.0});
    ASSERT_TRUE(lm.status.converged) << lm.status.reason;
    const auto& root = lm.points.at(0).modes.at(1);
    EXPECT_NEAR(t["damping_ratio"].toDouble(), root.dampingRatio,
                t["damping_half_width"].toDouble());
    EXPECT_NEAR(t["frequency_hz"].toDouble(), root.frequencyHz,
                t["frequency_half_width"].toDouble());
}

// Taps at five speeds at 0° excite both modes, found in every run: the flutter margin F of the
// pair (Zimmerman–Weissenburger) is fitted and extrapolated; it is the series' predicted onset
// (F's when it has one), and its interval holds the model's first instability (the rig's
// truth; for W-0290 at 0° the divergence at 36.4 m/s, where the pair's F falls to zero too as
// the bending-like root's stiffness goes).
TEST_F(SimulateSeriesCli, TapsAtFiveSpeedsGiveTheFlutterMargin) {
    simulate({"--name",
              "taps",
              "--root-angle-deg",
              "0",
              "--velocities",
              "16:28:3",
              "--duration",
              "2",
              "--sample-rate",
              "2000",
              "--settle",
              "0.5",
              "--steps-per-second",
              "4000",
              "--threshold",
              "1",
              "--tap-ns",
              "0.002",
              "--tap-time",
              "0.05"});
    const QJsonObject o = margin("taps");
    for (const auto& v : o["runs"].toArray())
        for (const auto& mode : v.toObject()["modes"].toArray())
            EXPECT_TRUE(mode.toObject()["found"].toBool())
                << v.toObject()["velocity_mps"].toDouble();
    ASSERT_TRUE(o["flutter_margin"].isObject()) << "F needs both modes at three runs or more";
    const QJsonObject f = o["flutter_margin"].toObject();
    EXPECT_EQ(f["quantity"].toString(), "flutter margin F");
    EXPECT_EQ(f["reason_code"].toString(), "converged");
    EXPECT_EQ(o["predicted_onset"].toObject(), f);
    const double model = o["model_first_instability"].toObject()["velocity_mps"].toDouble();
    EXPECT_LE(f["lower_velocity_mps"].toDouble(), model);
    EXPECT_GE(f["upper_velocity_mps"].toDouble(), model);
    // Its velocity and dynamic pressure are one figure: q = ½ ρ U², ρ the model's 1.226 kg/m³.
    const double u = f["velocity_mps"].toDouble();
    EXPECT_NEAR(f["dynamic_pressure_pa"].toDouble(), 0.5 * 1.226 * u * u, 1e-6 * u * u);
}

// Bad gust and tap values are usage errors naming the option, the value and the rule, refused
// before the database is opened for writing: `db export` is the same before and after.
TEST_F(SimulateSeriesCli, BadGustAndTapValuesAreRefusedAndNothingIsWritten) {
    const auto before = exported("before");
    ASSERT_FALSE(before.empty());
    const std::vector<std::string> base{"simulate",   "series", "--db",         db_,
                                        "--specimen", "W-0290", "--velocities", "20",
                                        "--duration", "1"};
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--gust-rms-deg", "-0.1"}, "--gust-rms-deg = -0.1: the gust's RMS angle of attack"},
        {{"--gust-rms-deg", "0"}, "--gust-rms-deg = 0: the gust's RMS angle of attack"},
        {{"--gust-rms-deg", "0.1", "--gust-band", "50:20"},
         "--gust-band = 50:20: the upper edge must exceed the lower edge"},
        {{"--gust-rms-deg", "0.1", "--gust-band", "-1:20"},
         "--gust-band = -1:20: the lower edge must be >= 0 Hz"},
        {{"--gust-rms-deg", "0.1", "--gust-band", "20"}, "--gust-band = 20: must be LO:HI"},
        {{"--gust-rms-deg", "0.1", "--gust-seed", "-2"}, "--gust-seed = -2: must be >= 0"},
        {{"--gust-band", "2:100"}, "--gust-band needs --gust-rms-deg"},
        {{"--tap-ns", "-0.002"}, "--tap-ns = -0.002: the tap's impulse [N s] must be > 0"},
        {{"--tap-ns", "0.002", "--tap-time", "1.5"},
         "--tap-time = 1.5: the tap [s into the record] must lie in [0, 1)"},
        {{"--tap-ns", "0.002", "--tap-time", "1"}, "--tap-time = 1: the tap"},
        {{"--tap-ns", "0.002", "--tap-chord", "1.2"},
         "--tap-chord = 1.2: the tap's chord position must lie in [0, 1]"},
        {{"--tap-time", "0.2"}, "--tap-time needs --tap-ns"},
    };
    for (const auto& [extra, message] : cases) {
        auto a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        const auto r = runCli(a);
        EXPECT_EQ(r.code, 2) << message << ": " << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    }
    // The default tap time (0.1 s) after a shorter record's end.
    auto a = base;
    a.back() = "0.05";
    a.insert(a.end(), {"--tap-ns", "0.002"});
    const auto r = runCli(a);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--tap-time = 0.1 (the default): the tap [s into the record] must lie "
                         "in [0, 0.05)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(exported("after"), before);
}
