#pragma once
#include "core/lab/LabRecords.h"
#include "db/Connection.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// Sampled signals of a run (table `time_histories`): the samples are one BLOB of
// little-endian IEEE-754 float64 values, written by one prepared statement in one transaction.
class TimeHistoryRepository {
public:
    explicit TimeHistoryRepository(Connection& c) : c_(c) {}
    std::int64_t store(const lab::TimeHistory& h);  // validates first; unique per (run, channel)
    std::optional<lab::TimeHistory> load(std::int64_t runId, const std::string& channel);
    std::vector<std::string> channels(std::int64_t runId);

    // The BLOB encoding (exposed for tests): 8 bytes per sample, least significant byte first.
    static std::string encode(const std::vector<double>& samples);
    static std::vector<double> decode(const void* data, size_t bytes);

private:
    Connection& c_;
};

}  // namespace flutter::db
