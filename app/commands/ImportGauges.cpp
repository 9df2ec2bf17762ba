// flutterlab import gauges --db FILE CSV: strain gauges (gauges CSV), all or nothing
// (docs/cli/db.md).
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    return importCsvEntity(db::CsvEntity::Gauges, "strain gauges (gauges CSV)", args);
}

RegisterCommand reg{{"import", "gauges", "strain gauges (CSV)", false, &run}};

}  // namespace
}  // namespace flutter::app
