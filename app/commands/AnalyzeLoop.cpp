// flutterlab analyze loop --frame FILE.csv [--curve NAME|FILE.json] [--coefficients NAME|FILE.json]
// Predicted C_L/C_M loop of a measured 2-D frame and its loop error (docs/cli/aero.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroJson.h"

#include "core/aero/AeroSetJson.h"
#include "core/aero/FrameLoop.h"
#include "core/common/Units.h"

#include <QCommandLineParser>
#include <QTextStream>

namespace flutter::app {
namespace {

int runLoop(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"frame", "Measured frame CSV (NASA TM-84245 format).", "FILE.csv"});
    p.addOption({"curve", "Static curve set: a built-in name or a JSON file.", "NAME|FILE.json",
                 "naca0012-mcalister-static"});
    p.addOption({"coefficients", "ONERA coefficient set: a built-in name or a JSON file.",
                 "NAME|FILE.json", "appendix-d"});
    p.addOption({"method",
                 "tm (time marching, instantaneous stall coefficients) or hb (harmonic balance).",
                 "tm|hb", "tm"});
    p.addOption({"points", "Loop points per cycle (>= 720).", "N", "720"});
    p.addOption({"cycles", "Cycles marched (tm); the last is reported.", "N", "6"});
    if (!parseArgs(p, args, "Predicted dynamic-stall loop of a 2-D frame and its loop error."))
        return 0;
    if (!p.isSet("frame")) throw UsageError("--frame is required");
    // Caps (docs/cli/aeroelastic.md, "Caps"), checked before the frame is read.
    const int steps = optionalCount(p, "points", 720, 720, 100000);
    const int cycles = optionalCount(p, "cycles", 6, 1, 100);
    const QString method = p.value("method");
    if (method != "tm" && method != "hb") throw UsageError("--method must be tm or hb");
    const auto frame = aero::readAirfoilFrame(p.value("frame").toStdString());
    const auto curves = aero::resolveCurveSet(p.value("curve").toStdString());
    const auto onera = aero::resolveOnera(p.value("coefficients").toStdString());
    aero::FrameLoopOptions o;
    o.method = method == "tm" ? aero::LoopMethod::TimeMarching : aero::LoopMethod::HarmonicBalance;
    o.stepsPerCycle = steps;  // at least 720: the loop error needs it
    o.cycles = cycles;
    const auto loop = aero::predictFrameLoop(frame, curves, onera, o);
    const auto err = aero::loopError(loop, frame);
    if (p.isSet("json")) {
        std::vector<double> deg;
        for (double a : loop.alpha) deg.push_back(units::radToDeg(a));
        printJson(QJsonObject{{"frame", QString::fromStdString(frame.name)},
                              {"method", method},
                              {"curve", QString::fromStdString(curves.name)},
                              {"coefficients", QString::fromStdString(onera.name)},
                              {"reynolds", frame.reynolds()},
                              {"reduced_frequency", frame.reducedFrequency},
                              {"alpha_deg", toJson(deg)},
                              {"cl", toJson(loop.cl)},
                              {"cm", toJson(loop.cm)},
                              {"error", toQtJson(errorJson(err))}});
    } else {
        QTextStream s(stdout);
        s << "frame " << QString::fromStdString(frame.name) << " (" << method << ", curve "
          << QString::fromStdString(curves.name) << ", coefficients "
          << QString::fromStdString(onera.name) << ")\n"
          << "cl error: rms " << err.cl.rms << "  max " << err.cl.max << "  (" << err.cl.points
          << " points)\n"
          << "cm error: rms " << err.cm.rms << "  max " << err.cm.max << "  (" << err.cm.points
          << " points)\n";
    }
    return 0;
}

RegisterCommand reg{{"analyze", "loop",
                     "predicted 2-D dynamic-stall loop of a measured frame and its loop error",
                     false, &runLoop}};

}  // namespace
}  // namespace flutter::app
