// `analyze lco` and `analyze flutter-boundary` with --harmonics H and --hb thesis|aft: every tip
// harmonic in the JSON, values equal to the core's, today's keys and numbers kept in thesis
// mode, bad settings named.
#include "CliRunner.h"

#include "core/aeroelastic/LcoContinuation.h"
#include "core/common/Units.h"

#include <QJsonArray>
#include <QJsonObject>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using clitest::runCli;
using namespace flutter;

TEST(HarmonicBalanceCli, LcoWithThreeAftHarmonicsGivesEveryHarmonicAsTheCore) {
    const auto r =
        runCli({"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "6",
                "--twist-amplitude-deg", "1:2:1", "--harmonics", "3", "--hb", "aft", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_EQ(o["hb"].toObject()["method"].toString(), "aft");
    EXPECT_EQ(o["hb"].toObject()["harmonics"].toInt(), 3);
    EXPECT_EQ(o["hb"].toObject()["samples"].toInt(), 32);
    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    aeroelastic::FlutterBoundaryOptions fo;
    fo.hb.harmonics = 3;
    fo.hb.method = aeroelastic::HbMethod::Aft;
    const auto core = aeroelastic::lcoLine(
        m, aeroelastic::AmplitudeParameter::TipTwist, aeroelastic::LcoLine::ConstantRootAngle,
        units::degToRad(6), {units::degToRad(1), units::degToRad(2)}, fo);
    ASSERT_TRUE(core.status.converged) << core.status.reason;
    const QJsonArray pts = o["points"].toArray();
    ASSERT_EQ(pts.size(), 2);
    const QJsonObject p = pts[1].toObject();
    const auto& c = core.points[1];
    EXPECT_NEAR(p["velocity_mps"].toDouble(), c.state.velocity, 1e-9 * c.state.velocity);
    const QJsonObject tw = p["tip_twist_rad"].toObject();
    for (const char* k : {"mean", "sin", "cos", "harmonics"}) EXPECT_TRUE(tw.contains(k)) << k;
    const QJsonArray h = tw["harmonics"].toArray();
    ASSERT_EQ(h.size(), 3);
    EXPECT_NEAR(h[0].toObject()["sin"].toDouble(), units::degToRad(2), 1e-12);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(h[i].toObject()["sin"].toDouble(), c.tipTwistHarmonics[size_t(i)].sin, 1e-12);
        EXPECT_NEAR(h[i].toObject()["cos"].toDouble(), c.tipTwistHarmonics[size_t(i)].cos, 1e-12);
    }
    EXPECT_EQ(p["tip_deflection_m"].toObject()["harmonics"].toArray().size(), 3);
    EXPECT_EQ(p["state"].toObject()["q_higher"].toArray().size(), 2);
}

// Thesis mode (the default) keeps today's keys and numbers: one harmonic, equal to sin/cos.
TEST(HarmonicBalanceCli, ThesisModeKeepsTodaysKeys) {
    const auto r = runCli({"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "6",
                           "--twist-amplitude-deg", "1:2:1", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_EQ(o["hb"].toObject()["method"].toString(), "thesis");
    const QJsonObject tw = o["points"].toArray()[1].toObject()["tip_twist_rad"].toObject();
    const QJsonArray h = tw["harmonics"].toArray();
    ASSERT_EQ(h.size(), 1);
    EXPECT_EQ(h[0].toObject()["sin"].toDouble(), tw["sin"].toDouble());
    EXPECT_EQ(h[0].toObject()["cos"].toDouble(), tw["cos"].toDouble());
}

TEST(HarmonicBalanceCli, BadSettingsAreNamed) {
    struct Case {
        std::vector<std::string> extra;
        std::string field;
    };
    const std::vector<Case> cases{
        {{"--harmonics", "3"}, "harmonics"},  // thesis needs H = 1
        {{"--harmonics", "8", "--hb", "aft"}, "harmonics"},
        {{"--harmonics", "0", "--hb", "aft"}, "harmonics"},
        {{"--hb", "fft"}, "hb"},
        {{"--hb", "aft", "--harmonics", "3", "--hb-samples", "12"}, "samples"},
        {{"--hb-samples", "64"}, "hb-samples"}};
    for (const char* cmd : {"lco", "flutter-boundary"}) {
        for (const auto& c : cases) {
            std::vector<std::string> args{"analyze", cmd, "--specimen", "P-0290"};
            if (std::string(cmd) == "lco")
                args.insert(args.end(), {"--root-angle-deg", "6", "--twist-amplitude-deg", "1"});
            else
                args.insert(args.end(), {"--root-angles-deg", "0:2:1"});
            args.insert(args.end(), c.extra.begin(), c.extra.end());
            const auto r = runCli(args);
            EXPECT_EQ(r.code, 1) << cmd << " " << c.field << ": " << r.err;
            EXPECT_NE(r.err.find(c.field), std::string::npos) << r.err;
        }
    }
}

// The boundary with two AFT harmonics runs and reports its settings.
TEST(HarmonicBalanceCli, FlutterBoundaryAcceptsTheSettings) {
    const auto r =
        runCli({"analyze", "flutter-boundary", "--specimen", "P-0290", "--root-angles-deg", "0:2:1",
                "--harmonics", "2", "--hb", "aft", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_EQ(o["hb"].toObject()["harmonics"].toInt(), 2);
    EXPECT_TRUE(o["continued"].toObject()["converged"].toBool());
}
