// flutterlab import materials --db FILE CSV: ply and isotropic materials (materials CSV), all or
// nothing (docs/cli/db.md).
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    return importCsvEntity(db::CsvEntity::Materials, "ply and isotropic materials (materials CSV)",
                           args);
}

RegisterCommand reg{{"import", "materials", "ply and isotropic materials (CSV)", false, &run}};

}  // namespace
}  // namespace flutter::app
