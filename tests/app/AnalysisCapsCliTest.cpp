// The caps of the analyze commands' count and range options (docs/cli/aeroelastic.md, "Caps"):
// refused with a usage error (exit 2) naming the option, the value and the cap, before any
// work. "Before any work" is shown by an unknown specimen or a missing frame file: a command
// that built its model or read its input first would fail on that (exit 1) instead.
#include "CliRunner.h"

#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/structure/Specimen.h"

#include <QJsonArray>
#include <gtest/gtest.h>

#include <string>
#include <vector>

using clitest::runCli;
using namespace flutter;

namespace {
struct Refusal {
    std::vector<std::string> args;
    std::string message;  // the whole usage error after "flutterlab: "
};

void expectRefused(const Refusal& k) {
    const auto r = runCli(k.args);
    std::string cmd;
    for (const auto& a : k.args) cmd += a + " ";
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
    EXPECT_EQ(r.err, "flutterlab: " + k.message + "\n") << cmd;
    EXPECT_TRUE(r.out.empty()) << cmd;
}
}  // namespace

TEST(AnalysisCapsCli, CountOptionsBeyondTheirCapAreUsageErrorsBeforeAnyWork) {
    const std::vector<Refusal> cases = {
        {{"analyze", "divergence-simple", "--points", "1000000000"},
         "--points = '1000000000': must be an integer from 2 to 10001 (the cap)"},
        {{"analyze", "divergence-simple", "--points", "1e9"},
         "--points = '1e9': must be an integer from 2 to 10001 (the cap)"},
        {{"analyze", "divergence-simple", "--points", "1"},
         "--points = '1': must be an integer from 2 to 10001 (the cap)"},
        {{"analyze", "ug", "--specimen", "NO-SUCH", "--k-points", "100001"},
         "--k-points = '100001': must be an integer from 3 to 100000 (the cap)"},
        {{"analyze", "nodelines", "--specimen", "NO-SUCH", "--mode", "1", "--nx", "1002"},
         "--nx = '1002': must be an integer from 2 to 1001 (the cap)"},
        {{"analyze", "nodelines", "--specimen", "NO-SUCH", "--mode", "1", "--ny", "99999999999"},
         "--ny = '99999999999': must be an integer from 2 to 1001 (the cap)"},
        {{"analyze", "loop", "--frame", "/no/such/frame_1.csv", "--points", "100001"},
         "--points = '100001': must be an integer from 720 to 100000 (the cap)"},
        {{"analyze", "loop", "--frame", "/no/such/frame_1.csv", "--cycles", "101"},
         "--cycles = '101': must be an integer from 1 to 100 (the cap)"},
        {{"analyze", "timemarch", "--specimen", "NO-SUCH", "--velocity", "20", "--root-angle-deg",
          "1", "--duration", "1e9"},
         "--duration = 1000000000 s: more than the cap of 600 s (ten minutes, the longest tunnel "
         "run)"},
    };
    for (const auto& k : cases) expectRefused(k);
}

TEST(AnalysisCapsCli, RangesAreCountedBeforeAnyPointIsMade) {
    const std::vector<Refusal> cases = {
        // 1e300 points: before, the count wrapped in a cast and the answer was no point at all.
        {{"analyze", "divergence-simple", "--root-angles-deg", "0:1e300:1"},
         "--root-angles-deg = '0:1e300:1': gives 1e+300 points, more than the cap of 100"},
        {{"analyze", "steady", "--specimen", "NO-SUCH", "--root-angle-deg", "2", "--velocities",
          "0:1e300:1"},
         "--velocities = '0:1e300:1': gives 1e+300 points, more than the cap of 10000"},
        {{"analyze", "steady", "--specimen", "NO-SUCH", "--velocity", "20", "--root-angles-deg",
          "0:10:0.0001"},
         "--root-angles-deg = '0:10:0.0001': gives 100001 points, more than the cap of 10000"},
        {{"analyze", "static", "--specimen", "NO-SUCH", "--tip-force", "0:1e300:1"},
         "--tip-force = '0:1e300:1': gives 1e+300 points, more than the cap of 10000"},
        {{"analyze", "lco", "--specimen", "NO-SUCH", "--velocity", "20", "--twist-amplitude-deg",
          "0.1:200.1:0.1"},
         "--twist-amplitude-deg = '0.1:200.1:0.1': gives 2001 points, more than the cap of 1000"},
        {{"analyze", "flutter-boundary", "--specimen", "NO-SUCH", "--root-angles-deg", "0:1000:1"},
         "--root-angles-deg = '0:1000:1': gives 1001 points, more than the cap of 1000"},
        // A step below the resolution of the numbers gives one point over and over.
        // (1e20 + 16384 is the next double after 1e20: 8193 points, all the same number).
        {{"analyze", "steady", "--specimen", "NO-SUCH", "--root-angle-deg", "2", "--velocities",
          "1e20:100000000000000016384:2"},
         "--velocities = '1e20:100000000000000016384:2': STEP is too small to change A (the "
         "points would repeat)"},
    };
    for (const auto& k : cases) expectRefused(k);
}

TEST(AnalysisCapsCli, AtTheCapTheWorkIsDone) {
    // 10001 points of Q~ in [0, 3] for one root angle: the grid spacing is 3/10000 exactly as
    // (2-80)'s sweep is laid out (Q~_i = Q~max i/(n - 1)).
    const auto r = runCli(
        {"analyze", "divergence-simple", "--root-angles-deg", "2", "--points", "10001", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto curves = clitest::jsonObject(r.out)["curves"].toArray();
    ASSERT_EQ(curves.size(), 1);
    const auto pts = curves[0].toObject()["points"].toArray();
    ASSERT_EQ(pts.size(), 10001);
    EXPECT_DOUBLE_EQ(pts[10000].toObject()["q_tilde"].toDouble(), 3.0);
    EXPECT_DOUBLE_EQ(pts[1].toObject()["q_tilde"].toDouble(), 3.0 / 10000);
}

TEST(AnalysisCapsCli, ADurationWhoseStepCountOverflowsIsRefusedNotDiverged) {
    // Five Ritz modes step at 256 per period of the highest mode: 600 s is far more than the
    // cap of 10^7 steps, which the command knows once the model is built, before the march.
    const auto r = runCli({"analyze", "timemarch", "--specimen", "P-0290", "--modes", "5",
                           "--velocity", "20", "--root-angle-deg", "1", "--duration", "600"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--duration = 600 s: needs "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("more than the cap of 10000000; shorten it or use fewer --modes"),
              std::string::npos)
        << r.err;
    // The core refuses it too (before: the step count wrapped to one step of 1e300 s and the
    // march reported "diverged").
    const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    const aeroelastic::AeroelasticTimeSystem sys(m, 20, units::degToRad(1));
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(sys.size());
    try {
        aeroelastic::timeMarch(sys, x0, 1e300);
        ADD_FAILURE() << "a march of 1e300 s was started";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("steps, more than the cap of 10000000"),
                  std::string::npos)
            << e.what();
    }
}
