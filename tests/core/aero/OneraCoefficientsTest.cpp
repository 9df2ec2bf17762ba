#include "core/aero/OneraCoefficients.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter::aero;
using flutter::units::kPi;
using flutter::units::radToDeg;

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
    EXPECT_NEAR(c.lift.s, radToDeg(0.09), 1e-15);                    // 0.09 per degree, per radian
    EXPECT_NEAR(c.moment.kv, -3 * kPi / 16, 1e-15);
    EXPECT_DOUBLE_EQ(c.sigmaLift(4.72), 4.72);
    EXPECT_THROW(c.stallState(NAN, 1e5), flutter::InputError);
}

TEST(OneraCoefficients, ProvenanceTellsWhetherAFlowConditionWasCovered) {
    OneraCoefficients c = appendixD();
    c.name = "fitted";
    // Appendix D states no provenance: nothing is reported outside.
    EXPECT_FALSE(checkProvenance(c, 0.5, 1.0).known);
    EXPECT_FALSE(checkProvenance(c, 0.5, 1.0).outside());
    c.provenance = {true, {"8019", "8210"}, 0.035, 0.109, 0.099, 0.25};
    for (auto [m, k] : std::vector<std::pair<double, double>>{
             {0.05, 0.15}, {0.035, 0.25}, {0.109 * 1.04, 0.099 * 0.96}}) {
        const auto in = checkProvenance(c, m, k);
        EXPECT_TRUE(in.known);
        EXPECT_FALSE(in.outside()) << m << " " << k << ": " << in.message;
        EXPECT_TRUE(in.message.empty());
    }
    const auto highK = checkProvenance(c, 0.05, 0.3);  // 0.3 > 0.25 · 1.05
    EXPECT_TRUE(highK.kOutside);
    EXPECT_FALSE(highK.machOutside);
    for (const char* part : {"fitted", "reduced frequency 0.3", "[0.099, 0.25]", "8019 8210"})
        EXPECT_NE(highK.message.find(part), std::string::npos) << highK.message;
    const auto both = checkProvenance(c, 0.3, 0.05);
    EXPECT_TRUE(both.machOutside);
    EXPECT_TRUE(both.kOutside);
    EXPECT_NE(both.message.find("Mach number 0.3"), std::string::npos) << both.message;
    EXPECT_TRUE(checkProvenance(c, 0.109 * 1.01, 0.1, 0.0).machOutside);  // no margin
    EXPECT_THROW(checkProvenance(c, NAN, 0.1), flutter::InputError);
    EXPECT_THROW(checkProvenance(c, 0.1, 0.1, -0.1), flutter::InputError);
}
