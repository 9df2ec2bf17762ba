// flutterlab analyze ug --specimen CODE [--modes 2] [--k-min K] [--k-max K] [--k-points N]
// [--structural-damping G]
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroelasticOptions.h"
#include "core/aeroelastic/UgFlutter.h"

#include <QJsonArray>
#include <QTextStream>
#include <cmath>

namespace flutter::app {
namespace {

QJsonValue finiteOrNull(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

int runUg(const QStringList& args) {
    QCommandLineParser p;
    addAeroelasticOptions(p);
    p.addOption({"k-min", "Smallest reduced frequency of the sweep (default 0.02).", "K"});
    p.addOption({"k-max", "Largest reduced frequency (default 3).", "K"});
    p.addOption({"k-points", "Log-spaced sweep points (default 160).", "N"});
    p.addOption(
        {"structural-damping", "Structural damping g_s: flutter where g = g_s (default 0).", "G"});
    if (!parseArgs(p, args, "Linear flutter (U-g method) and divergence (thesis 2.8, model.md 8)."))
        return 0;
    aeroelastic::UgOptions o;
    // Cap (docs/cli/aeroelastic.md, "Caps"), the core's own, checked before the model is built.
    o.kPoints = optionalCount(p, "k-points", o.kPoints, 3, 100000);
    const auto m = aeroelasticModelFromOptions(p);
    o.kMin = optionalDouble(p, "k-min", o.kMin);
    o.kMax = optionalDouble(p, "k-max", o.kMax);
    o.structuralDamping = optionalDouble(p, "structural-damping", 0.0);
    const aeroelastic::UgResult r = aeroelastic::analyzeUg(m, o);
    if (p.isSet("json")) {
        QJsonArray fl, br;
        for (const auto& f : r.flutter)
            fl.append(QJsonObject{{"velocity_mps", f.velocity},
                                  {"frequency_hz", f.frequencyHz},
                                  {"k", f.k},
                                  {"branch", f.branch},
                                  {"branch_mode", QString::fromStdString(f.branchMode)}});
        for (const auto& b : r.branches) {
            QJsonArray pts;
            for (const auto& q : b.points)
                pts.append(QJsonObject{{"k", q.k},
                                       {"velocity_mps", finiteOrNull(q.velocity)},
                                       {"frequency_hz", finiteOrNull(q.frequencyHz)},
                                       {"damping", finiteOrNull(q.damping)}});
            br.append(QJsonObject{{"index", b.index},
                                  {"start_mode", QString::fromStdString(b.startMode)},
                                  {"points", pts}});
        }
        printJson(
            QJsonObject{{"specimen", QString::fromStdString(m.structure().specimenCode)},
                        {"modes", m.size()},
                        {"flutter", fl},
                        {"divergence_mps",
                         r.divergenceVelocity ? QJsonValue(*r.divergenceVelocity) : QJsonValue()},
                        {"branches", br},
                        {"reason", QString::fromStdString(r.status.reason)},
                        {"reason_code", reasonCode(r.status)}});
    } else {
        QTextStream out(stdout);
        out << "specimen " << QString::fromStdString(m.structure().specimenCode) << ", " << m.size()
            << " modes\n";
        for (const auto& f : r.flutter)
            out << "flutter: U = " << f.velocity << " m/s, f = " << f.frequencyHz
                << " Hz, k = " << f.k << ", branch " << f.branch << " ("
                << QString::fromStdString(f.branchMode) << ")\n";
        if (r.flutter.empty()) out << "flutter: none in the k range\n";
        if (r.divergenceVelocity)
            out << "divergence: U = " << *r.divergenceVelocity << " m/s\n";
        else
            out << "divergence: none\n";
    }
    return 0;
}

RegisterCommand reg{{"analyze", "ug", "linear flutter (U-g) and divergence speeds", false, &runUg}};

}  // namespace
}  // namespace flutter::app
