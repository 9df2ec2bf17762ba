// flutterlab import static --db FILE CSV: static tests and their points (static-points CSV), all or
// nothing (docs/cli/db.md). Also spelled `import static-points` (the alias table in
// CommandRegistry.cpp).
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    return importCsvEntity(db::CsvEntity::StaticPoints,
                           "static tests and their points (static-points CSV)", args);
}

RegisterCommand reg{{"import", "static", "static tests and their points (CSV)", false, &run}};

}  // namespace
}  // namespace flutter::app
