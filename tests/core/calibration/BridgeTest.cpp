#include "core/calibration/Bridge.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::calibration;

namespace {
BridgeConfig config(BridgeType t, double gf = 2.0, double vex = 5.0, double gain = 1.0) {
    BridgeConfig c;
    c.type = t;
    c.gaugeFactor = gf;
    c.excitationV = vex;
    c.amplifierGain = gain;
    return c;
}
}  // namespace

// Hand values: a full bridge of GF 2.0 at 1000 microstrain gives 2.0 mV/V exactly; a half
// (bending) bridge gives 1.0 mV/V; a quarter bridge 0.5 mV/V less the nonlinearity
// (V_r = x/(4 + 2x), x = GF eps = 0.002 -> 0.499500 mV/V).
TEST(Bridge, HandValuesAtOneThousandMicrostrain) {
    const double eps = 1000e-6;
    EXPECT_NEAR(ratioFromStrain(eps, config(BridgeType::Full)) * 1e3, 2.0, 1e-12);
    EXPECT_NEAR(ratioFromStrain(eps, config(BridgeType::Half)) * 1e3, 1.0, 1e-12);
    EXPECT_NEAR(ratioFromStrain(eps, config(BridgeType::Quarter)) * 1e3, 0.002 / 4.004 * 1e3,
                1e-12);
    // and back: 2 mV/V from a full bridge at GF 2 is 1000 microstrain.
    EXPECT_NEAR(strainFromRatio(2e-3, config(BridgeType::Full)), 1000e-6, 1e-15);
    EXPECT_NEAR(strainFromRatio(1e-3, config(BridgeType::Half)), 1000e-6, 1e-15);
}

// Amplifier output: V_r = V_out/(G V_ex). The thesis' bending bridge (two-arm, GF 2.055): at
// 5 V excitation and gain 500, 1.0275 V out is 0.411 mV/V, i.e. eps = 2 * 0.411e-3 / 2.055 =
// 400e-6.
TEST(Bridge, VoltsThroughGainAndExcitation) {
    BridgeConfig c = config(BridgeType::Half, 2.055, 5.0, 500.0);
    EXPECT_NEAR(bridgeMvPerV(1.0275, c), 0.411, 1e-12);
    EXPECT_NEAR(strainFromVolts(1.0275, c), 400e-6, 1e-15);
}

// Inverting the exact Wheatstone equation: arms with dR/R = GF eps, strains well into the
// quarter bridge's nonlinear range, with and without three-wire lead resistance.
TEST(Bridge, RecoversStrainFromExactWheatstoneOutput) {
    for (BridgeType t : {BridgeType::Quarter, BridgeType::Half, BridgeType::Full})
        for (double rl : {0.0, 1.7})
            for (double eps : {-0.02, -1e-3, -5e-6, 0.0, 3e-6, 2e-3, 0.05}) {
                BridgeConfig c = config(t, 2.02, 10.0, 250.0);
                c.leadResistanceOhm = rl;
                const double rg = c.gaugeResistanceOhm, x = c.gaugeFactor * eps;
                double vr = 0;
                if (t == BridgeType::Quarter)
                    vr = wheatstoneRatio(rg * (1 + x) + rl, rg + rl, rg, rg);
                else if (t == BridgeType::Half)
                    vr = wheatstoneRatio(rg * (1 + x) + rl, rg * (1 - x) + rl, rg, rg);
                else
                    vr = wheatstoneRatio(rg * (1 + x), rg * (1 - x), rg * (1 + x), rg * (1 - x));
                const double volts = vr * c.amplifierGain * c.excitationV;
                EXPECT_NEAR(strainFromVolts(volts, c), eps, 1e-13 + 1e-11 * std::fabs(eps))
                    << toString(t) << " RL=" << rl << " eps=" << eps;
                EXPECT_NEAR(voltsFromStrain(eps, c), volts, 1e-12);
            }
}

// The linear approximation eps = 4 V_r/GF errs by the factor (1 - 2 V_r): at 5% strain, GF 2,
// V_r = 0.1/4.2, so the linear estimate is 4.76% low. The exact form must not be.
TEST(Bridge, QuarterBridgeNonlinearityCorrectionMatters) {
    BridgeConfig c = config(BridgeType::Quarter);
    const double vr = ratioFromStrain(0.05, c);
    EXPECT_NEAR(vr, 0.1 / 4.2, 1e-15);
    EXPECT_NEAR(4 * vr / 2.0, 0.05 * (1 - 2 * vr), 1e-15);
    EXPECT_NEAR(strainFromRatio(vr, c), 0.05, 1e-15);
}

// Lead desensitisation (TN-507): a 120-ohm quarter bridge with 1.2-ohm leads reads 1% low.
TEST(Bridge, LeadResistanceDesensitisesByOnePercent) {
    BridgeConfig c = config(BridgeType::Quarter);
    c.leadResistanceOhm = 1.2;
    BridgeConfig bare = c;
    bare.leadResistanceOhm = 0;
    const double vr = 1e-4;
    EXPECT_NEAR(strainFromRatio(vr, c) / strainFromRatio(vr, bare), 1.01, 1e-14);
}

TEST(Bridge, BadInputNamesTheField) {
    BridgeConfig c = config(BridgeType::Half, 0.0);
    try {
        strainFromVolts(1.0, c);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "gauge factor");
    }
    EXPECT_THROW(strainFromRatio(0.5, config(BridgeType::Quarter)), InputError);
    EXPECT_THROW(bridgeTypeFromString("third"), InputError);
    EXPECT_EQ(bridgeTypeFromString("four-arm"), BridgeType::Full);
    BridgeConfig g = config(BridgeType::Full, 2.0, 5.0, 0.0);
    EXPECT_THROW(strainFromVolts(1.0, g), InputError);
}
