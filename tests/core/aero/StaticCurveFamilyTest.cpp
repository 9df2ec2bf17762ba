#include "core/aero/StaticCurveFamily.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;

namespace {
MachCurves member(double mach, const std::string& name) {
    MachCurves m;
    m.mach = mach;
    m.reynolds = mach * 1.4e7;
    m.curves = naca0012TwoD();
    m.curves.name = name;
    return m;
}

AirfoilFrame frameAt(const std::string& name, double mach, double k = 0.003) {
    AirfoilFrame f;
    f.name = name;
    f.chord = 0.61;
    f.mach = mach;
    f.reducedFrequency = k;
    return f;
}
}  // namespace

TEST(StaticCurveFamily, NearestMemberByMachNumber) {
    StaticCurveFamily f;
    f.name = "by-mach";
    f.members = {member(0.036, "m036"), member(0.07, "m070"), member(0.3, "m300")};
    EXPECT_EQ(f.nearest(0.035).curves.name, "m036");
    EXPECT_EQ(f.nearest(0.0).curves.name, "m036");
    EXPECT_EQ(f.nearest(0.109).curves.name, "m070");  // 0.039 from 0.07, 0.191 from 0.3
    EXPECT_EQ(f.nearest(0.2).curves.name, "m300");    // 0.13 from 0.07, 0.1 from 0.3
    EXPECT_EQ(f.nearest(0.9).curves.name, "m300");
    // An exact tie (binary fractions) goes to the lower Mach number.
    StaticCurveFamily tie;
    tie.members = {member(0.25, "low"), member(0.75, "high")};
    EXPECT_EQ(tie.nearest(0.5).curves.name, "low");
    // A plain set serves every Mach number.
    const StaticCurveFamily one = singleSetFamily(naca0012McAlisterStatic());
    ASSERT_EQ(one.members.size(), 1u);
    EXPECT_TRUE(std::isnan(one.members[0].mach));
    EXPECT_EQ(one.nearest(0.3).curves.name, "naca0012-mcalister-static");
    EXPECT_EQ(one.name, "naca0012-mcalister-static");
}

TEST(StaticCurveFamily, BadQueriesNameTheField) {
    StaticCurveFamily empty;
    empty.name = "none";
    EXPECT_THROW(empty.nearest(0.1), flutter::InputError);
    StaticCurveFamily f;
    f.members = {member(0.036, "a")};
    try {
        f.nearest(std::nan(""));
        FAIL() << "a NaN Mach number was accepted";
    } catch (const flutter::InputError& e) {
        EXPECT_EQ(e.field(), "mach");
    }
}

TEST(StaticCurveFamily, QuasiStaticFramesGroupByTunnelSetting) {
    // The report's settings: M 0.036 (13205, 13217) and M ≈ 0.07 (13115 at 0.068, 13120 at
    // 0.072) are two groups; sorted by Mach, frames of equal Mach in their given order.
    const std::vector<AirfoilFrame> qs{frameAt("13120", 0.072), frameAt("13205", 0.036),
                                       frameAt("13115", 0.068), frameAt("13217", 0.036)};
    const auto g = groupByMach(qs);
    ASSERT_EQ(g.size(), 2u);
    ASSERT_EQ(g[0].size(), 2u);
    ASSERT_EQ(g[1].size(), 2u);
    EXPECT_EQ(g[0][0].name, "13205");
    EXPECT_EQ(g[0][1].name, "13217");
    EXPECT_EQ(g[1][0].name, "13115");
    EXPECT_EQ(g[1][1].name, "13120");
    // A tolerance below the 0.004 spread of the M ≈ 0.07 frames separates them.
    EXPECT_EQ(groupByMach(qs, 0.003).size(), 3u);
    EXPECT_EQ(groupByMach({}).size(), 0u);
    try {
        groupByMach({frameAt("8019", 0.035, 0.104)});
        FAIL() << "a dynamic frame was grouped as quasi-static";
    } catch (const flutter::InputError& e) {
        EXPECT_NE(e.field().find("8019"), std::string::npos) << e.what();
    }
    EXPECT_THROW(groupByMach(qs, -0.01), flutter::InputError);
}
