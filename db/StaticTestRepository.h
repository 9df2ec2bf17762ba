#pragma once
#include "core/lab/LabRecords.h"
#include "db/Connection.h"

#include <optional>
#include <vector>

namespace flutter::db {

// Static tests and their points (tables `static_tests`, `static_points`).
class StaticTestRepository {
public:
    explicit StaticTestRepository(Connection& c) : c_(c) {}
    // Validates, then stores the test and all its points (caller's transaction, or its own).
    std::int64_t insert(const lab::StaticTest& t);
    // Appends points to a stored test (validated together with the existing ones).
    void addPoints(std::int64_t testId, const std::vector<lab::StaticTestPoint>& points);
    // Replaces the stored test t.id (fields and all its points) in one transaction; validates
    // like insert; InputError when the id is unknown. Writes nothing when invalid.
    // ConflictError (db/RowVersion.h) when t.rowVersion is no longer the stored version.
    // Returns the new version.
    std::int64_t update(const lab::StaticTest& t);
    // Removes a test and its points; refuses (InputError naming them) while calibrations refer to
    // it.
    void remove(std::int64_t id);
    std::optional<lab::StaticTest> find(std::int64_t id);               // with points
    std::vector<lab::StaticTest> forSpecimen(const std::string& code);  // with points
    std::vector<lab::StaticTest> all();
    std::optional<std::int64_t> findId(const std::string& code, const std::string& label);

private:
    std::vector<lab::StaticTest> query(const char* where, const std::string* arg);
    Connection& c_;
};

}  // namespace flutter::db
