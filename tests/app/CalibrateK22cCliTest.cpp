// flutterlab calibrate stores the fitted K22^C with the specimen (docs/cli/acquisition.md,
// docs/calibration.md §7): value, standard error, the static tests, the modes; `--cubic` of the
// analyses then uses it; --keep-k22c and a test set without a couple test leave it unchanged.
#include "CliRunner.h"

#include <QJsonArray>
#include <QJsonObject>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using clitest::runCli;
using clitest::TempDb;

namespace {
const std::string kRes = std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/";

// K22^C the structural model uses with --cubic (analyze static reports it).
double cubicInUse(const TempDb& d) {
    const auto r = runCli({"analyze", "static", "--db", d.path, "--specimen", "W-0290",
                           "--tip-moment", "0.01", "--cubic", "--json"});
    EXPECT_EQ(r.code, 0) << r.err;
    return clitest::jsonObject(r.out)["cubic_k22c"].toDouble();
}
}  // namespace

TEST(CalibrateK22cCli, FittedK22cIsStoredWithTheSpecimenAndUsedByCubic) {
    TempDb d("k22c");
    ASSERT_EQ(runCli({"import", "materials", "--db", d.path, kRes + "materials.csv"}).code, 0);
    ASSERT_EQ(runCli({"import", "specimens", "--db", d.path, kRes + "specimens.csv"}).code, 0);
    // No K22^C yet: --cubic says so and names the field.
    auto r = runCli({"analyze", "static", "--db", d.path, "--specimen", "W-0290", "--tip-moment",
                     "0.01", "--cubic", "--json"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("K22^C"), std::string::npos) << r.err;

    auto s = clitest::jsonObject(
        runCli({"simulate", "static", "--db", d.path, "--specimen", "W-0290", "--json"}).out);
    const std::string force = std::to_string(static_cast<long long>(s["force_test_id"].toDouble())),
                      moment =
                          std::to_string(static_cast<long long>(s["moment_test_id"].toDouble()));
    const double kRig = s["rig_cubic_torsion_n_per_m3"].toDouble();

    // --keep-k22c: fitted and printed, not stored. The fits here use 5 modes, the basis of the
    // rig's reported K22^C and of analyze static's model.
    r = runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test", force,
                "--static-test", moment, "--modes", "5", "--keep-k22c", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(clitest::jsonObject(r.out)["stiffness"].toObject()["stored"].toBool());
    EXPECT_EQ(runCli({"analyze", "static", "--db", d.path, "--specimen", "W-0290", "--tip-moment",
                      "0.01", "--cubic", "--json"})
                  .code,
              1);

    // Stored: the value --cubic uses is the fit's, which lies within 3 SE of the rig's truth.
    r = runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test", force,
                "--static-test", moment, "--modes", "5", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto st = clitest::jsonObject(r.out)["stiffness"].toObject();
    EXPECT_TRUE(st["stored"].toBool());
    const double fitted = st["cubic_torsion_n_per_m3"].toDouble(),
                 se = st["cubic_torsion_std_error"].toDouble();
    EXPECT_NEAR(fitted, kRig, 3 * se);
    EXPECT_LT(se, 0.1 * kRig);
    EXPECT_EQ(cubicInUse(d), fitted);
    // A force test alone does not set K22^C: the stored one stays.
    r = runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test", force,
                "--modes", "5", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto c = clitest::jsonObject(r.out);
    EXPECT_FALSE(c["stiffness"].toObject()["stored"].toBool());
    EXPECT_NE(c["stiffness_note"].toString().indexOf("no couple (moment) test"), -1);
    EXPECT_EQ(cubicInUse(d), fitted);
    // The default fit is in 2 modes (the aeroelastic analyses'): a 5-mode analysis refuses it,
    // naming both bases, and a 2-mode one uses it.
    r = runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test", force,
                "--static-test", moment, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const double twoMode =
        clitest::jsonObject(r.out)["stiffness"].toObject()["cubic_torsion_n_per_m3"].toDouble();
    r = runCli({"analyze", "static", "--db", d.path, "--specimen", "W-0290", "--tip-moment", "0.01",
                "--cubic", "--json"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("was fitted in a 2-mode model and this model has 5 modes"),
              std::string::npos)
        << r.err;
    r = runCli({"analyze", "static", "--db", d.path, "--specimen", "W-0290", "--tip-moment", "0.01",
                "--cubic", "--modes", "2", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["cubic_k22c"].toDouble(), twoMode);
    // The same wing's K22^C is about half as large in 2 modes (docs/calibration.md §7).
    EXPECT_NEAR(twoMode / fitted, 0.5, 0.1);
}

// simulate series --model-options: stored with the series (what the GUI and the report predict it
// with); not a JSON object: refused naming the field, no series written.
TEST(CalibrateK22cCli, SimulatedSeriesKeepsItsModelOptions) {
    TempDb d("k22c-series");
    ASSERT_EQ(runCli({"import", "materials", "--db", d.path, kRes + "materials.csv"}).code, 0);
    ASSERT_EQ(runCli({"import", "specimens", "--db", d.path, kRes + "specimens.csv"}).code, 0);
    const std::vector<std::string> base{"simulate",   "series", "--db",         d.path,
                                        "--specimen", "W-0290", "--velocities", "20",
                                        "--duration", "0.2",    "--settle",     "0.1"};
    auto bad = base;
    bad.insert(bad.end(), {"--name", "bad", "--model-options", "[1]"});
    auto r = runCli(bad);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("model options"), std::string::npos) << r.err;
    auto good = base;
    good.insert(good.end(), {"--name", "good", "--gauss", "6", "--model-options",
                             R"({"cubic_stiffening":true,"modes":2})", "--json"});
    r = runCli(good);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string out = d.path + "-export";
    ASSERT_EQ(runCli({"db", "export", "--db", d.path, "--out", out}).code, 0);
    const std::string runs = clitest::slurp(out + "/runs.csv");
    EXPECT_NE(runs.find("cubic_stiffening"), std::string::npos) << runs.substr(0, 400);
    EXPECT_EQ(runs.find(",bad,"), std::string::npos);
    std::system(("rm -rf '" + out + "'").c_str());
}
