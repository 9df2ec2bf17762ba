#pragma once
#include "core/lab/LabRecords.h"
#include "db/Connection.h"

#include <optional>
#include <vector>

namespace flutter::db {

// Calibrations as immutable versions (table `calibrations`; triggers refuse any change but
// setting superseded_by once, and the delete of a version in use). Runs refer to the version
// they used. No update.
class CalibrationRepository {
public:
    explicit CalibrationRepository(Connection& c) : c_(c) {}
    std::int64_t insert(const lab::Calibration& cal);  // a new current version; validates first
    // Stores `next` and marks `oldId` superseded by it, in one transaction. Returns next's id.
    std::int64_t supersede(std::int64_t oldId, const lab::Calibration& next);
    // Removes a version that no run refers to and that supersedes nothing (a mistaken fit);
    // otherwise InputError naming the runs / versions that depend on it.
    void remove(std::int64_t id);
    std::optional<lab::Calibration> find(std::int64_t id);
    // The current (not superseded) version for a specimen channel, if any.
    std::optional<lab::Calibration> current(const std::string& code, lab::GaugeChannel channel);
    std::vector<lab::Calibration> forSpecimen(const std::string& code);  // all versions, by id
    std::vector<lab::Calibration> all();

private:
    std::vector<lab::Calibration> query(const std::string& where,
                                        const std::vector<std::string>& args);
    Connection& c_;
};

}  // namespace flutter::db
