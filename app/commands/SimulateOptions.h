#pragma once
// Options shared by the `simulate static|vibration|series` commands: the simulated test rig
// (never data; everything it stores is marked simulated; docs/cli/acquisition.md).
#include <QCommandLineParser>
#include <string>

namespace flutter::app {

// Adds --db, --specimen and --seed.
void addSimulateOptions(QCommandLineParser& p);
// The --specimen code; UsageError unless --db and --specimen are given.
std::string simulatedSpecimen(const QCommandLineParser& p);
// The --seed of the simulated noise (fallback when not given); UsageError when negative.
unsigned seedOf(const QCommandLineParser& p, unsigned fallback);

}  // namespace flutter::app
