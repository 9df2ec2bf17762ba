#pragma once
#include "core/lab/LabRecords.h"
#include "db/Connection.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// Where a stored time history came from (column `origin`): imported from a file or given whole
// (`import signal` may replace it), or recorded by FlutterLab's acquisition chunk by chunk
// while its run was running (immutable once the run is complete).
enum class HistoryOrigin { Imported, Recorded };
const char* historyOriginWord(HistoryOrigin o);  // "imported", "recorded"

// One stored channel's header (table `time_histories`, schema 5).
struct StoredHistoryInfo {
    std::int64_t id = 0;
    std::int64_t runId = 0;
    std::string channel, unit;
    double sampleRate = 0;
    std::int64_t samples = 0;  // total over its chunks
    std::int64_t chunks = 0;
    HistoryOrigin origin = HistoryOrigin::Imported;
};

// Sampled signals of a run. A channel is a header row in `time_histories` and its samples in
// `time_history_chunks`, each chunk a BLOB of little-endian IEEE-754 float64 values
// (docs/database.md, "Time histories"). store() writes a whole record (one chunk) in one
// transaction; beginRecorded() + append() write a recording as it arrives, each append in its
// own short transaction (or the caller's), so a crash loses at most the chunk being written.
class TimeHistoryRepository {
public:
    explicit TimeHistoryRepository(Connection& c) : c_(c) {}
    // A whole (imported) record; validates first; unique per (run, channel).
    std::int64_t store(const lab::TimeHistory& h);
    // Loads a channel, its chunks checked: contiguous, and their sum equal to the header's
    // total (DbError naming the history otherwise).
    std::optional<lab::TimeHistory> load(std::int64_t runId, const std::string& channel);
    std::vector<std::string> channels(std::int64_t runId);
    std::optional<StoredHistoryInfo> info(std::int64_t runId, const std::string& channel);

    // The appending writer: a recorded channel's header with no samples yet (validated as a
    // record without samples; unique per (run, channel)), then its chunks in order.
    std::int64_t beginRecorded(std::int64_t runId, const std::string& channel,
                               const std::string& unit, double sampleRate);
    // Appends a chunk (n > 0 finite samples) to the history `historyId` in one transaction (a
    // part of the caller's when one is open). Returns the history's new total.
    std::int64_t append(std::int64_t historyId, const double* samples, std::size_t n);

    // The BLOB encoding (exposed for tests): 8 bytes per sample, least significant byte first.
    static std::string encode(const std::vector<double>& samples);
    static std::string encode(const double* samples, std::size_t n);
    static std::vector<double> decode(const void* data, size_t bytes);

private:
    std::int64_t insertHeader(const lab::TimeHistory& h, HistoryOrigin origin);
    void insertChunk(std::int64_t historyId, std::int64_t firstSample, const double* samples,
                     std::size_t n);
    Connection& c_;
};

}  // namespace flutter::db
