#include "core/aero/StaticCurve.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;

TEST(StaticCurve, AppendixCWingLiftMatchesItsDefinition) {
    const auto s = appendixCWing();
    const double a0 = 0.8 * 5.9, c10 = a0 * degToRad(10);
    EXPECT_DOUBLE_EQ(s.lift.a0(), a0);
    EXPECT_NEAR(s.lift.value(degToRad(5)), a0 * degToRad(5), 1e-15);
    EXPECT_NEAR(s.lift.value(degToRad(15)), 0.5 * (c10 + 0.75), 1e-12);  // linear 10°..20°
    EXPECT_NEAR(s.lift.value(degToRad(20)), 0.75, 1e-12);
    EXPECT_NEAR(s.lift.value(degToRad(35)), 0.75, 1e-12);                  // constant after 20°
    EXPECT_NEAR(s.lift.value(degToRad(-15)), -0.5 * (c10 + 0.75), 1e-12);  // odd
    EXPECT_NEAR(s.moment.value(degToRad(15)), -0.054, 1e-12);
    EXPECT_NEAR(s.moment.value(degToRad(28.75)), -0.129, 1e-12);
    EXPECT_NEAR(s.moment.value(degToRad(50)), -0.150, 1e-12);
    EXPECT_NEAR(s.moment.value(degToRad(-50)), 0.150, 1e-12);
}

TEST(StaticCurve, DeviationIsZeroBelowStallAndContinuousAtBreaks) {
    for (const auto& s : {appendixCWing(), naca0012TwoD()}) {
        for (const StaticCurve* c : {&s.lift, &s.moment}) {
            EXPECT_LT(c->continuityDefect(), 1e-15);
            for (double a = -c->stallAngle() + 1e-9; a < c->stallAngle(); a += 1e-3)
                EXPECT_EQ(c->stallDeviation(a), 0.0);
            for (const auto& r : c->regions()) {
                const double eps = 1e-9;
                EXPECT_NEAR(c->value(r.start - eps), c->value(r.start + eps), 1e-7);
                EXPECT_NEAR(c->value(-r.start - eps), c->value(-r.start + eps), 1e-7);
            }
        }
    }
}

TEST(StaticCurve, DerivativeMatchesCentralDifferencesAwayFromBreaks) {
    StaticCurve c(5.0, {{0.2, {0.0, 0.5, 3.0, -2.0}},
                        {0.4, {0.2 * 0.5 + 0.04 * 3 - 0.008 * 2, 1.0, 0.0, 7.0}}});
    for (double a : {-0.7, -0.3, 0.1, 0.25, 0.33, 0.55, 0.9}) {
        const double h = 1e-6;
        EXPECT_NEAR(c.derivative(a), (c.value(a + h) - c.value(a - h)) / (2 * h), 1e-7) << a;
        EXPECT_NEAR(c.stallDeviationDerivative(a),
                    (c.stallDeviation(a + h) - c.stallDeviation(a - h)) / (2 * h), 1e-7);
        EXPECT_DOUBLE_EQ(c.stallDeviation(-a), -c.stallDeviation(a));
    }
    EXPECT_NEAR(c.continuityDefect(), 0.0, 1e-15);
}

TEST(StaticCurve, TableCurveInterpolatesItsPoints) {
    const double a0 = 6.0;
    const auto c = StaticCurve::fromTable(a0, {{0.15, 0.9}, {0.25, 1.1}, {0.4, 0.8}});
    EXPECT_NEAR(c.value(0.15), 0.9, 1e-14);
    EXPECT_NEAR(c.value(0.25), 1.1, 1e-14);
    EXPECT_NEAR(c.value(0.2), 1.0, 1e-14);
    EXPECT_NEAR(c.value(0.4), 0.8, 1e-14);
    EXPECT_NEAR(c.value(0.5), 0.8 - 2.0 * 0.1, 1e-14);  // last slope continues
    EXPECT_THROW(StaticCurve::fromTable(a0, {{0.15, 0.5}, {0.25, 1.1}}),
                 flutter::InputError);  // ΔC(α1) ≠ 0
    EXPECT_THROW(StaticCurve::fromTable(a0, {{0.15, 0.9}, {0.1, 1.1}}), flutter::InputError);
    EXPECT_THROW(StaticCurve::fromTable(a0, {{0.15, 0.9}}), flutter::InputError);
    EXPECT_THROW(StaticCurve(1.0, {{-0.1, {0.0}}}), flutter::InputError);
    EXPECT_THROW(StaticCurve(1.0, {{0.1, std::vector<double>(22, 0.0)}}), flutter::InputError);
    EXPECT_THROW(StaticCurve(1.0, {{0.2, {0.0}}, {0.1, {0.0}}}), flutter::InputError);
}

TEST(StaticCurve, DragAndFiniteSpanCorrections) {
    const auto s = appendixCWing(8.0);
    const double a = 0.2;
    const double cd0 = 4.923 * a * a * a + 0.1473 * a * a + 0.042 * a + 0.014;  // (C-1)
    EXPECT_NEAR(s.drag.profile(a), cd0, 1e-15);
    EXPECT_NEAR(s.drag.profile(-a), cd0, 1e-15);
    EXPECT_NEAR(s.drag.total(a, 0.9), cd0 + 0.81 / (kPi * 8.0), 1e-15);  // (C-4)
    EXPECT_NEAR(naca0012TwoD().drag.total(a, 0.9), cd0, 1e-15);
    EXPECT_DOUBLE_EQ(spanwiseLiftFactor(0.0), 1.11);
    EXPECT_DOUBLE_EQ(spanwiseLiftFactor(1.0), 0.0);
    EXPECT_NEAR(finiteSpanAngle(0.1, 2 * kPi, 2.0), 0.1 / 2.0, 1e-15);  // 2π/(2π) = 1
    EXPECT_THROW(finiteSpanAngle(0.1, 2 * kPi, 0.0), flutter::InputError);
}

TEST(StaticCurve, TwoDSetIsTheWingSetWithoutTheSpanFactor) {
    const auto w = appendixCWing(), t = naca0012TwoD();
    EXPECT_DOUBLE_EQ(t.lift.a0(), 5.9);
    for (double deg : {3.0, 12.0, 17.0, 25.0})
        EXPECT_NEAR(t.lift.value(degToRad(deg)), w.lift.value(degToRad(deg)) / 0.8, 1e-12);
    for (double deg : {3.0, 12.0, 27.0, 45.0})
        EXPECT_DOUBLE_EQ(t.moment.value(degToRad(deg)), w.moment.value(degToRad(deg)));
}
