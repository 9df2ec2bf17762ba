// flutterlab analyze flutter-boundary --specimen CODE --root-angles-deg 0:20:0.5
//   [--amplitude-deg 0.05] [--no-continued] [--eigenvalues tracked|dense]
//   [--harmonics H] [--hb thesis|aft] [--hb-samples N]
// The stability boundary per root angle: the model's first instability (the boundary) and every
// branch of flutter started at an onset there, with today's branch continued from the
// zero-root-angle U-g point among them (core/aeroelastic/StabilityBoundary.h).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroelasticOptions.h"
#include "app/commands/StabilityJson.h"
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/common/Units.h"
#include "core/io/NumberText.h"

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

using namespace aeroelastic;

void addOptions(QCommandLineParser& p) {
    addAeroelasticOptions(p);
    addHbOptions(p);
    p.addOption({"root-angles-deg", "Root angles A:B:STEP [deg].", "RANGE"});
    p.addOption({"amplitude-deg",
                 "Small tip-twist amplitude of the torsion-like cycles [deg] (default 0.05).",
                 "X"});
    p.addOption({"no-continued",
                 "Leave out the branch continued from the zero-root-angle U-g point (faster)."});
    p.addOption({"eigenvalues",
                 "How the linearisation's eigenvalues are followed: tracked (default) or dense "
                 "(every eigenvalue at every point, about ten times slower).",
                 "HOW"});
}

StabilityBoundaryOptions boundaryOptions(const QCommandLineParser& p) {
    StabilityBoundaryOptions o;
    o.twistAmplitude = units::degToRad(optionalDouble(p, "amplitude-deg", 0.05));
    o.continued.amplitude = o.twistAmplitude;
    o.continuedBranch = !p.isSet("no-continued");
    o.continued.hb = hbSettingsFromOptions(p);  // the continued branch and the onsets' cycles
    const QString how = p.value("eigenvalues");
    if (!how.isEmpty() && how != "tracked" && how != "dense")
        throw UsageError("--eigenvalues must be tracked or dense, not '" + how.toStdString() + "'");
    if (how == "dense") o.instability.method = EigenvalueMethod::Dense;
    o.validate();
    return o;
}

QJsonObject continuedJson(const FlutterBoundaryResult& r, bool computed) {
    QJsonArray a;
    for (const auto& b : r.points)
        a.append(QJsonObject{{"root_angle_deg", units::radToDeg(b.rootAngle)},
                             {"velocity_mps", b.velocity},
                             {"frequency_hz", b.frequencyHz},
                             {"k", b.k},
                             {"mean_tip_twist_rad", b.lco.tipTwist.mean},
                             {"far_branch", b.lco.farBranch}});
    return QJsonObject{
        {"computed", computed},
        {"points", a},
        {"converged", computed && r.status.converged},
        {"reason", QString::fromStdString(computed ? r.status.reason : "not computed")},
        {"reason_code", computed ? reasonCode(r.status) : QString("skipped")}};
}

void printText(const StabilityBoundaryResult& r) {
    QTextStream out(stdout);
    out << "# first instability (the stability boundary) and the branches of flutter started at\n"
           "# each root angle (their small cycles; * the lowest)\n";
    out << "root_angle_deg  velocity_mps  frequency_hz  kind  origin\n";
    for (const auto& pt : r.points) {
        const double deg = units::radToDeg(pt.rootAngle);
        if (const auto* i = pt.instability.first())
            out << "# first instability at " << deg << " deg: " << i->velocity << " m/s, "
                << i->frequencyHz << " Hz, " << QString::fromStdString(toString(i->kind)) << "\n";
        if (pt.branches.empty())
            out << deg << "  -  -  none  # " << QString::fromStdString(pt.instability.status.reason)
                << "\n";
        for (const auto& b : pt.branches)
            out << deg << "  " << b.velocity << "  " << b.frequencyHz << "  "
                << QString::fromStdString(toString(b.kind)) << "  "
                << QString::fromStdString(b.origin) << (b.first ? "  *" : "")
                << (b.status.converged ? ""
                                       : "  # cycle: " + QString::fromStdString(b.status.reason))
                << "\n";
    }
    if (!r.continued.status.converged && !r.continued.status.reason.empty())
        out << "# continued branch: " << QString::fromStdString(r.continued.status.reason) << "\n";
}

int runBoundary(const QStringList& args) {
    QCommandLineParser p;
    addOptions(p);
    if (!parseArgs(p, args,
                   "Stability boundary versus root angle: the first instability of the steady "
                   "branch and the branches of flutter started there (thesis Figure 20)."))
        return 0;
    if (!p.isSet("root-angles-deg")) throw UsageError("--root-angles-deg is required");
    const auto o = boundaryOptions(p);
    // Cap (docs/cli/aeroelastic.md, "Caps"): each angle is a first-instability search and
    // harmonic-balance solves, checked before the model is built.
    parseRange(p.value("root-angles-deg"), "root-angles-deg", 1000);
    const auto m = aeroelasticModelFromOptions(p);
    const auto r = stabilityBoundary(m, anglesFromOption(p, "root-angles-deg"), o);
    if (p.isSet("json")) {
        QJsonArray a;
        for (const auto& pt : r.points) a.append(boundaryPointJson(pt));
        printJson(QJsonObject{{"specimen", QString::fromStdString(m.structure().specimenCode)},
                              {"points", a},
                              {"continued", continuedJson(r.continued, o.continuedBranch)},
                              {"hb", hbSettingsJson(o.continued.hb)},
                              {"converged", r.status.converged},
                              {"reason", QString::fromStdString(r.status.reason)},
                              {"reason_code", reasonCode(r.status)}});
    } else {
        printText(r);
    }
    std::string reason = r.status.reason;
    for (const auto& pt : r.points)
        if (!pt.instability.status.converged) {
            reason = "at " + numtext::significant(units::radToDeg(pt.rootAngle), 6) +
                     " deg: " + pt.instability.status.reason;
            break;
        }
    return convergenceExit(r.status.converged, "stability boundary", reason);
}

RegisterCommand reg{{"analyze", "flutter-boundary",
                     "stability boundary versus root angle (first instability, every branch)",
                     false, &runBoundary}};

}  // namespace
}  // namespace flutter::app
