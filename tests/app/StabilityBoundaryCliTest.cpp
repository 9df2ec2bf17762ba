// `flutterlab analyze flutter-boundary` (the first instability and every branch per root angle)
// and `analyze onsets` (the limit-cycle lines from every Hopf onset): the JSON carries what the
// core computes, and the physics the lab reads from it holds (docs/cli/aeroelastic.md).
#include "CliRunner.h"

#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Units.h"
#include "core/structure/Specimen.h"

#include <QJsonArray>
#include <QJsonObject>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace flutter;
using clitest::runCli;

// [0₂/90]s at 10°: the first instability is the low-frequency bending-like onset (model.md §11:
// ≈ 14.1 m/s, 9.3 Hz), below the torsional branch continued from the U-g point, which stays as a
// dashed second branch. The onset's speed is the core's own first-instability search at that
// angle alone (a second route: no continuation from 0°), to the 0.01 m/s bracket.
TEST(StabilityBoundaryCli, PlateAtTenDegreesIsBendingLikeBelowTheContinuedBranch) {
    const auto r = runCli({"analyze", "flutter-boundary", "--specimen", "P-0290",
                           "--root-angles-deg", "10", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    const QJsonArray pts = o["points"].toArray();
    ASSERT_EQ(pts.size(), 1);
    const QJsonObject p = pts[0].toObject();
    EXPECT_EQ(p["kind"].toString(), "bending-like") << r.out;
    EXPECT_NEAR(p["frequency_hz"].toDouble(), 9.3, 0.3);
    const QJsonArray onsets = p["onsets"].toArray();
    ASSERT_GE(onsets.size(), 2);
    const double onset = onsets[0].toObject()["velocity_mps"].toDouble();
    EXPECT_NEAR(onset, 14.1, 0.15);

    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    const auto alone =
        aeroelastic::firstInstability(m, units::degToRad(10), aeroelastic::analyzeUg(m));
    ASSERT_TRUE(alone.first());
    EXPECT_NEAR(onset, alone.first()->velocity, 0.011);

    const QJsonArray bs = p["branches"].toArray();
    ASSERT_GE(bs.size(), 2);
    EXPECT_TRUE(bs[0].toObject()["first"].toBool());
    bool torsion = false;
    for (int i = 1; i < bs.size(); ++i) {
        const QJsonObject b = bs[i].toObject();
        EXPECT_FALSE(b["first"].toBool());
        EXPECT_GT(b["velocity_mps"].toDouble(), bs[0].toObject()["velocity_mps"].toDouble());
        if (b["kind"].toString() == "torsion-like") {
            torsion = true;
            EXPECT_GT(b["frequency_hz"].toDouble(), 25.0);  // the torsional flutter, ≈ 32 Hz
        }
    }
    EXPECT_TRUE(torsion) << r.out;
    // The continued branch at 10° is that torsion-like cycle.
    const QJsonArray cont = o["continued"].toObject()["points"].toArray();
    ASSERT_EQ(cont.size(), 1);
    EXPECT_GT(cont[0].toObject()["velocity_mps"].toDouble(), onset);
}

// Usage errors name the option and the rule; nothing is computed.
TEST(StabilityBoundaryCli, BadOptionsAreUsageErrors) {
    auto r = runCli({"analyze", "flutter-boundary", "--specimen", "P-0290", "--root-angles-deg",
                     "2", "--eigenvalues", "fast"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--eigenvalues"), std::string::npos) << r.err;
    r = runCli({"analyze", "onsets", "--specimen", "P-0290"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--root-angle-deg"), std::string::npos) << r.err;
    r = runCli({"analyze", "onsets", "--specimen", "P-0290", "--root-angle-deg", "10",
                "--twist-amplitudes-deg", "-1"});
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find("twist-amplitudes-deg"), std::string::npos) << r.err;
}

// P-0290 at 10°: a line from each Hopf onset (the bending-like one first), each starting at its
// onset (the small cycle's speed within 1% of the onset: vanishing amplitude = the linear
// onset), with its criticality stated.
TEST(StabilityBoundaryCli, OnsetsGiveALimitCycleLineFromEachHopfPoint) {
    const auto r = runCli({"analyze", "onsets", "--specimen", "P-0290", "--root-angle-deg", "10",
                           "--bending-amplitudes-m", "0.0001:0.0021:0.001",
                           "--twist-amplitudes-deg", "0.05:1.05:0.5", "--json"});
    ASSERT_LE(r.code, 1) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    const QJsonArray lines = o["lines"].toArray();
    ASSERT_GE(lines.size(), 2) << r.out;
    EXPECT_EQ(lines[0].toObject()["onset"].toObject()["kind"].toString(), "bending-like");
    EXPECT_EQ(lines[0].toObject()["amplitude"].toString(), "tip_deflection");
    for (const auto& v : lines) {
        const QJsonObject l = v.toObject();
        const QString c = l["criticality"].toString();
        EXPECT_TRUE(c == "supercritical" || c == "subcritical" || c == "undetermined")
            << c.toStdString();
        const QJsonArray pts = l["points"].toArray();
        if (pts.isEmpty()) continue;  // the start failed: its reason is the line's
        const QJsonObject p0 = pts[0].toObject();
        if (!p0["converged"].toBool()) continue;
        const double u0 = l["onset"].toObject()["velocity_mps"].toDouble();
        EXPECT_NEAR(p0["velocity_mps"].toDouble(), u0, 0.01 * u0);
    }
}

// The demo's W-0290 at 2° with the series' model options (2 modes, K22^C, 3 harmonics AFT): a
// point's top level is the stability boundary, the first instability (model.md §11) — the
// lowest onset, the same search `analyze margin` reports as the model's first instability, and
// within the 0.01 m/s bracket of the dense-eigenvalue search (a second method) — not the small
// limit cycle, whose speed and frequency stay under its branch (cycle_velocity_mps,
// cycle_frequency_hz: a 0.05° cycle sits within 0.5% in speed and 2% in frequency of its
// onset, the rule that joins a cycle to an onset, but is not the onset).
TEST(StabilityBoundaryCli, TopLevelIsTheFirstInstabilityNotTheSmallCycle) {
    const std::vector<std::string> args{
        "analyze", "flutter-boundary", "--specimen",  "W-0290", "--root-angles-deg",
        "2",       "--cubic",          "--harmonics", "3",      "--hb",
        "aft",     "--no-continued",   "--json"};
    const auto r = runCli(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject p = clitest::jsonObject(r)["points"].toArray()[0].toObject();
    const QJsonObject onset = p["onsets"].toArray()[0].toObject();
    EXPECT_EQ(p["velocity_mps"].toDouble(), onset["velocity_mps"].toDouble());
    EXPECT_EQ(p["frequency_hz"].toDouble(), onset["frequency_hz"].toDouble());
    EXPECT_EQ(p["kind"].toString(), "torsion-like");

    auto denseArgs = args;
    denseArgs.insert(denseArgs.end() - 1, {"--eigenvalues", "dense"});
    const auto d = runCli(denseArgs);
    ASSERT_EQ(d.code, 0) << d.err;
    const QJsonObject dense = clitest::jsonObject(d)["points"].toArray()[0].toObject();
    EXPECT_NEAR(p["velocity_mps"].toDouble(), dense["velocity_mps"].toDouble(), 0.01);

    const auto m =
        runCli({"analyze", "margin", "--db", FLUTTERLAB_TEST_DEMO_DB, "--specimen", "W-0290",
                "--series", "SIMULATED W-0290 turbulence root angle 2 deg", "--json"});
    ASSERT_EQ(m.code, 0) << m.err;
    const QJsonObject model = clitest::jsonObject(m)["model_first_instability"].toObject();
    EXPECT_EQ(p["velocity_mps"].toDouble(), model["velocity_mps"].toDouble());
    EXPECT_EQ(p["frequency_hz"].toDouble(), model["frequency_hz"].toDouble());

    const QJsonObject b = p["branches"].toArray()[0].toObject();
    ASSERT_TRUE(b["first"].toBool());
    EXPECT_EQ(b["onset"].toInt(-1), 0);
    ASSERT_TRUE(b["cycle_velocity_mps"].isDouble()) << r.out;
    EXPECT_EQ(b["cycle_velocity_mps"].toDouble(), b["velocity_mps"].toDouble());
    EXPECT_EQ(b["cycle_frequency_hz"].toDouble(), b["frequency_hz"].toDouble());
    const double u = p["velocity_mps"].toDouble(), f = p["frequency_hz"].toDouble();
    EXPECT_NEAR(b["cycle_velocity_mps"].toDouble(), u, 5e-3 * u);
    EXPECT_NEAR(b["cycle_frequency_hz"].toDouble(), f, 0.02 * f);
    EXPECT_NE(b["cycle_frequency_hz"].toDouble(), f) << "the cycle is not the onset";
}
