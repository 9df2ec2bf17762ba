#pragma once
// CSV import and export per entity, in lab units at the edges (headers name the unit; see
// docs/database.md for every header). An import reads, validates and stores one row at a time
// inside one transaction: on any error nothing is written. A file with no data row (empty, or
// only its header) is refused (docs/database.md, "CSV files").
#include "db/Connection.h"

#include <istream>
#include <string>
#include <vector>

namespace flutter::db {

enum class CsvEntity {
    Materials,
    Specimens,
    Gauges,
    StaticPoints,
    Runs,
    Frame,
    ModeShapes,
    CubicTorsionFits  // the fitted K22^C stored with each specimen (after the static tests)
};

// "materials", "specimens", "gauges", "static-points", "runs", "frame", "mode-shapes",
// "k22c-fits".
std::string toString(CsvEntity e);
CsvEntity csvEntityFromString(const std::string& s);  // InputError for an unknown entity
const std::vector<CsvEntity>& allCsvEntities();

// The header an export writes (and an import accepts; the materials and specimens importers
// also accept the resources/*.csv formats, the frame importer the NASA frame format).
std::vector<std::string> csvHeader(CsvEntity e);

struct ImportResult {
    CsvEntity entity = CsvEntity::Materials;
    int records = 0;  // rows (materials, specimens, gauges, points, runs, shape points) or 1 frame
    int simulated =
        0;  // of those, records marked simulated (static points of simulated tests, runs)
};

// Imports `text`. `sourceName` (a file name) names the frame ("frame_8019.csv" → "8019") and
// prefixes error messages. Throws InputError (bad data) or DbError; nothing written then.
ImportResult importCsv(Connection& c, CsvEntity e, const std::string& text,
                       const std::string& sourceName = "");
// Reads the stream row by row and imports each row as it is read (validated, then stored in the
// import's one transaction), so that memory does not grow with the file.
ImportResult importCsvStream(Connection& c, CsvEntity e, std::istream& in,
                             const std::string& sourceName = "");
// Streams the file through importCsvStream.
ImportResult importCsvFile(Connection& c, CsvEntity e, const std::string& path);

// Exports every stored record of the entity (Frame: use exportFrameCsv).
std::string exportCsv(Connection& c, CsvEntity e);
std::string exportFrameCsv(Connection& c, const std::string& frameName);

// Number formatting of the exports: 17 significant digits for SI values written unconverted
// (exact round trip), 15 for converted lab-unit values (round trip to the printed digits).
std::string formatExact(double v);
std::string formatLab(double v);

}  // namespace flutter::db
