#pragma once
// The --db option of the `db check|migrate|export` commands (docs/cli/db.md).
#include <QCommandLineParser>
#include <QString>

namespace flutter::app {

void addDbOption(QCommandLineParser& p);
// The --db file; UsageError when it is not given.
QString requireDb(const QCommandLineParser& p);

}  // namespace flutter::app
