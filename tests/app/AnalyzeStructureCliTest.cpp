// `flutterlab analyze laminate|modes|static|nodelines`: keys, values against the core, exit codes.
#include "CliRunner.h"

#include "core/laminate/LaminateStiffness.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/StaticSolver.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

using clitest::runCli;
using namespace flutter;

TEST(AnalyzeStructureCli, LaminateKeysAndValues) {
    const auto r = runCli({"analyze", "laminate", "--layup", "[+15_2/0]s", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    for (const char* k : {"D", "A", "B", "thickness_m"}) EXPECT_TRUE(o.contains(k)) << k;
    const auto L = laminate::laminateStiffness(
        laminate::parseLayup("[+15_2/0]s"),
        laminate::MaterialLibrary::bundled().ply("AS4/3501-6 (flexural)"));
    EXPECT_NEAR(o["D"].toArray()[0].toArray()[2].toDouble(), L.D(0, 2), 1e-12 * L.D(0, 0));
    EXPECT_GT(o["D"].toArray()[0].toArray()[2].toDouble(), 0);
    EXPECT_NEAR(o["thickness_m"].toDouble(), 6 * 0.134e-3, 1e-15);
    EXPECT_FALSE(o["unsymmetric"].toBool());
    // UTF-8 ± through the command line
    EXPECT_EQ(runCli({"analyze", "laminate", "--layup", "[±45]s", "--json"}).code, 0);
}

TEST(AnalyzeStructureCli, LaminateBadInput) {
    auto r = runCli({"analyze", "laminate", "--layup", "[0/9x]s"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("column 5"), std::string::npos) << r.err;
    r = runCli({"analyze", "laminate", "--layup", "[0]T", "--material", "unobtainium"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("unobtainium"), std::string::npos) << r.err;
    EXPECT_EQ(runCli({"analyze", "laminate"}).code, 2);
}

TEST(AnalyzeStructureCli, ModesKeysAndValues) {
    const auto r = runCli({"analyze", "modes", "--specimen", "P-0290", "--modes", "5", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    for (const char* k : {"frequencies_hz", "beta", "torsion_g", "torsion_f", "K", "M"})
        EXPECT_TRUE(o.contains(k)) << k;
    const auto m = structure::buildStructuralModel(structure::bundledSpecimen("P-0290"),
                                                   laminate::MaterialLibrary::bundled());
    const auto v = structure::freeVibration(m);
    const QJsonArray f = o["frequencies_hz"].toArray();
    ASSERT_EQ(f.size(), 5);
    for (int k = 0; k < 5; ++k)
        EXPECT_NEAR(f[k].toDouble(), v.frequenciesHz(k), 1e-9 * v.frequenciesHz(k));
    EXPECT_NEAR(o["beta"].toDouble(), m.beta, 1e-15);
    EXPECT_EQ(o["torsion_g"].toArray().size(), 2);
    EXPECT_EQ(o["K"].toArray().size(), 5);
    EXPECT_EQ(runCli({"analyze", "modes", "--specimen", "P-0290", "--modes", "2", "--json"}).code,
              0);
    auto bad = runCli({"analyze", "modes", "--specimen", "X-9999"});
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.err.find("X-9999"), std::string::npos) << bad.err;
    bad = runCli({"analyze", "modes", "--specimen", "P-0290", "--modes", "7"});
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.err.find("modes = 7"), std::string::npos) << bad.err;
}

TEST(AnalyzeStructureCli, StaticKeysSignsAndCubic) {
    auto r = runCli({"analyze", "static", "--specimen", "P+1520", "--tip-force", "0.5", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    QJsonObject o = clitest::jsonObject(r);
    for (const char* k : {"tip_deflection_m", "tip_twist_rad", "converged", "iterations"})
        EXPECT_TRUE(o.contains(k)) << k;
    const auto m = structure::buildStructuralModel(structure::bundledSpecimen("P+1520"),
                                                   laminate::MaterialLibrary::bundled());
    const auto s = structure::solveStatic(m, {0.5, 0.0});
    EXPECT_NEAR(o["tip_deflection_m"].toDouble(), s.tipDeflection, 1e-12);
    EXPECT_NEAR(o["tip_twist_rad"].toDouble(), s.tipTwist, 1e-12);
    EXPECT_LT(o["tip_twist_rad"].toDouble(), 0);  // wash-out
    EXPECT_TRUE(o["converged"].toBool());
    EXPECT_EQ(o["reason_code"].toString(), "converged");
    // cubic stiffening needs a K22^C; the bundled specimens have none fitted
    r = runCli({"analyze", "static", "--specimen", "P+1520", "--tip-moment", "0.1", "--cubic"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("K22^C"), std::string::npos) << r.err;
    r = runCli({"analyze", "static", "--specimen", "P+1520", "--tip-moment", "0.1", "--cubic",
                "--k22c", "1e5", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const double cubicTwist = clitest::jsonObject(r)["tip_twist_rad"].toDouble();
    r = runCli({"analyze", "static", "--specimen", "P+1520", "--tip-moment", "0.1", "--json"});
    const double linearTwist = clitest::jsonObject(r)["tip_twist_rad"].toDouble();
    EXPECT_GT(cubicTwist, 0);
    EXPECT_LT(cubicTwist, linearTwist);
    // sweep
    r = runCli({"analyze", "static", "--specimen", "P-0290", "--tip-force", "0:1:0.25", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r)["sweep"].toArray().size(), 5);
    EXPECT_EQ(runCli({"analyze", "static", "--specimen", "P-0290"}).code, 2);
    EXPECT_EQ(runCli({"analyze", "static", "--specimen", "P-0290", "--tip-force", "abc"}).code, 2);
}

// A very stiff cubic term under a large moment: Newton's first step is the linear solution,
// q2 = M / K22, far beyond the cubic one, (M / K22^C)^(1/3); from there each step only takes a
// third off (the cubic's tangent overshoots by 3/2), so it needs log(q_lin / q) / log(3/2)
// steps: 43 at K22^C = 1e15, M = 1e4 N m, about 20 more at 1e21 and 1e7 (q_lin / q grows
// 10^4-fold), and the iteration limit (50, StaticOptions) comes first.
TEST(AnalyzeStructureCli, StaticIterationLimitIsMaxIterations) {
    const auto r = runCli({"analyze", "static", "--specimen", "P+1520", "--tip-moment", "1e7",
                           "--cubic", "--k22c", "1e21", "--json"});
    EXPECT_EQ(r.code, 1) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    EXPECT_FALSE(o["converged"].toBool());
    EXPECT_EQ(o["reason_code"].toString(), "max_iterations") << r.out;
    EXPECT_EQ(o["iterations"].toInt(), structure::StaticOptions{}.maxIterations);
    // Within the limit the same iteration converges.
    const QJsonObject within =
        clitest::jsonObject(runCli({"analyze", "static", "--specimen", "P+1520", "--tip-moment",
                                    "1e4", "--cubic", "--k22c", "1e15", "--json"}));
    EXPECT_TRUE(within["converged"].toBool());
    EXPECT_EQ(within["reason_code"].toString(), "converged");
    EXPECT_LT(within["iterations"].toInt(), structure::StaticOptions{}.maxIterations);
}

TEST(AnalyzeStructureCli, NodeLinesInMetres) {
    const auto r =
        runCli({"analyze", "nodelines", "--specimen", "P-0290", "--mode", "2", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const QJsonObject o = clitest::jsonObject(r);
    const QJsonArray lines = o["polylines"].toArray();
    ASSERT_EQ(lines.size(), 1);  // the uncoupled plate's 1st torsion mode: the mid-chord line
    for (const auto& pt : lines[0].toArray()) {
        const QJsonArray xy = pt.toArray();
        EXPECT_GE(xy[0].toDouble(), 0.0);
        EXPECT_LE(xy[0].toDouble(), 0.305 + 1e-12);
        EXPECT_NEAR(xy[1].toDouble(), 0.0, 1e-9);
    }
    const auto bad = runCli({"analyze", "nodelines", "--specimen", "P-0290", "--mode", "9"});
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.err.find("mode = 9"), std::string::npos) << bad.err;
}
