// flutterlab analyze onsets --specimen CODE --root-angle-deg A [--verify]
//   [--twist-amplitudes-deg 0.05:8.05:1] [--bending-amplitudes-m 0.0001:0.0601:0.01]
// Every onset of instability of the steady branch at one root angle (model.md §11) and the
// limit-cycle line started at each Hopf onset, sub- or supercritical
// (core/aeroelastic/StabilityBoundary.h, lcoLinesFromOnsets).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroelasticOptions.h"
#include "app/commands/StabilityJson.h"
#include "core/aeroelastic/LcoVerification.h"
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

using namespace aeroelastic;

void addOptions(QCommandLineParser& p) {
    addAeroelasticOptions(p);
    p.addOption({"root-angle-deg", "Root angle [deg].", "A"});
    p.addOption({"twist-amplitudes-deg",
                 "Tip-twist amplitudes of the lines from torsion-like onsets [deg], A:B:STEP "
                 "(default 0.05:8.05:1, far enough for the swing to reach the stall breaks).",
                 "RANGE"});
    p.addOption({"bending-amplitudes-m",
                 "Tip-deflection amplitudes of the lines from bending-like onsets [m], A:B:STEP "
                 "(default 0.0001:0.0601:0.01).",
                 "RANGE"});
    p.addOption({"verify",
                 "Verify every converged cycle by time marching and Floquet multipliers (slow)."});
}

std::vector<double> positiveAmplitudes(const QCommandLineParser& p, const QString& option,
                                       double scale) {
    std::vector<double> a = parseRange(p.value(option), option);
    for (double& v : a) {
        if (!(v > 0))
            throw InputError(option.toStdString(), InputError::str(v),
                             "amplitudes must be positive");
        v *= scale;
    }
    return a;
}

OnsetLcoOptions lineOptions(const QCommandLineParser& p) {
    OnsetLcoOptions o;
    // Wide enough that the criticality is decided: with piecewise-linear static curves U hardly
    // moves until the swing reaches a break (StabilityBoundary.h).
    o.twistAmplitudes.clear();
    o.deflectionAmplitudes.clear();
    for (int i = 0; i <= 8; ++i) o.twistAmplitudes.push_back(units::degToRad(0.05 + i));
    for (int i = 0; i <= 6; ++i) o.deflectionAmplitudes.push_back(1e-4 + 0.01 * i);
    if (p.isSet("twist-amplitudes-deg"))
        o.twistAmplitudes = positiveAmplitudes(p, "twist-amplitudes-deg", units::degToRad(1));
    if (p.isSet("bending-amplitudes-m"))
        o.deflectionAmplitudes = positiveAmplitudes(p, "bending-amplitudes-m", 1);
    o.validate();
    return o;
}

QJsonObject lineJson(const AeroelasticModel& m, OnsetLcoLine& l, bool verify) {
    QJsonArray pts;
    for (auto& pt : l.points) {
        QJsonObject o = lcoPointJson(pt);
        if (verify && pt.status.converged) {
            const auto v = verifyLco(m, pt);
            pt.stable = v.stable;
            o["stable"] = v.stable ? QJsonValue(*v.stable) : QJsonValue();
            o["time_marching"] = QJsonObject{{"stayed", v.stayed},
                                             {"amplitude_difference", v.amplitudeDifference},
                                             {"frequency_difference", v.frequencyDifference},
                                             {"note", QString::fromStdString(v.note)}};
        }
        pts.append(o);
    }
    return QJsonObject{
        {"onset", onsetJson(l.onset)},
        {"amplitude", l.parameter == AmplitudeParameter::TipTwist ? "tip_twist" : "tip_deflection"},
        {"criticality", QString::fromStdString(l.criticality)},
        {"start", QString::fromStdString(l.start)},
        {"points", pts},
        {"converged", l.status.converged},
        {"reason", QString::fromStdString(l.status.reason)},
        {"reason_code", reasonCode(l.status)}};
}

void printText(std::vector<OnsetLcoLine>& lines) {
    QTextStream out(stdout);
    for (const auto& l : lines) {
        out << "# onset " << l.onset.velocity << " m/s, " << l.onset.frequencyHz << " Hz, "
            << QString::fromStdString(toString(l.onset.kind)) << ", "
            << QString::fromStdString(l.criticality) << "\n";
        out << "velocity_mps  frequency_hz  tip_twist_amp_deg  tip_defl_amp_mm  converged\n";
        for (const auto& pt : l.points)
            out << pt.state.velocity << "  " << pt.frequencyHz << "  "
                << units::radToDeg(pt.tipTwist.amplitude()) << "  "
                << units::mToMm(pt.tipDeflection.amplitude()) << "  "
                << (pt.status.converged ? "yes" : "no") << "\n";
    }
    if (lines.empty()) out << "# no Hopf onset of the steady branch in the range swept\n";
}

int runOnsets(const QStringList& args) {
    QCommandLineParser p;
    addOptions(p);
    if (!parseArgs(p, args,
                   "Onsets of instability of the steady branch at a root angle and the "
                   "limit-cycle line started at each (sub- or supercritical)."))
        return 0;
    if (!p.isSet("root-angle-deg")) throw UsageError("--root-angle-deg is required");
    const auto o = lineOptions(p);
    const auto m = aeroelasticModelFromOptions(p);
    const double theta = anglesFromOption(p, "root-angle-deg").front();
    auto lines = lcoLinesFromOnsets(m, theta, o);
    bool all = true;
    std::string reason = "converged";
    for (const auto& l : lines)
        if (!l.status.converged && all) all = false, reason = l.status.reason;
    if (p.isSet("json")) {
        QJsonArray a;
        for (auto& l : lines) a.append(lineJson(m, l, p.isSet("verify")));
        printJson(QJsonObject{{"specimen", QString::fromStdString(m.structure().specimenCode)},
                              {"root_angle_deg", units::radToDeg(theta)},
                              {"lines", a},
                              {"converged", all},
                              {"reason", QString::fromStdString(reason)},
                              {"reason_code", all ? "converged" : "partial"}});
    } else {
        printText(lines);
    }
    return convergenceExit(all, "onset limit-cycle lines", reason);
}

RegisterCommand reg{{"analyze", "onsets",
                     "every onset of the steady branch at a root angle, and its limit cycles",
                     false, &runOnsets}};

}  // namespace
}  // namespace flutter::app
