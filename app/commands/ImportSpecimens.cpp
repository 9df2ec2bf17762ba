// flutterlab import specimens --db FILE CSV: specimens (specimens CSV), all or nothing
// (docs/cli/db.md).
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    return importCsvEntity(db::CsvEntity::Specimens, "specimens (specimens CSV)", args);
}

RegisterCommand reg{{"import", "specimens", "specimens (CSV)", false, &run}};

}  // namespace
}  // namespace flutter::app
