// flutterlab analyze nodelines --specimen P-0290 --mode 2
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/StructureOptions.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/ModeShape.h"

#include <QTextStream>

namespace flutter::app {
namespace {

int runNodeLines(const QStringList& args) {
    QCommandLineParser p;
    addModelOptions(p);
    p.addOption({"mode", "Natural mode number, 1 = lowest frequency.", "K"});
    p.addOption({"nx", "Grid points along the span (default 61).", "N"});
    p.addOption({"ny", "Grid points along the chord (default 21).", "N"});
    if (!parseArgs(p, args, "Node lines (w = 0) of a natural mode, as polylines in metres."))
        return 0;
    if (!p.isSet("mode")) throw UsageError("--mode is required");
    // Caps (docs/cli/aeroelastic.md, "Caps"): the grid is sampled for every mode shape.
    const int nx = optionalCount(p, "nx", 61, 2, 1001), ny = optionalCount(p, "ny", 21, 2, 1001);
    const structure::StructuralModel m = modelFromOptions(p);
    const structure::VibrationModes v = structure::freeVibration(m);
    const int k = optionalInt(p, "mode", 1);
    if (k < 1 || k > m.size())
        throw InputError("mode", std::to_string(k), "must lie in 1.." + std::to_string(m.size()));
    const auto grid = structure::sampleModeShape(m, v.shapes.col(k - 1), nx, ny);
    const auto lines = structure::nodeLines(grid);
    if (p.isSet("json")) {
        QJsonArray polylines;
        for (const auto& l : lines) {
            QJsonArray pts;
            for (const auto& pt : l) pts.append(QJsonArray{pt.x(), pt.y()});
            polylines.append(pts);
        }
        printJson(QJsonObject{{"specimen", QString::fromStdString(m.specimenCode)},
                              {"mode", k},
                              {"frequency_hz", v.frequenciesHz(k - 1)},
                              {"length_m", m.length},
                              {"chord_m", m.chord},
                              {"polylines", polylines}});
    } else {
        QTextStream out(stdout);
        out << "# mode " << k << " (" << v.frequenciesHz(k - 1)
            << " Hz): x_m y_m, polylines separated by blank lines\n";
        for (const auto& l : lines) {
            for (const auto& pt : l) out << pt.x() << " " << pt.y() << "\n";
            out << "\n";
        }
    }
    return 0;
}

RegisterCommand reg{{"analyze", "nodelines", "node lines of a natural mode (polylines in metres)",
                     false, &runNodeLines}};

}  // namespace
}  // namespace flutter::app
