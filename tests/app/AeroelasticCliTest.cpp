// `flutterlab analyze ug|steady|lco|flutter-boundary|timemarch|divergence-simple`: keys, values
// against the core, exit codes.
#include "CliRunner.h"

#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/SimplifiedDivergence.h"
#include "core/aeroelastic/UgFlutter.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

using clitest::runCli;
using namespace flutter;

TEST(AeroelasticCli, UgKeysAndValuesAgreeWithTheCore) {
    const auto r = runCli({"analyze", "ug", "--specimen", "P-0290", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    const auto core = aeroelastic::analyzeUg(m);
    ASSERT_FALSE(core.flutter.empty());
    const QJsonArray fl = o["flutter"].toArray();
    ASSERT_EQ(fl.size(), int(core.flutter.size()));
    const QJsonObject f = fl[0].toObject();
    for (const char* k : {"velocity_mps", "frequency_hz", "k", "branch"})
        EXPECT_TRUE(f.contains(k)) << k;
    EXPECT_NEAR(f["velocity_mps"].toDouble(), core.flutter[0].velocity,
                1e-9 * core.flutter[0].velocity);
    EXPECT_NEAR(f["frequency_hz"].toDouble(), core.flutter[0].frequencyHz,
                1e-9 * core.flutter[0].frequencyHz);
    EXPECT_NEAR(o["divergence_mps"].toDouble(), *core.divergenceVelocity,
                1e-9 * *core.divergenceVelocity);
    EXPECT_EQ(o["branches"].toArray().size(), 2);
    // Wash-out: divergence null.
    const QJsonObject w =
        clitest::jsonObject(runCli({"analyze", "ug", "--specimen", "P+1520", "--json"}));
    EXPECT_TRUE(w["divergence_mps"].isNull());
}

TEST(AeroelasticCli, BadInputIsAnErrorNamingTheField) {
    auto r = runCli(
        {"analyze", "steady", "--specimen", "P-0290", "--velocity", "-3", "--root-angle-deg", "2"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("velocity"), std::string::npos) << r.err;
    r = runCli({"analyze", "steady", "--specimen", "P-0290", "--velocity", "10", "--root-angle-deg",
                "95"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("90"), std::string::npos) << r.err;
    r = runCli({"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "2",
                "--twist-amplitude-deg", "0"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("amplitude"), std::string::npos) << r.err;
    r = runCli({"analyze", "ug", "--specimen", "P-0290", "--modes", "6"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("modes"), std::string::npos) << r.err;
    r = runCli({"analyze", "ug", "--specimen", "X-0000"});
    EXPECT_EQ(r.code, 1);
    r = runCli({"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "2"});
    EXPECT_EQ(r.code, 2) << r.err;  // usage: no amplitude
}

// Issue 5's bad-input rules on every command that takes the input (the test above covers
// steady's velocity and root angle, lco's twist amplitude, ug's --modes 6): each is exit 1 with
// an InputError naming the field.
TEST(AeroelasticCli, BadInputRulesOnEveryCommand) {
    struct Case {
        std::vector<std::string> args;
        std::string field;
    };
    const std::vector<Case> cases{
        {{"analyze", "ug", "--specimen", "P-0290", "--modes", "0"}, "modes"},
        {{"analyze", "lco", "--specimen", "P-0290", "--modes", "6", "--root-angle-deg", "2",
          "--twist-amplitude-deg", "1"},
         "modes"},
        {{"analyze", "lco", "--specimen", "P-0290", "--velocity", "-5", "--twist-amplitude-deg",
          "1"},
         "velocity"},
        {{"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "90",
          "--twist-amplitude-deg", "1"},
         "root-angle-deg"},
        {{"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "-90",
          "--twist-amplitude-deg", "1"},
         "root-angle-deg"},
        {{"analyze", "lco", "--specimen", "P-1520", "--root-angle-deg", "1",
          "--bending-amplitude-m", "0", "--start", "onset"},
         "amplitude"},
        {{"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "2",
          "--twist-amplitude-deg", "0:2:1"},
         "amplitude"},
        {{"analyze", "flutter-boundary", "--specimen", "P-0290", "--root-angles-deg", "0:90:10"},
         "root-angles-deg"},
        {{"analyze", "steady", "--specimen", "P-0290", "--velocity", "10", "--root-angles-deg",
          "-90:0:10"},
         "root-angles-deg"},
        {{"analyze", "timemarch", "--specimen", "P-0290", "--velocity", "-1", "--root-angle-deg",
          "2", "--duration", "0.01"},
         "velocity"},
        {{"analyze", "timemarch", "--specimen", "P-0290", "--velocity", "10", "--root-angle-deg",
          "90", "--duration", "0.01"},
         "root-angle-deg"},
        {{"analyze", "timemarch", "--specimen", "P-0290", "--modes", "0", "--velocity", "10",
          "--root-angle-deg", "2", "--duration", "0.01"},
         "modes"},
    };
    for (const auto& c : cases) {
        const auto r = runCli(c.args);
        std::string line;
        for (const auto& a : c.args) line += a + " ";
        EXPECT_EQ(r.code, 1) << line << "\n" << r.err;
        EXPECT_NE(r.err.find(c.field), std::string::npos) << line << "\n" << r.err;
    }
}

TEST(AeroelasticCli, SteadyLineAndLcoPoint) {
    auto r = runCli({"analyze", "steady", "--specimen", "W-0290", "--velocity", "15",
                     "--root-angles-deg", "0:12:4", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonArray pts = clitest::jsonObject(r)["points"].toArray();
    ASSERT_EQ(pts.size(), 4);
    for (const auto& p : pts) {
        EXPECT_TRUE(p.toObject()["converged"].toBool());
        EXPECT_TRUE(p.toObject().contains("tip_twist_rad"));
    }
    EXPECT_GT(pts[3].toObject()["tip_deflection_m"].toDouble(),
              pts[1].toObject()["tip_deflection_m"].toDouble());
    r = runCli({"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "0",
                "--twist-amplitude-deg", "0.05", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject p = clitest::jsonObject(r)["points"].toArray()[0].toObject();
    for (const char* k : {"velocity_mps", "root_angle_deg", "frequency_hz", "k", "tip_deflection_m",
                          "tip_twist_rad", "converged"})
        EXPECT_TRUE(p.contains(k)) << k;
    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    const auto ug = aeroelastic::analyzeUg(m);
    EXPECT_NEAR(p["velocity_mps"].toDouble(), ug.flutter[0].velocity,
                0.005 * ug.flutter[0].velocity);
    EXPECT_NEAR(p["tip_twist_rad"].toObject()["sin"].toDouble(), 0.05 * M_PI / 180, 1e-12);
    // time marching from it (short) as CSV
    const std::string file = "/tmp/flutterlab_lco_" + std::to_string(getpid()) + ".json";
    std::ofstream(file) << r.out;
    const auto t = runCli({"analyze", "timemarch", "--specimen", "P-0290", "--initial", file,
                           "--duration", "0.05", "--csv"});
    std::remove(file.c_str());
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_EQ(t.out.rfind("time_s,tip_deflection_m,tip_twist_rad\n", 0), 0u);
    EXPECT_GT(std::count(t.out.begin(), t.out.end(), '\n'), 100);
}

// As a user runs it: the W-1520 bending cycle from the steady-branch onset converges (the start
// needs the amplitude homotopy, which the JSON "start" reports) and equals the core's.
TEST(AeroelasticCli, WashInWingLcoFromTheOnset) {
    const auto r = runCli({"analyze", "lco", "--specimen", "W-1520", "--root-angle-deg", "1",
                           "--bending-amplitude-m", "1e-4", "--start", "onset", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_TRUE(o["converged"].toBool());
    EXPECT_NE(o["start"].toString().toStdString().find("amplitude homotopy"), std::string::npos)
        << r.out;
    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("W-1520"), {});
    aeroelastic::FlutterBoundaryOptions fo;
    fo.start = aeroelastic::LcoStart::SteadyOnset;
    const auto core =
        aeroelastic::lcoLine(m, aeroelastic::AmplitudeParameter::TipDeflection,
                             aeroelastic::LcoLine::ConstantRootAngle, M_PI / 180, {1e-4}, fo);
    ASSERT_TRUE(core.status.converged);
    const QJsonObject p = o["points"].toArray()[0].toObject();
    EXPECT_NEAR(p["velocity_mps"].toDouble(), core.points[0].state.velocity,
                1e-9 * core.points[0].state.velocity);
    EXPECT_NEAR(p["frequency_hz"].toDouble(), core.points[0].frequencyHz,
                1e-9 * core.points[0].frequencyHz);
}

TEST(AeroelasticCli, NonConvergenceIsExitOneWithTheReason) {
    // The flutter boundary (27 m/s at zero root angle, falling) never reaches 200 m/s: the
    // constant-velocity line cannot start.
    const auto r = runCli({"analyze", "lco", "--specimen", "P-0290", "--velocity", "200",
                           "--twist-amplitude-deg", "1"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
}

TEST(AeroelasticCli, FlutterBoundaryAndFigure5) {
    auto r = runCli({"analyze", "flutter-boundary", "--specimen", "P-0290", "--root-angles-deg",
                     "0:2:1", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonArray pts = clitest::jsonObject(r)["points"].toArray();
    ASSERT_EQ(pts.size(), 3);
    for (const char* k : {"root_angle_deg", "velocity_mps", "frequency_hz"})
        EXPECT_TRUE(pts[0].toObject().contains(k)) << k;
    EXPECT_LT(pts[2].toObject()["velocity_mps"].toDouble(),
              pts[0].toObject()["velocity_mps"].toDouble());
    r = runCli(
        {"analyze", "divergence-simple", "--root-angles-deg", "0:2:2", "--points", "5", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonArray cs = clitest::jsonObject(r)["curves"].toArray();
    ASSERT_EQ(cs.size(), 2);
    const QJsonArray last =
        cs[0].toObject()["points"].toArray()[4].toObject()["roots"].toArray();  // Q~ = 3, α_R = 0
    EXPECT_EQ(last.size(), 3);
    const auto core = aeroelastic::simplifiedDivergenceRoots(3.0, 0.0, 8 * M_PI / 180);
    EXPECT_NEAR(last[2].toObject()["tip_twist_rad"].toDouble(), core[2].q2, 1e-12);
}
