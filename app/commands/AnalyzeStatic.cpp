// flutterlab analyze static --specimen P+1520 (--tip-force N | --tip-moment N·m) [--cubic]
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/StructureOptions.h"
#include "core/common/Units.h"
#include "core/structure/StaticSolver.h"

#include <QTextStream>

namespace flutter::app {
namespace {

QJsonObject resultJson(const structure::StaticResult& r) {
    return QJsonObject{{"tip_force_n", r.load.force},
                       {"tip_moment_nm", r.load.moment},
                       {"tip_deflection_m", r.tipDeflection},
                       {"tip_twist_rad", r.tipTwist},
                       {"converged", r.status.converged},
                       {"iterations", r.status.iterations},
                       {"reason", QString::fromStdString(r.status.reason)},
                       {"reason_code", reasonCode(r.status)},
                       {"q", toJson(r.q)}};
}

int runStatic(const QStringList& args) {
    QCommandLineParser p;
    addModelOptions(p);
    p.addOption(
        {"tip-force", "Tip force at mid-chord [N], positive up; A or A:B:STEP for a sweep.", "N"});
    p.addOption(
        {"tip-moment", "Tip moment [N m], positive nose-up; A or A:B:STEP for a sweep.", "NM"});
    p.addOption(
        {"cubic", "Cubic torsional stiffening K22^C (the specimen's fitted value or --k22c)."});
    p.addOption({"k22c", "K22^C [N/m^3] to use with --cubic.", "VALUE"});
    p.addOption({"exact-angle", "Report the tip twist as atan(dw/dy)."});
    if (!parseArgs(p, args, "Static tip-load deflection and twist (thesis 2.5).")) return 0;
    if (!p.isSet("tip-force") && !p.isSet("tip-moment"))
        throw UsageError("give --tip-force and/or --tip-moment");
    if (p.isSet("k22c") && !p.isSet("cubic")) throw UsageError("--k22c needs --cubic");
    const double k22c = optionalDouble(p, "k22c", 0.0);
    // Capped (docs/cli/aeroelastic.md, "Caps") before the model is built.
    const std::vector<double> forces = p.isSet("tip-force")
                                           ? parseRange(p.value("tip-force"), "tip-force")
                                           : std::vector<double>{0.0};
    const std::vector<double> moments = p.isSet("tip-moment")
                                            ? parseRange(p.value("tip-moment"), "tip-moment")
                                            : std::vector<double>{0.0};
    if (forces.size() > 1 && moments.size() > 1)
        throw UsageError("sweep either the force or the moment, not both");
    const structure::StructuralModel m =
        modelFromOptions(p, p.isSet("cubic"), p.isSet("k22c") ? &k22c : nullptr);
    std::vector<structure::TipLoad> loads;
    for (double f : forces)
        for (double mt : moments) loads.push_back({f, mt});
    structure::StaticOptions so;
    so.exactAngle = p.isSet("exact-angle");
    const auto results = structure::loadSweep(m, loads, so);
    bool allConverged = true;
    for (const auto& r : results) allConverged = allConverged && r.status.converged;
    if (p.isSet("json")) {
        QJsonObject o;
        if (results.size() == 1) {
            o = resultJson(results[0]);
        } else {
            QJsonArray a;
            for (const auto& r : results) a.append(resultJson(r));
            o["sweep"] = a;
            o["converged"] = allConverged;
        }
        o["specimen"] = QString::fromStdString(m.specimenCode);
        o["cubic_k22c"] = m.cubicTorsion;
        o["warnings"] = toJson(m.warnings);
        printJson(o);
    } else {
        QTextStream out(stdout);
        out << "force_N  moment_Nm  tip_deflection_mm  tip_twist_deg  converged\n";
        for (const auto& r : results)
            out << r.load.force << "  " << r.load.moment << "  " << units::mToMm(r.tipDeflection)
                << "  " << units::radToDeg(r.tipTwist) << "  "
                << (r.status.converged ? "yes" : "no") << "\n";
    }
    if (!allConverged) {
        for (const auto& r : results)
            if (!r.status.converged) {
                fprintf(stderr, "flutterlab: static solve did not converge: %s\n",
                        r.status.reason.c_str());
                break;
            }
        return 1;
    }
    return 0;
}

RegisterCommand reg{
    {"analyze", "static", "tip-load static deflection and twist", false, &runStatic}};

}  // namespace
}  // namespace flutter::app
