#include "CliRunner.h"
#include "TestPaths.h"

#include "core/aero/FrameLoop.h"
#include "core/aero/StallFourier.h"
#include "core/common/Units.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

#include <cstdio>

using clitest::runCli;
using namespace flutter::aero;

namespace {
std::string frame(const char* n) { return testpaths::framePath(n); }
}  // namespace

TEST(AeroCli, FourierMatchesTheCoreClosedForms) {
    auto r = runCli({"analyze", "fourier", "--curve", "appendix-c-wing", "--alpha0-deg", "15",
                     "--alphav-deg", "10", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto o = clitest::jsonObject(r.out);
    const auto h = phaseHarmonics(stallPieces(appendixCWing().lift), flutter::units::degToRad(15),
                                  flutter::units::degToRad(10));
    EXPECT_NEAR(o["lift_deviation"].toObject()["mean"].toDouble(), h.mean, 1e-14);
    EXPECT_NEAR(o["lift_deviation"].toObject()["first"].toDouble(), h.first, 1e-14);
    EXPECT_NEAR(o["lift_deviation"].toObject()["second"].toDouble(), h.second, 1e-14);
    for (const char* k : {"moment_deviation", "profile_drag", "curve", "alpha0_deg", "alphav_deg"})
        EXPECT_TRUE(o.contains(k)) << k;
    EXPECT_EQ(runCli({"analyze", "fourier", "--alpha0-deg", "15"}).code, 2);
    EXPECT_EQ(runCli({"analyze", "fourier", "--alpha0-deg", "15", "--alphav-deg", "-1"}).code, 1);
    EXPECT_EQ(
        runCli({"analyze", "fourier", "--curve", "nope", "--alpha0-deg", "1", "--alphav-deg", "1"})
            .code,
        1);
}

TEST(AeroCli, LoopReportsTheLoopAndItsError) {
    REQUIRE_FRAMES();
    auto r = runCli({"analyze", "loop", "--frame", frame("8019"), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto o = clitest::jsonObject(r.out);
    ASSERT_EQ(o["alpha_deg"].toArray().size(), 720);
    ASSERT_EQ(o["cl"].toArray().size(), 720);
    ASSERT_EQ(o["cm"].toArray().size(), 720);
    const auto f = readAirfoilFrame(frame("8019"));
    const auto e = loopError(predictFrameLoop(f, naca0012McAlisterStatic(), appendixD()), f);
    EXPECT_NEAR(o["error"].toObject()["cl"].toObject()["rms"].toDouble(), e.cl.rms, 1e-12);
    EXPECT_NEAR(o["error"].toObject()["cm"].toObject()["max"].toDouble(), e.cm.max, 1e-12);
    EXPECT_EQ(o["curve"].toString(), "naca0012-mcalister-static");
    EXPECT_EQ(runCli({"analyze", "loop"}).code, 2);
    EXPECT_EQ(runCli({"analyze", "loop", "--frame", "/nonexistent.csv"}).code, 1);
    EXPECT_EQ(runCli({"analyze", "loop", "--frame", frame("8019"), "--points", "100"}).code, 2);
}

TEST(AeroCli, IdentifyWritesAUsableSet) {
    REQUIRE_FRAMES();
    const std::string out = "/tmp/flutterlab_aero_cli_" + std::to_string(getpid()) + ".json";
    auto r =
        runCli({"identify", "onera", "--frames", frame("8019"), "--static", frame("13205"),
                frame("13217"), "--out", out, "--starts", "1", "--max-iterations", "2", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto o = clitest::jsonObject(r.out);
    const auto fit = o["fit"].toObject();
    EXPECT_EQ(fit["frames"].toArray().size(), 1);
    const double before = fit["error_before"].toObject()["cl"].toObject()["rms"].toDouble();
    const double after = fit["error_after"].toObject()["cl"].toObject()["rms"].toDouble();
    EXPECT_LT(after, before);
    EXPECT_EQ(o["static_fit"].toObject()["frames"].toArray().size(), 2);
    // 17 parameters: the moment's lag (lambda_M, alpha_M) and s_M are held
    // (docs/validation-aero.md).
    EXPECT_EQ(fit["parameters"].toArray().size(), 17);
    // Two Levenberg-Marquardt iterations (--max-iterations 2) cannot meet the criteria: the fit
    // stops on the limit, says so by its code, and still exits 0 with the best point reached.
    // A parameter that ends on its bound is held there and the others refitted, each pass with
    // the same limit, so the count is a multiple of it.
    for (const char* c : {"lift_status", "moment_status"}) {
        const auto st = fit[c].toObject();
        EXPECT_FALSE(st["converged"].toBool()) << c;
        EXPECT_EQ(st["reason_code"].toString(), "max_iterations") << c;
        EXPECT_GE(st["iterations"].toInt(), 2) << c;
        EXPECT_EQ(st["iterations"].toInt() % 2, 0) << c;
    }
    // The static fit is not limited by --max-iterations; it converges.
    EXPECT_EQ(o["static_fit"].toObject()["lift_status"].toObject()["reason_code"].toString(),
              "converged");
    // The stored set is usable by the analyses and reproduces the reported error.
    auto l = runCli({"analyze", "loop", "--frame", frame("8019"), "--curve", out, "--coefficients",
                     out, "--cycles", "4", "--json"});
    ASSERT_EQ(l.code, 0) << l.err;
    EXPECT_NEAR(clitest::jsonObject(l.out)["error"].toObject()["cl"].toObject()["rms"].toDouble(),
                after, 1e-9);
    std::remove(out.c_str());
    EXPECT_EQ(runCli({"identify", "onera", "--out", out}).code, 2);
    EXPECT_EQ(runCli({"identify", "onera", "--frames", frame("8019")}).code, 2);
}
