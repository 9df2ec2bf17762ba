#pragma once
#include "core/lab/LabRecords.h"
#include "db/Connection.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// Vibration tests, their modes, node-line points and measured mode-shape points (tables
// `vibration_tests`, `vibration_modes`, `node_line_points`, `vibration_mode_points`).
class VibrationRepository {
public:
    explicit VibrationRepository(Connection& c) : c_(c) {}
    std::int64_t insert(const lab::VibrationTest& t);  // validates; one transaction
    // Replaces the stored test t.id: its fields, modes, node lines and shape points, in one
    // transaction; validates like insert; InputError when the id is unknown.
    // ConflictError (db/RowVersion.h) when t.rowVersion is no longer the stored version.
    // Returns the new version.
    std::int64_t update(const lab::VibrationTest& t);
    // Removes a test with its modes, node lines and shape points; InputError when unknown.
    void remove(std::int64_t id);
    std::optional<lab::VibrationTest> find(std::int64_t id);
    std::vector<lab::VibrationTest> forSpecimen(const std::string& code);  // by id
    std::vector<lab::VibrationTest> all();                                 // by id

private:
    std::vector<lab::VibrationTest> query(const char* where, const std::string* arg);
    void insertModes(std::int64_t testId, const lab::VibrationTest& t);
    Connection& c_;
};

}  // namespace flutter::db
