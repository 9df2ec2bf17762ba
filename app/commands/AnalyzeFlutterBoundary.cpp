// flutterlab analyze flutter-boundary --specimen CODE --root-angles-deg 0:20:0.5 [--amplitude-deg
// 0.05]
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroelasticOptions.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/common/Units.h"

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

int runBoundary(const QStringList& args) {
    QCommandLineParser p;
    addAeroelasticOptions(p);
    p.addOption({"root-angles-deg", "Root angles A:B:STEP [deg], continued from 0.", "RANGE"});
    p.addOption(
        {"amplitude-deg", "Small tip-twist amplitude of the boundary [deg] (default 0.05).", "X"});
    if (!parseArgs(p, args, "Nonlinear flutter boundary versus root angle (thesis Figure 20)."))
        return 0;
    if (!p.isSet("root-angles-deg")) throw UsageError("--root-angles-deg is required");
    // Cap (docs/cli/aeroelastic.md, "Caps"): each angle is a harmonic-balance solve, checked
    // before the model is built.
    parseRange(p.value("root-angles-deg"), "root-angles-deg", 1000);
    const auto m = aeroelasticModelFromOptions(p);
    aeroelastic::FlutterBoundaryOptions o;
    o.amplitude = units::degToRad(optionalDouble(p, "amplitude-deg", 0.05));
    const auto r = aeroelastic::flutterBoundary(m, anglesFromOption(p, "root-angles-deg"), o);
    if (p.isSet("json")) {
        QJsonArray a;
        for (const auto& b : r.points)
            a.append(QJsonObject{{"root_angle_deg", units::radToDeg(b.rootAngle)},
                                 {"velocity_mps", b.velocity},
                                 {"frequency_hz", b.frequencyHz},
                                 {"k", b.k},
                                 {"mean_tip_twist_rad", b.lco.tipTwist.mean},
                                 {"far_branch", b.lco.farBranch}});
        printJson(QJsonObject{{"specimen", QString::fromStdString(m.structure().specimenCode)},
                              {"points", a},
                              {"converged", r.status.converged},
                              {"reason", QString::fromStdString(r.status.reason)},
                              {"reason_code", reasonCode(r.status)}});
    } else {
        QTextStream out(stdout);
        out << "root_angle_deg  velocity_mps  frequency_hz  mean_tip_twist_deg\n";
        for (const auto& b : r.points)
            out << units::radToDeg(b.rootAngle) << "  " << b.velocity << "  " << b.frequencyHz
                << "  " << units::radToDeg(b.lco.tipTwist.mean)
                << (b.lco.farBranch ? "  # far branch" : "") << "\n";
    }
    return convergenceExit(r.status.converged, "flutter boundary", r.status.reason);
}

RegisterCommand reg{{"analyze", "flutter-boundary", "nonlinear flutter speed versus root angle",
                     false, &runBoundary}};

}  // namespace
}  // namespace flutter::app
