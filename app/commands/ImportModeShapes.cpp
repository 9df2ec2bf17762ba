// flutterlab import mode-shapes --db FILE CSV: measured mode-shape points of stored vibration tests
// (mode-shapes CSV), all or nothing (docs/cli/db.md).
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    return importCsvEntity(db::CsvEntity::ModeShapes,
                           "measured mode-shape points of stored vibration tests (mode-shapes CSV)",
                           args);
}

RegisterCommand reg{{"import", "mode-shapes",
                     "measured mode-shape points of stored vibration tests (CSV: test, mode, x_mm, "
                     "y_mm, amplitude)",
                     false, &run}};

}  // namespace
}  // namespace flutter::app
