#pragma once
// The --db option of the `db check|migrate|export` commands (docs/cli/db.md).
#include <QCommandLineParser>
#include <QString>

namespace flutter::app {

void addDbOption(QCommandLineParser& p);
// The --db file; UsageError when it is not given.
QString requireDb(const QCommandLineParser& p);
// InputError "--db = PATH: must be an existing database file" unless PATH is a file or a
// server connection string (for the commands that only read and must not create one).
void requireExistingDbFile(const QString& path);

}  // namespace flutter::app
