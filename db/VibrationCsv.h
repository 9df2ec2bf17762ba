#pragma once
// Vibration tests as CSV (for `flutterlab import vibration`), lab units at the edge:
//   specimen,date,method,mode,frequency_hz,damping_ratio,notes
// one row per mode; consecutive rows with the same specimen, date and method form one test.
// damping_ratio and notes may be empty. All tests are validated first, then written in one
// transaction (all or nothing).
#include "db/Connection.h"

#include <string>
#include <vector>

namespace flutter::db {

std::vector<std::string> vibrationCsvHeader();
// Returns the ids of the stored tests. InputError names the line.
std::vector<std::int64_t> importVibrationCsv(Connection& c, const std::string& text,
                                             const std::string& sourceName = "");

}  // namespace flutter::db
