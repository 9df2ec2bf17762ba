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
