// flutterlab import runs --db FILE CSV: test series and wind-tunnel runs (runs CSV), all or nothing
// (docs/cli/db.md). Also spelled `import run` (the alias table in CommandRegistry.cpp).
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    return importCsvEntity(db::CsvEntity::Runs, "test series and wind-tunnel runs (runs CSV)",
                           args);
}

RegisterCommand reg{{"import", "runs", "test series and wind-tunnel runs (CSV)", false, &run}};

}  // namespace
}  // namespace flutter::app
