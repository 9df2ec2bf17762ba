// flutterlab analyze divergence-simple [--stall-angle-deg 8] [--root-angles-deg 0:4:1] [--q-max 3]
// [--points 61]
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "core/aeroelastic/SimplifiedDivergence.h"
#include "core/common/Units.h"

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

int runDivergenceSimple(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"stall-angle-deg", "Stall angle alpha_s [deg] (default 8, as Figure 5).", "A"});
    p.addOption({"root-angles-deg", "Root angles A:B:STEP [deg] (default 0:4:1).", "RANGE"});
    p.addOption({"q-max", "Largest non-dimensional dynamic pressure Q~ (default 3).", "Q"});
    p.addOption({"points", "Q~ grid points (default 61).", "N"});
    if (!parseArgs(p, args,
                   "Simplified nonlinear divergence (thesis 2.10, (2-74)-(2-80), Figure 5)."))
        return 0;
    const double as = units::degToRad(optionalDouble(p, "stall-angle-deg", 8));
    // Caps (docs/cli/aeroelastic.md, "Caps"): one curve per root angle, each of --points Q~.
    std::vector<double> roots = parseRange(
        p.isSet("root-angles-deg") ? p.value("root-angles-deg") : "0:4:1", "root-angles-deg", 100);
    const int points = optionalCount(p, "points", 61, 2, 10001);
    for (double& a : roots) a = units::degToRad(a);
    const auto curves =
        aeroelastic::simplifiedDivergenceCurves(roots, as, optionalDouble(p, "q-max", 3.0), points);
    if (p.isSet("json")) {
        QJsonArray cs;
        for (const auto& c : curves) {
            QJsonArray pts;
            for (size_t i = 0; i < c.qTilde.size(); ++i) {
                QJsonArray rs;
                for (const auto& r : c.roots[i])
                    rs.append(QJsonObject{
                        {"tip_twist_rad", r.q2}, {"stalled", r.stalled}, {"stable", r.stable}});
                pts.append(QJsonObject{{"q_tilde", c.qTilde[i]}, {"roots", rs}});
            }
            cs.append(
                QJsonObject{{"root_angle_deg", units::radToDeg(c.rootAngle)}, {"points", pts}});
        }
        printJson(QJsonObject{{"stall_angle_deg", units::radToDeg(as)}, {"curves", cs}});
    } else {
        QTextStream out(stdout);
        out << "root_angle_deg  q_tilde  tip_twist_deg (stable roots marked *)\n";
        for (const auto& c : curves)
            for (size_t i = 0; i < c.qTilde.size(); ++i) {
                out << units::radToDeg(c.rootAngle) << "  " << c.qTilde[i];
                for (const auto& r : c.roots[i])
                    out << "  " << units::radToDeg(r.q2) << (r.stable ? "*" : "");
                out << "\n";
            }
    }
    return 0;
}

RegisterCommand reg{{"analyze", "divergence-simple", "simplified nonlinear divergence (Figure 5)",
                     false, &runDivergenceSimple}};

}  // namespace
}  // namespace flutter::app
