#include "app/commands/SimulateOptions.h"

#include "app/CliOptions.h"

namespace flutter::app {

void addSimulateOptions(QCommandLineParser& p) {
    p.addOption({"db", "The FlutterLab database file (the specimen must be stored).", "FILE"});
    p.addOption({"specimen", "Specimen code, e.g. W-0290.", "CODE"});
    p.addOption({"seed", "Seed of the simulated noise.", "N"});
}

std::string simulatedSpecimen(const QCommandLineParser& p) {
    for (const char* o : {"db", "specimen"})
        if (!p.isSet(o)) throw UsageError(std::string("--") + o + " is required");
    return p.value("specimen").toStdString();
}

unsigned seedOf(const QCommandLineParser& p, unsigned fallback) {
    const int s = optionalInt(p, "seed", int(fallback));
    if (s < 0) throw UsageError("--seed must be >= 0");
    return unsigned(s);
}

}  // namespace flutter::app
