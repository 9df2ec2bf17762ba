// flutterlab analyze steady --specimen CODE --velocity V (--root-angle-deg A | --root-angles-deg
// A:B:STEP)
//   or --root-angle-deg A --velocities A:B:STEP (a line of constant root angle)
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroelasticOptions.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/common/Units.h"
#include "core/io/NumberText.h"

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

int runSteady(const QStringList& args) {
    QCommandLineParser p;
    addAeroelasticOptions(p);
    p.addOption({"velocity", "Air speed [m/s].", "V"});
    p.addOption({"velocities", "Air speeds A:B:STEP [m/s] (with --root-angle-deg).", "RANGE"});
    p.addOption({"root-angle-deg", "Root angle of attack [deg].", "A"});
    p.addOption({"root-angles-deg", "Root angles A:B:STEP [deg] (with --velocity).", "RANGE"});
    if (!parseArgs(p, args, "Steady nonlinear aeroelastic deflection (thesis 2.10, Figure 18)."))
        return 0;
    const bool vLine = p.isSet("velocities"), aLine = p.isSet("root-angles-deg");
    if (vLine && aLine) throw UsageError("give --velocities or --root-angles-deg, not both");
    if (vLine ? !p.isSet("root-angle-deg") : !p.isSet("velocity"))
        throw UsageError(vLine ? "--velocities needs --root-angle-deg" : "--velocity is required");
    if (!vLine && !aLine && !p.isSet("root-angle-deg"))
        throw UsageError("give --root-angle-deg or --root-angles-deg");
    if (vLine && p.isSet("velocity")) throw UsageError("give --velocity or --velocities, not both");
    // Caps (docs/cli/aeroelastic.md, "Caps"), checked before the model is built.
    if (vLine) parseRange(p.value("velocities"), "velocities");
    if (aLine) parseRange(p.value("root-angles-deg"), "root-angles-deg");
    const auto m = aeroelasticModelFromOptions(p);
    std::vector<aeroelastic::SteadyPoint> pts;
    if (vLine) {
        const double a = anglesFromOption(p, "root-angle-deg").front();
        pts =
            aeroelastic::steadyOverVelocity(m, a, parseRange(p.value("velocities"), "velocities"));
    } else {
        const double v = requireDouble(p, "velocity");
        pts = aeroelastic::steadyOverRootAngle(
            m, v, anglesFromOption(p, aLine ? "root-angles-deg" : "root-angle-deg"));
    }
    bool all = true;
    std::string reason;
    for (const auto& s : pts)
        if (!s.status.converged && all) {
            all = false;
            reason = s.status.reason + " at U = " + numtext::shortest(s.velocity) +
                     " m/s, root angle " + numtext::significant(units::radToDeg(s.rootAngle), 6) +
                     " deg";
        }
    if (p.isSet("json")) {
        QJsonArray a;
        for (const auto& s : pts)
            a.append(QJsonObject{
                {"velocity_mps", s.velocity},
                {"root_angle_deg", units::radToDeg(s.rootAngle)},
                {"tip_deflection_m", s.tipDeflection},
                {"tip_twist_rad", s.tipTwist},
                {"stall_start_xi", s.stallStartXi < 0 ? QJsonValue() : QJsonValue(s.stallStartXi)},
                {"stalled_fraction", s.stalledFraction},
                {"q", toJson(s.q)},
                {"converged", s.status.converged},
                {"iterations", s.status.iterations},
                {"reason", QString::fromStdString(s.status.reason)},
                {"reason_code", reasonCode(s.status)}});
        printJson(QJsonObject{{"specimen", QString::fromStdString(m.structure().specimenCode)},
                              {"points", a},
                              {"converged", all}});
    } else {
        QTextStream out(stdout);
        out << "velocity_mps  root_angle_deg  tip_deflection_mm  tip_twist_deg  stall_from_xi  "
               "converged\n";
        for (const auto& s : pts)
            out << s.velocity << "  " << units::radToDeg(s.rootAngle) << "  "
                << units::mToMm(s.tipDeflection) << "  " << units::radToDeg(s.tipTwist) << "  "
                << (s.stallStartXi < 0 ? QString("-") : QString::number(s.stallStartXi)) << "  "
                << (s.status.converged ? "yes" : "no") << "\n";
    }
    return convergenceExit(all, "steady deflection", reason);
}

RegisterCommand reg{{"analyze", "steady", "steady nonlinear aeroelastic deflection (mean rows)",
                     false, &runSteady}};

}  // namespace
}  // namespace flutter::app
