#include "core/aero/AeroSetJson.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;

TEST(AeroSetJson, RoundTripsExactly) {
    auto o = appendixD();
    o.momentLowRe.a2 = 0.123456789012345678;
    o.name = "fitted \"x\"";
    const auto back = oneraFromJson(flutter::Json::parse(toJson(o).dump()));
    EXPECT_EQ(back.name, o.name);
    EXPECT_EQ(back.lift.s, o.lift.s);
    EXPECT_EQ(back.moment.kv, o.moment.kv);
    EXPECT_EQ(back.momentLowRe.a2, o.momentLowRe.a2);
    EXPECT_EQ(back.liftHighRe.r2, o.liftHighRe.r2);
    const auto s = appendixCWing(7.0);
    const auto sb = curveSetFromJson(flutter::Json::parse(toJson(s).dump()));
    EXPECT_EQ(sb.name, s.name);
    for (double a : {-0.7, -0.2, 0.1, 0.2, 0.3, 0.5, 0.9}) {
        EXPECT_EQ(sb.lift.value(a), s.lift.value(a));
        EXPECT_EQ(sb.moment.value(a), s.moment.value(a));
        EXPECT_EQ(sb.drag.total(a, 0.5), s.drag.total(a, 0.5));
    }
}

TEST(AeroSetJson, BadInputNamesTheProblem) {
    try {
        flutter::Json::parse("{\"a\": [1, 2,\n }", "set.json");
        FAIL();
    } catch (const flutter::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
    try {
        oneraFromJson(flutter::Json::parse("{\"name\": \"x\", \"lift\": {\"s\": 1}}"));
        FAIL();
    } catch (const flutter::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("onera.lift.kv"), std::string::npos) << e.what();
    }
    EXPECT_THROW(resolveCurveSet("no-such-curve"), flutter::InputError);
    EXPECT_THROW(resolveOnera("/nonexistent/x.json"), flutter::InputError);
    EXPECT_EQ(resolveCurveSet("naca0012-2d").name, "naca0012-2d");
}

TEST(AeroSetJson, LowReVariantUsesTheLowReLawEverywhereAndRoundTrips) {
    const auto c = resolveOnera("appendix-d-low-re");
    EXPECT_DOUBLE_EQ(c.stallState(0.5, 5e6).a, 0.25 + 0.4 * 0.25);
    const auto back = oneraFromJson(flutter::Json::parse(toJson(c).dump()));
    EXPECT_DOUBLE_EQ(back.stallState(0.5, 5e6).a, 0.25 + 0.4 * 0.25);
}

TEST(AeroSetJson, ProvenanceRoundTripsAndBuiltinsStateNone) {
    auto c = appendixD();
    EXPECT_FALSE(toJson(c).contains("provenance"));
    EXPECT_FALSE(oneraFromJson(flutter::Json::parse(toJson(c).dump())).provenance.known);
    c.provenance = {true, {"8019", "8214"}, 0.035, 0.109, 0.0995, 0.25};
    const auto back = oneraFromJson(flutter::Json::parse(toJson(c).dump()));
    EXPECT_TRUE(back.provenance.known);
    EXPECT_EQ(back.provenance.frames, c.provenance.frames);
    EXPECT_EQ(back.provenance.machMin, 0.035);
    EXPECT_EQ(back.provenance.machMax, 0.109);
    EXPECT_EQ(back.provenance.kMin, 0.0995);
    EXPECT_EQ(back.provenance.kMax, 0.25);
    auto bad = toJson(c);
    bad["provenance"]["mach_range"] = flutter::Json::numbers({0.2, 0.1});
    try {
        oneraFromJson(bad);
        FAIL() << "a reversed Mach range was accepted";
    } catch (const flutter::InputError& e) {
        EXPECT_EQ(e.field(), "onera.provenance.mach_range");
    }
}

namespace {
StaticCurveFamily twoMemberFamily() {
    StaticCurveFamily f;
    f.name = "by-mach";
    f.description = "two tunnel settings";
    MachCurves a, b;
    a.mach = 0.036;
    a.reynolds = 5.1e5;
    a.frames = {"13205", "13217"};
    a.curves = naca0012McAlisterStatic();
    b.mach = 0.07;
    b.reynolds = 9.9e5;
    b.frames = {"13115", "13120"};
    b.curves = naca0012TwoD();
    f.members = {a, b};
    return f;
}
}  // namespace

TEST(AeroSetJson, CurveFamilyRoundTripsExactly) {
    const auto f = twoMemberFamily();
    const auto back = curveFamilyFromJson(flutter::Json::parse(toJson(f).dump()));
    EXPECT_EQ(back.name, f.name);
    EXPECT_EQ(back.description, f.description);
    ASSERT_EQ(back.members.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(back.members[i].mach, f.members[i].mach);
        EXPECT_EQ(back.members[i].reynolds, f.members[i].reynolds);
        EXPECT_EQ(back.members[i].frames, f.members[i].frames);
        for (double a : {-0.5, 0.1, 0.2, 0.3, 0.45}) {
            EXPECT_EQ(back.members[i].curves.lift.value(a), f.members[i].curves.lift.value(a));
            EXPECT_EQ(back.members[i].curves.moment.value(a), f.members[i].curves.moment.value(a));
        }
    }
    // A plain set's unstated flow condition is null in JSON and NaN again after.
    const auto one = singleSetFamily(naca0012TwoD());
    const auto j = toJson(one);
    EXPECT_TRUE(j.at("members").asArray()[0].at("mach").isNull());
    EXPECT_TRUE(std::isnan(curveFamilyFromJson(j).members[0].mach));
    auto unsorted = toJson(f);
    unsorted["members"] = flutter::Json(flutter::Json::Array{toJson(f).at("members").asArray()[1],
                                                             toJson(f).at("members").asArray()[0]});
    try {
        curveFamilyFromJson(unsorted);
        FAIL() << "members out of Mach order were accepted";
    } catch (const flutter::InputError& e) {
        EXPECT_EQ(e.field(), "curve_family.members[1].mach");
    }
}

TEST(AeroSetJson, CurveFamilyResolvesFromNamesAndFiles) {
    EXPECT_EQ(resolveCurveFamily("naca0012-2d").members.size(), 1u);
    EXPECT_THROW(resolveCurveFamily("no-such-curve"), flutter::InputError);
    const std::string dir = ::testing::TempDir();
    // As an identification across Mach numbers writes it, and as identify onera wrote before.
    flutter::Json identified = flutter::Json(flutter::Json::Object{});
    identified["curve_family"] = toJson(twoMemberFamily());
    writeTextFile(dir + "/aero-family-test-a.json", identified.dump());
    flutter::Json older = flutter::Json(flutter::Json::Object{});
    older["curves"] = toJson(naca0012TwoD());
    writeTextFile(dir + "/aero-family-test-b.json", older.dump());
    writeTextFile(dir + "/aero-family-test-c.json", toJson(twoMemberFamily()).dump());
    EXPECT_EQ(resolveCurveFamily(dir + "/aero-family-test-a.json").members.size(), 2u);
    const auto b = resolveCurveFamily(dir + "/aero-family-test-b.json");
    ASSERT_EQ(b.members.size(), 1u);
    EXPECT_EQ(b.nearest(0.3).curves.name, "naca0012-2d");
    EXPECT_EQ(resolveCurveFamily(dir + "/aero-family-test-c.json").nearest(0.1).curves.name,
              "naca0012-2d");
}
