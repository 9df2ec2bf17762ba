#include "core/calibration/Manometer.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>

namespace flutter::calibration {

ManometerUnit manometerUnitFromString(const std::string& s) {
    if (s == "in" || s == "inch" || s == "inches") return ManometerUnit::InchesOfLiquid;
    if (s == "mm" || s == "millimetres" || s == "millimeters")
        return ManometerUnit::MillimetresOfLiquid;
    throw InputError("manometer unit", s, "must be in or mm");
}

std::string toString(ManometerUnit u) { return u == ManometerUnit::InchesOfLiquid ? "in" : "mm"; }

void ManometerSettings::validate() const {
    requirePositive("manometer specific gravity", specificGravity);
}

double airDensity(double temperatureK, double pressurePa) {
    requirePositive("air temperature [K]", temperatureK);
    requirePositive("air pressure [Pa]", pressurePa);
    return pressurePa / (units::kGasConstantDryAir * temperatureK);
}

double AirState::density() const {
    if (densityKgM3) {
        requirePositive("air density [kg/m^3]", *densityKgM3);
        return *densityKgM3;
    }
    return airDensity(temperatureK, pressurePa);
}

double manometerHeightM(double reading, const ManometerSettings& s) {
    s.validate();
    requireFinite("manometer reading", reading);
    if (reading < 0)
        throw InputError("manometer reading", InputError::str(reading), "must not be negative");
    return s.unit == ManometerUnit::InchesOfLiquid ? units::inchToM(reading)
                                                   : units::mmToM(reading);
}

double dynamicPressurePa(double reading, const ManometerSettings& s) {
    return s.specificGravity * units::kWaterDensity * units::kStandardGravity *
           manometerHeightM(reading, s);
}

double velocityFromDynamicPressure(double q, double rho) {
    requireFinite("dynamic pressure [Pa]", q);
    if (q < 0)
        throw InputError("dynamic pressure [Pa]", InputError::str(q), "must not be negative");
    requirePositive("air density [kg/m^3]", rho);
    return std::sqrt(2.0 * q / rho);
}

double tunnelVelocity(double reading, const ManometerSettings& s, const AirState& air) {
    return velocityFromDynamicPressure(dynamicPressurePa(reading, s), air.density());
}

double manometerReadingForVelocity(double u, const ManometerSettings& s, const AirState& air) {
    s.validate();
    requireFinite("velocity [m/s]", u);
    if (u < 0) throw InputError("velocity [m/s]", InputError::str(u), "must not be negative");
    const double q = 0.5 * air.density() * u * u;
    const double h = q / (s.specificGravity * units::kWaterDensity * units::kStandardGravity);
    return s.unit == ManometerUnit::InchesOfLiquid ? h / units::kInch : units::mToMm(h);
}

}  // namespace flutter::calibration
