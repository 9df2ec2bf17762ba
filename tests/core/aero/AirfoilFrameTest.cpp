#include "core/aero/AirfoilFrame.h"
#include "core/common/Error.h"

#include "TestPaths.h"

#include <gtest/gtest.h>

using namespace flutter;
using testpaths::framePath;

TEST(AirfoilFrame, ReadsNasaFrameWithParametersAndProvenance) {
    REQUIRE_FRAMES();
    auto f = aero::readAirfoilFrame(framePath("8019"));
    EXPECT_EQ(f.name, "8019");
    EXPECT_DOUBLE_EQ(f.chord, 0.61);
    EXPECT_DOUBLE_EQ(f.mach, 0.035);
    EXPECT_DOUBLE_EQ(f.reducedFrequency, 0.104);
    EXPECT_DOUBLE_EQ(f.alphaMeanDeg, 10.0);
    EXPECT_DOUBLE_EQ(f.alphaAmplitudeDeg, 9.9);
    EXPECT_EQ(f.cl.size(), 97u);
    EXPECT_EQ(f.cm.size(), 100u);
    EXPECT_EQ(f.cd.size(), 76u);
    EXPECT_NE(f.source.find("TM-84245"), std::string::npos);
    EXPECT_DOUBLE_EQ(f.cl.front().alphaDeg, 0.1443);
    // Re ~ 0.5e6 as the data README states for M 0.035 on a 0.61 m chord.
    EXPECT_NEAR(f.reynolds(), 0.5e6, 0.05e6);
}

TEST(AirfoilFrame, RoundTripsThroughItsOwnFormat) {
    REQUIRE_FRAMES();
    auto f = aero::readAirfoilFrame(framePath("13217"));
    auto g = aero::parseAirfoilFrame(aero::formatAirfoilFrame(f), f.name);
    ASSERT_EQ(g.cl.size(), f.cl.size());
    for (size_t i = 0; i < f.cl.size(); ++i) {
        EXPECT_DOUBLE_EQ(g.cl[i].alphaDeg, f.cl[i].alphaDeg);
        EXPECT_DOUBLE_EQ(g.cl[i].value, f.cl[i].value);
    }
    EXPECT_EQ(g.source, f.source);
    EXPECT_TRUE(g.quasiStatic());
}

TEST(AirfoilFrame, MalformedFilesNameLineAndReason) {
    const std::string head = "# x\n# chord_m=0.61 mach=0.03 reduced_frequency=0.1 "
                             "alpha_mean_deg=10 alpha_amplitude_deg=10\n";
    auto expectErr = [](const std::string& text, const std::string& needle) {
        try {
            aero::parseAirfoilFrame(text, "t");
            ADD_FAILURE() << "no error for: " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectErr(head + "quantity,alpha_deg,value\ncl,1.0,abc\n", "line 4");
    expectErr(head + "quantity,alpha_deg,value\ncx,1.0,0.1\n", "must be cl, cm or cd");
    expectErr(head + "quantity,alpha_deg,value\ncl,1.0\n", "three fields");
    expectErr("quantity,alpha_deg,value\ncl,1,0.1\n", "parameter line");
    expectErr("# chord_m=0.61 mach=0.03\nquantity,alpha_deg,value\n", "reduced_frequency");
    expectErr(head + "quantity,alpha_deg,value\n", "no data rows");
}
