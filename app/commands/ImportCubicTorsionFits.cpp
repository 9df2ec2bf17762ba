// flutterlab import k22c-fits --db FILE CSV: the fitted K22^C of each specimen with its
// standard error, modes and static tests (k22c-fits CSV, as db export writes it; import the
// static points first), all or nothing (docs/cli/db.md).
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    return importCsvEntity(db::CsvEntity::CubicTorsionFits,
                           "fitted K22^C of the specimens (k22c-fits CSV)", args);
}

RegisterCommand reg{
    {"import", "k22c-fits", "fitted K22^C with its static tests (CSV)", false, &run}};

}  // namespace
}  // namespace flutter::app
