// `flutterlab analyze ug|steady|lco|flutter-boundary|timemarch|divergence-simple`: keys, values
// against the core, exit codes.
#include "CliRunner.h"

#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/SimplifiedDivergence.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Units.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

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
    EXPECT_EQ(o["reason_code"].toString(), "converged");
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

// The aeroelastic commands' bad-input rules (velocity > 0, |root angle| < 90 deg, amplitude
// non-zero, 1..5 modes) on every command that takes the input (the test above covers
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
        EXPECT_EQ(p.toObject()["reason_code"].toString(), "converged");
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
    EXPECT_EQ(p["reason_code"].toString(), "converged");
    EXPECT_EQ(clitest::jsonObject(r)["reason_code"].toString(), "converged");
    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    const auto ug = aeroelastic::analyzeUg(m);
    EXPECT_NEAR(p["velocity_mps"].toDouble(), ug.flutter[0].velocity,
                0.005 * ug.flutter[0].velocity);
    EXPECT_NEAR(p["tip_twist_rad"].toObject()["sin"].toDouble(), units::degToRad(0.05), 1e-12);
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
    const auto core = aeroelastic::lcoLine(m, aeroelastic::AmplitudeParameter::TipDeflection,
                                           aeroelastic::LcoLine::ConstantRootAngle,
                                           units::degToRad(1), {1e-4}, fo);
    ASSERT_TRUE(core.status.converged);
    const QJsonObject p = o["points"].toArray()[0].toObject();
    EXPECT_NEAR(p["velocity_mps"].toDouble(), core.points[0].state.velocity,
                1e-9 * core.points[0].state.velocity);
    EXPECT_NEAR(p["frequency_hz"].toDouble(), core.points[0].frequencyHz,
                1e-9 * core.points[0].frequencyHz);
}

TEST(AeroelasticCli, NonConvergenceIsExitOneWithTheReason) {
    // The flutter boundary (27 m/s at zero root angle, falling) never reaches 200 m/s: the
    // constant-velocity line cannot start, for want of a solution (not of iterations).
    const auto r = runCli({"analyze", "lco", "--specimen", "P-0290", "--velocity", "200",
                           "--twist-amplitude-deg", "1", "--json"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_FALSE(o["converged"].toBool());
    EXPECT_EQ(o["reason_code"].toString(), "no_solution") << r.out;
    EXPECT_TRUE(o["points"].toArray().isEmpty());
}

// One Ritz mode (1st bending) has nothing to couple with: no U-g branch crosses g = 0, and no
// torsion to diverge. The sweep finds no solution, which is an answer (exit 0), not a failure;
// the stability boundary finds no instability of the steady branch at any root angle (exit 1,
// each point with no speed and its own code).
TEST(AeroelasticCli, OneModeHasNoFlutterCrossing) {
    auto r = runCli({"analyze", "ug", "--specimen", "P-0290", "--modes", "1", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    QJsonObject o = clitest::jsonObject(r);
    EXPECT_TRUE(o["flutter"].toArray().isEmpty());
    EXPECT_TRUE(o["divergence_mps"].isNull());
    EXPECT_EQ(o["reason_code"].toString(), "no_solution") << r.out;
    r = runCli({"analyze", "flutter-boundary", "--specimen", "P-0290", "--modes", "1",
                "--root-angles-deg", "0:1:1", "--json"});
    EXPECT_EQ(r.code, 1) << r.err;
    o = clitest::jsonObject(r);
    EXPECT_FALSE(o["converged"].toBool());
    EXPECT_EQ(o["reason_code"].toString(), "no_solution") << r.out;
    const QJsonArray pts = o["points"].toArray();
    ASSERT_EQ(pts.size(), 2);
    for (const auto& v : pts) {
        EXPECT_TRUE(v.toObject()["velocity_mps"].isNull());
        EXPECT_TRUE(v.toObject()["branches"].toArray().isEmpty());
        EXPECT_EQ(v.toObject()["reason_code"].toString(), "no_solution");
    }
    EXPECT_EQ(o["continued"].toObject()["reason_code"].toString(), "no_solution");
}

// P-1520 (wash-in) diverges statically far below its U-g flutter speed. The continued
// harmonic-balance branch cannot start there (no steady branch connected to rest at the U-g
// flutter speed: `continued` stops where it starts), but the first instability exists at every
// root angle: at 0° the divergence (the U-g divergence speed, the same real root), above it the
// low-frequency bending-like onset, lower than the divergence.
TEST(AeroelasticCli, WashInBoundaryIsDivergenceThenBendingFlutter) {
    const QJsonObject ug =
        clitest::jsonObject(runCli({"analyze", "ug", "--specimen", "P-1520", "--json"}));
    ASSERT_FALSE(ug["divergence_mps"].isNull());
    const double uD = ug["divergence_mps"].toDouble();
    EXPECT_LT(uD, ug["flutter"].toArray()[0].toObject()["velocity_mps"].toDouble());
    const auto r = runCli({"analyze", "flutter-boundary", "--specimen", "P-1520",
                           "--root-angles-deg", "0:2:1", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_EQ(o["reason_code"].toString(), "converged") << r.out;
    const QJsonObject continued = o["continued"].toObject();
    EXPECT_FALSE(continued["converged"].toBool());
    EXPECT_EQ(continued["reason_code"].toString(), "wrong_branch") << r.out;
    const QJsonArray pts = o["points"].toArray();
    ASSERT_EQ(pts.size(), 3);
    const QJsonObject p0 = pts[0].toObject();
    EXPECT_EQ(p0["kind"].toString(), "divergence");
    EXPECT_NEAR(p0["velocity_mps"].toDouble(), uD, 5e-3 * uD);  // model.md §11 at θ_R = 0
    for (int i = 1; i < 3; ++i) {
        const QJsonObject pi = pts[i].toObject();
        EXPECT_EQ(pi["kind"].toString(), "bending-like") << i;
        EXPECT_LT(pi["velocity_mps"].toDouble(), uD) << i;
        // Low frequency: below the in-vacuo first torsion (51.4 Hz), near the first bending.
        EXPECT_LT(pi["frequency_hz"].toDouble(), 20.0) << i;
        const QJsonArray bs = pi["branches"].toArray();
        ASSERT_FALSE(bs.isEmpty());
        EXPECT_TRUE(bs[0].toObject()["first"].toBool());
        for (int j = 1; j < bs.size(); ++j) EXPECT_FALSE(bs[j].toObject()["first"].toBool());
    }
}

// A constant-root-angle line whose larger amplitudes (tip deflections of half and all of the
// 0.305 m span) the harmonic balance cannot reach: the line is partial, each point has its own
// code, converged exactly where it says so.
TEST(AeroelasticCli, LcoLineWithFailedPointsIsPartial) {
    const auto r = runCli({"analyze", "lco", "--specimen", "P-0290", "--root-angle-deg", "0",
                           "--bending-amplitude-m", "0.001:0.301:0.15", "--json"});
    EXPECT_EQ(r.code, 1) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_FALSE(o["converged"].toBool());
    EXPECT_EQ(o["reason_code"].toString(), "partial") << r.out;
    const QJsonArray pts = o["points"].toArray();
    ASSERT_EQ(pts.size(), 3);
    EXPECT_TRUE(pts[0].toObject()["converged"].toBool());
    int failed = 0;
    for (const auto& v : pts) {
        const QJsonObject p = v.toObject();
        const std::string code = p["reason_code"].toString().toStdString();
        if (p["converged"].toBool()) {
            EXPECT_EQ(code, "converged");
            continue;
        }
        ++failed;
        // What a Newton iteration stops on short of convergence (core/numerics/SolverStatus.h).
        const std::vector<std::string> newtonStops{"max_iterations", "singular_jacobian",
                                                   "no_descent", "diverged", "wrong_branch"};
        EXPECT_NE(std::find(newtonStops.begin(), newtonStops.end(), code), newtonStops.end())
            << code;
    }
    EXPECT_GE(failed, 1);
}

// 100 m/s is more than three times P-0290's divergence speed (27.8 m/s) and above its flutter
// speed: the linearised system grows without bound and the march leaves the finite numbers
// well before the end (exit 1).
TEST(AeroelasticCli, TimeMarchThatBlowsUpIsDiverged) {
    const auto r = runCli({"analyze", "timemarch", "--specimen", "P-0290", "--velocity", "100",
                           "--root-angle-deg", "2", "--duration", "0.2", "--json"});
    EXPECT_EQ(r.code, 1) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_FALSE(o["converged"].toBool());
    EXPECT_EQ(o["reason_code"].toString(), "diverged") << r.out;
    const QJsonArray t = o["time_s"].toArray();
    ASSERT_FALSE(t.isEmpty());
    EXPECT_LT(t.last().toDouble(), 0.2);
    // A march that stays finite to the end converges.
    const auto ok = runCli({"analyze", "timemarch", "--specimen", "P-0290", "--velocity", "20",
                            "--root-angle-deg", "2", "--duration", "0.05", "--json"});
    ASSERT_EQ(ok.code, 0) << ok.err;
    EXPECT_EQ(clitest::jsonObject(ok)["reason_code"].toString(), "converged");
}

// Just past P-0290's divergence speed (27.8 m/s) at 5 deg the steady Newton iteration from the
// branch continued from rest runs out of iterations: the point says so with its code, as the
// core does, and the command exits 1.
TEST(AeroelasticCli, SteadyPointThatFailsCarriesItsCode) {
    const auto r = runCli({"analyze", "steady", "--specimen", "P-0290", "--velocity", "30",
                           "--root-angle-deg", "5", "--json"});
    EXPECT_EQ(r.code, 1) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_FALSE(o["converged"].toBool());
    const QJsonArray pts = o["points"].toArray();
    ASSERT_EQ(pts.size(), 1);
    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    const auto core = aeroelastic::steadyOverRootAngle(m, 30, {units::degToRad(5)});
    ASSERT_EQ(core.size(), 1u);
    ASSERT_FALSE(core[0].status.converged);
    EXPECT_FALSE(pts[0].toObject()["converged"].toBool());
    EXPECT_EQ(pts[0].toObject()["reason_code"].toString().toStdString(),
              toString(core[0].status.code));
    EXPECT_EQ(pts[0].toObject()["reason_code"].toString(), "max_iterations");
}

TEST(AeroelasticCli, FlutterBoundaryAndFigure5) {
    auto r = runCli({"analyze", "flutter-boundary", "--specimen", "P-0290", "--root-angles-deg",
                     "0:2:1", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r)["reason_code"].toString(), "converged");
    const QJsonArray pts = clitest::jsonObject(r)["points"].toArray();
    ASSERT_EQ(pts.size(), 3);
    for (const char* k : {"root_angle_deg", "velocity_mps", "frequency_hz", "kind", "origin",
                          "onsets", "branches", "reason_code"})
        EXPECT_TRUE(pts[0].toObject().contains(k)) << k;
    EXPECT_LT(pts[2].toObject()["velocity_mps"].toDouble(),
              pts[0].toObject()["velocity_mps"].toDouble());
    // At 2° the first instability is the torsional flutter the continued branch describes
    // (the same cycle: one branch, "onset, continued"), equal to within 0.5%.
    const QJsonArray cont = clitest::jsonObject(r)["continued"].toObject()["points"].toArray();
    ASSERT_EQ(cont.size(), 3);
    const double uc = cont[2].toObject()["velocity_mps"].toDouble();
    EXPECT_NEAR(pts[2].toObject()["velocity_mps"].toDouble(), uc, 5e-3 * uc);
    EXPECT_EQ(pts[2].toObject()["kind"].toString(), "torsion-like");
    EXPECT_EQ(pts[2].toObject()["origin"].toString(), "onset, continued");
    r = runCli(
        {"analyze", "divergence-simple", "--root-angles-deg", "0:2:2", "--points", "5", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonArray cs = clitest::jsonObject(r)["curves"].toArray();
    ASSERT_EQ(cs.size(), 2);
    const QJsonArray last =
        cs[0].toObject()["points"].toArray()[4].toObject()["roots"].toArray();  // Q~ = 3, α_R = 0
    EXPECT_EQ(last.size(), 3);
    const auto core = aeroelastic::simplifiedDivergenceRoots(3.0, 0.0, units::degToRad(8));
    EXPECT_NEAR(last[2].toObject()["tip_twist_rad"].toDouble(), core[2].q2, 1e-12);
}
