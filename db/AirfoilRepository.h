#pragma once
#include "core/aero/AirfoilFrame.h"
#include "core/io/Json.h"
#include "db/Connection.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// An identified set of 2-D aerodynamic coefficients (e.g. of the stall model), stored as JSON.
struct CoefficientSet {
    std::int64_t id = 0;
    std::string name;           // unique
    std::string model;          // which model the coefficients belong to
    std::int64_t seriesId = 0;  // the frame series they were identified from, 0 = none
    Json coefficients;          // a JSON object
};

// Measured 2-D airfoil frames with their loop points (tables `airfoil_frames`,
// `airfoil_loop_points`) and identified coefficient sets (`coefficient_sets`).
class AirfoilRepository {
public:
    explicit AirfoilRepository(Connection& c) : c_(c) {}
    // Validates (name, finite numbers, chord > 0, 0 <= Mach < 1, |alpha| < 90 deg); one
    // transaction.
    std::int64_t insertFrame(const aero::AirfoilFrame& f, std::int64_t seriesId = 0);
    std::optional<aero::AirfoilFrame> frame(const std::string& name);
    std::vector<std::string> frameNames();  // ordered by name

    std::int64_t insertCoefficients(const CoefficientSet& s);
    std::optional<CoefficientSet> coefficients(const std::string& name);

private:
    Connection& c_;
};

void validateAirfoilFrame(const aero::AirfoilFrame& f);

}  // namespace flutter::db
