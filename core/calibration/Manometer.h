#pragma once
// Tunnel speed from the alcohol manometer on the pitot tube (thesis §3.4; docs/calibration.md):
//   q = SG rho_w g h                 dynamic pressure of a column h of liquid of specific gravity
//   SG
//                                    (rho_w = units::kWaterDensity, g = units::kStandardGravity)
//   rho = p / (R T)                  ideal-gas air density, R = 287.05 J/(kg K)
//   U = sqrt(2 q / rho)              incompressible pitot relation (M < 0.1 in this tunnel)
// The air column above the liquid is neglected (a 0.15% effect for alcohol: rho_air/(SG rho_w)).
#include <optional>
#include <string>

namespace flutter::calibration {

enum class ManometerUnit { InchesOfLiquid, MillimetresOfLiquid };
ManometerUnit manometerUnitFromString(const std::string& s);  // "in" or "mm"; InputError otherwise
std::string toString(ManometerUnit u);

struct ManometerSettings {
    double specificGravity = 0.80;  // of the manometer liquid, relative to water (alcohol ~0.80)
    ManometerUnit unit = ManometerUnit::InchesOfLiquid;
    void validate() const;
};

// Air in the test section: either a stated density, or temperature and pressure.
struct AirState {
    std::optional<double> densityKgM3;  // when set, used as is
    double temperatureK = 293.15;
    double pressurePa = 101325.0;
    double density() const;  // stated, else p / (R T); InputError on non-positive values
};

// Ideal-gas density p / (R T) [kg/m^3].
double airDensity(double temperatureK, double pressurePa);
// Column height of a reading in the setting's unit [m]; negative readings are an InputError.
double manometerHeightM(double reading, const ManometerSettings& s);
// q = SG rho_w g h [Pa].
double dynamicPressurePa(double reading, const ManometerSettings& s);
// U = sqrt(2 q / rho) [m/s].
double velocityFromDynamicPressure(double qPa, double rho);
// Reading -> tunnel velocity [m/s].
double tunnelVelocity(double reading, const ManometerSettings& s, const AirState& air);
// Inverse (for the simulated rig and for tables): the reading that gives velocity U.
double manometerReadingForVelocity(double velocityMps, const ManometerSettings& s,
                                   const AirState& air);

}  // namespace flutter::calibration
