// flutterlab import frame --db FILE CSV: one 2-D airfoil frame (NASA TM-84245 frame CSV), all or
// nothing (docs/cli/db.md).
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    return importCsvEntity(db::CsvEntity::Frame, "one 2-D airfoil frame (NASA TM-84245 frame CSV)",
                           args);
}

RegisterCommand reg{
    {"import", "frame", "one 2-D airfoil frame (NASA TM-84245 frame CSV)", false, &run}};

}  // namespace
}  // namespace flutter::app
