#pragma once
// Vibration tests as CSV (for `flutterlab import vibration`), lab units at the edge:
//   specimen,date,method,mode,frequency_hz,damping_ratio,notes
// one row per mode; consecutive rows with the same specimen, date and method form one test.
// damping_ratio and notes may be empty. All tests are validated first, then written in one
// transaction (all or nothing).
#include "core/io/Csv.h"
#include "db/Connection.h"

#include <string>
#include <vector>

namespace flutter::db {

std::vector<std::string> vibrationCsvHeader();
// Returns the ids of the stored tests. InputError names the line; an unknown or repeated column,
// an empty or header-only file are refused (docs/database.md, "CSV files").
std::vector<std::int64_t> importVibrationCsv(Connection& c, const std::string& text,
                                             const std::string& sourceName = "");
std::vector<std::int64_t> importVibrationCsv(Connection& c, csv::Reader& in,
                                             const std::string& sourceName = "");
// Reads the file (a UTF-8 byte-order mark and CRLF line ends accepted) and imports it.
std::vector<std::int64_t> importVibrationCsvFile(Connection& c, const std::string& path);

}  // namespace flutter::db
