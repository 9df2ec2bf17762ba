#pragma once
// A whole specimen with all its tests as one JSON document (format "flutterlab-specimen",
// version 1; SI values, keys name the unit). Holds the specimen, the materials it uses, its
// strain gauges, static tests with points, calibration versions, vibration tests with modes
// and node lines, and its test series with their runs. Time histories are not included
// (they stay in the database; see docs/database.md).
#include "core/io/Json.h"
#include "db/Connection.h"

#include <string>

namespace flutter::db {

Json specimenToJson(Connection& c, const std::string& code);
std::string exportSpecimenJson(Connection& c, const std::string& code);  // pretty-printed

// Imports a document written by exportSpecimenJson, in one transaction. Materials already
// stored must be identical; the specimen must not exist yet. Ids (calibrations, gauges,
// static tests) are remapped. Returns the specimen code.
std::string importSpecimenJson(Connection& c, const std::string& text);

}  // namespace flutter::db
