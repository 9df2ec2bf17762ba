#pragma once
// Time-history CSV files (docs/calibration.md §4, "Time histories"):
//
//   # Run 12, W-0290, alpha_R = 5 deg          <- free note
//   # sample_rate_hz: 1000                     <- settings: "# key: value" or "# key = value"
//   # units: time=s, bending=V, torsion=V
//   time,bending,torsion
//   0.000,0.01234,-0.00211
//   ...
//
// Settings: sample_rate_hz (or sample_rate), units (name=unit pairs; time in s or ms),
// start_time_s, simulated (true/false). A header row names the columns; a column called
// time (or t, time_s, time_ms) is the time. Without a time column, sample_rate_hz is required.
// Each record is one line; its fields are split by csv::splitLine (core/io/Csv.h): blanks around a
// field are dropped, and a field may be quoted ("bending, left"), a doubled quote standing for one.
// "Bare" files have no header row: the first line already holds numbers; the first column is
// the time and the others are channels named by the options (two-column default: "signal").
// Sampling must be uniform: each time must lie within half a step of t0 + i dt, where dt is
// 1/sample_rate_hz, or (no rate stated) the first step; with no stated rate the importer then
// refines the rate by least squares over all times. Errors are InputError naming the line.
#include "core/numerics/SolverStatus.h"
#include "core/signal/TimeHistory.h"

#include <cstdint>
#include <istream>
#include <memory>
#include <string>
#include <vector>

namespace flutter::signal {

struct TimeHistoryCsvOptions {
    std::vector<std::string> bareChannelNames;  // names of the value columns of a bare file
    double sampleRateHz = 0;                    // overrides/replaces the file's rate when > 0
    std::size_t chunkFrames = 8192;             // rows per chunk when importing
};

// Streams a time-history CSV: the header is read on construction, then rows in chunks.
class TimeHistoryCsvReader {
public:
    TimeHistoryCsvReader(const std::string& path, const TimeHistoryCsvOptions& options = {});
    // Reads from a stream (e.g. an istringstream); `sourceName` prefixes error messages.
    TimeHistoryCsvReader(std::unique_ptr<std::istream> in, std::string sourceName,
                         const TimeHistoryCsvOptions& options = {}, std::uint64_t totalBytes = 0);
    ~TimeHistoryCsvReader();
    TimeHistoryCsvReader(const TimeHistoryCsvReader&) = delete;
    TimeHistoryCsvReader& operator=(const TimeHistoryCsvReader&) = delete;

    // Names, units, rate, start time and notes; no samples.
    const TimeHistory& header() const;
    // Appends up to maxFrames rows to out[channel] (out is resized to the channel count);
    // returns the number of rows read, 0 at the end of the file.
    std::size_t readChunk(std::size_t maxFrames, std::vector<std::vector<double>>& out);
    std::size_t framesRead() const;
    // Fraction of the input consumed (bytes), or -1 when the size is unknown.
    double fractionRead() const;
    // Least-squares rate over the times read so far (the header rate when there is no time column).
    double fittedSampleRateHz() const;
    bool sampleRateStated() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Imports a whole file, in chunks, calling progress(fraction, message) after each; throws
// Cancelled when it returns false.
TimeHistory readTimeHistoryCsv(const std::string& path, const TimeHistoryCsvOptions& options = {},
                               const ProgressCallback& progress = nullptr);
TimeHistory parseTimeHistoryCsv(const std::string& text, const TimeHistoryCsvOptions& options = {},
                                const ProgressCallback& progress = nullptr);
// Writes the headed format (time column, settings lines); round-trips through the reader.
std::string formatTimeHistoryCsv(const TimeHistory& h);

}  // namespace flutter::signal
