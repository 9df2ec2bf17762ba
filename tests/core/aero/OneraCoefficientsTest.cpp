#include "core/aero/OneraCoefficients.h"
#include "core/aero/AeroSetJson.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;

TEST(OneraCoefficients, AppendixDLawsAndIdentities) {
    const auto c = appendixD();
    for (double dcl : {0.0, 0.1, 0.3, 0.6}) {
        const auto lo = c.stallState(dcl, 2e5), hi = c.stallState(dcl, 5e5);
        const double x = dcl * dcl;
        EXPECT_DOUBLE_EQ(lo.a, 0.25 + 0.4 * x);
        EXPECT_NEAR(lo.r, std::pow(0.2 + 0.23 * x, 2), 1e-15);
        EXPECT_DOUBLE_EQ(lo.e, -2.7 * x);
        EXPECT_DOUBLE_EQ(hi.a, 0.25 + 0.1 * x);
        EXPECT_NEAR(hi.r, std::pow(0.2 + 0.10 * x, 2), 1e-15);
        EXPECT_DOUBLE_EQ(hi.e, -0.6 * x);
        // d = a/√(4r − a²), w = a/(2d) must reproduce the ODE's a = 2dw, r = w²(1 + d²) (2-27d).
        for (const auto& s : {lo, hi}) {
            if (4 * s.r <= s.a * s.a) continue;
            EXPECT_NEAR(2 * s.d * s.w, s.a, 1e-14);
            EXPECT_NEAR(s.w * s.w * (1 + s.d * s.d), s.r, 1e-14);
        }
    }
    EXPECT_EQ(c.stallState(0.2, 340000).a, c.stallState(0.2, 1).a);  // ≤ 340 000 is low Re
    EXPECT_NEAR(c.lift.s, 0.09 * 180 / M_PI, 1e-15);
    EXPECT_NEAR(c.moment.kv, -3 * M_PI / 16, 1e-15);
    EXPECT_DOUBLE_EQ(c.sigmaLift(4.72), 4.72);
    EXPECT_THROW(c.stallState(NAN, 1e5), flutter::InputError);
}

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
