#pragma once
#include "core/lab/LabRecords.h"
#include "db/Connection.h"

#include <optional>
#include <vector>

namespace flutter::db {

// Strain gauges (table `strain_gauges`), unique by (specimen, serial).
class GaugeRepository {
public:
    explicit GaugeRepository(Connection& c) : c_(c) {}
    std::int64_t insert(const lab::StrainGauge& g);  // validates first
    // By g.id; validates; InputError for an unknown id or a serial taken on the specimen;
    // ConflictError (db/RowVersion.h) when g.rowVersion is no longer the stored version.
    // Returns the new version.
    std::int64_t update(const lab::StrainGauge& g);
    // InputError for an unknown id, or naming the calibration versions that refer to it.
    void remove(std::int64_t id);
    std::optional<lab::StrainGauge> find(std::int64_t id);
    std::vector<lab::StrainGauge> forSpecimen(const std::string& code);
    std::vector<lab::StrainGauge> all();  // ordered by specimen code, serial

private:
    std::vector<lab::StrainGauge> query(const char* where, const std::string* code);
    Connection& c_;
};

}  // namespace flutter::db
