#include "core/calibration/Manometer.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::calibration;

// NIST SP 811 conversion factors: conventional mm of water = 9.80665 Pa, inch of water
// (39.2 degF) = 249.082 Pa (ours uses 1000 kg/m^3, 28 ppm above water at 4 degC).
TEST(Manometer, WaterColumnMatchesNistFactors) {
    ManometerSettings s;
    s.specificGravity = 1.0;
    s.unit = ManometerUnit::MillimetresOfLiquid;
    EXPECT_NEAR(dynamicPressurePa(1.0, s), 9.80665, 1e-12);
    s.unit = ManometerUnit::InchesOfLiquid;
    EXPECT_NEAR(dynamicPressurePa(1.0, s), 249.082, 249.082 * 4e-5);
}

// ISA sea level: 101325 Pa, 288.15 K -> 1.2250 kg/m^3.
TEST(Manometer, IdealGasDensityAtSeaLevel) {
    EXPECT_NEAR(airDensity(288.15, 101325.0), 1.2250, 5e-5);
}

// Hand calculation: 2.0 in of alcohol (SG 0.80): h = 0.0508 m, q = 0.8*1000*9.80665*0.0508
// = 398.5422 Pa; air at 20 degC, 100 kPa: rho = 100000/(287.05*293.15) = 1.188372 kg/m^3;
// U = sqrt(2*398.5422/1.188372) = 25.8986 m/s.
TEST(Manometer, HandCalculationInches) {
    ManometerSettings s;  // defaults: SG 0.80, inches
    AirState air;
    air.temperatureK = 293.15;
    air.pressurePa = 100000.0;
    EXPECT_NEAR(dynamicPressurePa(2.0, s), 398.5422, 1e-4);
    EXPECT_NEAR(air.density(), 1.188372, 1e-6);
    EXPECT_NEAR(tunnelVelocity(2.0, s, air), 25.8986, 1e-4);
}

// Hand calculation in millimetres with a stated density: 30 mm, SG 0.79, rho 1.20:
// q = 0.79*1000*9.80665*0.030 = 232.4176 Pa, U = sqrt(2*232.4176/1.2) = 19.6815 m/s.
TEST(Manometer, HandCalculationMillimetresStatedDensity) {
    ManometerSettings s;
    s.specificGravity = 0.79;
    s.unit = manometerUnitFromString("mm");
    AirState air;
    air.densityKgM3 = 1.20;
    EXPECT_NEAR(tunnelVelocity(30.0, s, air), 19.6815, 1e-4);
    // one inch is 25.4 mm: the same column in both units gives the same speed
    ManometerSettings si = s;
    si.unit = ManometerUnit::InchesOfLiquid;
    EXPECT_NEAR(tunnelVelocity(1.0, si, air), tunnelVelocity(25.4, s, air), 1e-12);
}

TEST(Manometer, ReadingForVelocityInvertsTheReading) {
    ManometerSettings s;
    AirState air;
    for (double r : {0.0, 0.37, 1.0, 3.9})
        EXPECT_NEAR(manometerReadingForVelocity(tunnelVelocity(r, s, air), s, air), r, 1e-12);
    // Velocity scales as the square root of the reading.
    EXPECT_NEAR(tunnelVelocity(4.0, s, air), 2.0 * tunnelVelocity(1.0, s, air), 1e-12);
}

TEST(Manometer, BadInputIsRejected) {
    ManometerSettings s;
    AirState air;
    EXPECT_THROW(tunnelVelocity(-0.1, s, air), InputError);
    s.specificGravity = 0;
    EXPECT_THROW(tunnelVelocity(1.0, s, air), InputError);
    s.specificGravity = 0.8;
    air.temperatureK = -5;
    EXPECT_THROW(tunnelVelocity(1.0, s, air), InputError);
    air.densityKgM3 = 0.0;
    EXPECT_THROW(air.density(), InputError);
    EXPECT_THROW(manometerUnitFromString("cm"), InputError);
}
