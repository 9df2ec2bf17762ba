#pragma once
#include "core/lab/LabRecords.h"
#include "db/Connection.h"

#include <optional>
#include <vector>

namespace flutter::db {

// Test series (table `test_series`), unique by name.
class SeriesRepository {
public:
    explicit SeriesRepository(Connection& c) : c_(c) {}
    std::int64_t insert(const lab::TestSeries& s);  // validates first
    // Replaces the stored series s.id (name, specimen, kind, ...); validates like insert;
    // InputError when the id is unknown or the new name is taken; ConflictError
    // (db/RowVersion.h) when s.rowVersion is no longer the stored version. Returns the new one.
    std::int64_t update(const lab::TestSeries& s);
    // Removes a series; refuses (InputError naming them) while runs, airfoil frames or
    // coefficient sets refer to it.
    void remove(std::int64_t id);
    std::optional<lab::TestSeries> find(const std::string& name);
    std::optional<lab::TestSeries> find(std::int64_t id);
    std::vector<lab::TestSeries> forSpecimen(const std::string& code);
    std::vector<lab::TestSeries> all();

private:
    std::vector<lab::TestSeries> query(const char* where, const std::string* arg);
    Connection& c_;
};

}  // namespace flutter::db
