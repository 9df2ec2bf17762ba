#pragma once
// Every stored record checked against today's rules (docs/database.md, "Validation"). Records
// stored before a rule existed may break it: they stay readable and exportable, and
// `flutterlab db check` lists each with the rule it breaks.
#include "db/Connection.h"

#include <string>
#include <vector>

namespace flutter::db {

struct RecordProblem {
    std::string record;  // "specimen P-0290", "run id 7", "material 'AS4'"
    std::string rule;    // the validation message: field = value: rule
};

// Reads every record of a database of the latest schema and validates it (its own rules and
// the ones that need the database); never writes. Ordered by record family, then as stored.
std::vector<RecordProblem> checkRecords(Connection& c);

}  // namespace flutter::db
