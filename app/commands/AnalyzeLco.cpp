// flutterlab analyze lco --specimen CODE (--root-angle-deg A | --velocity V)
//   (--twist-amplitude-deg X | --bending-amplitude-m X)   (X or A:B:STEP for continuation)
//   [--harmonics H] [--hb thesis|aft] [--hb-samples N] [--verify]
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroelasticOptions.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/LcoVerification.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

using namespace aeroelastic;

void addOptions(QCommandLineParser& p) {
    addAeroelasticOptions(p);
    addHbOptions(p);
    p.addOption({"root-angle-deg", "Line of constant root angle [deg] (unknowns k and U^2).", "A"});
    p.addOption({"velocity", "Line of constant velocity [m/s] (unknowns k and root angle).", "V"});
    p.addOption({"twist-amplitude-deg",
                 "Tip-twist amplitude [deg] (torsional flutter); X or A:B:STEP.", "X"});
    p.addOption({"bending-amplitude-m",
                 "Tip-deflection amplitude [m] (bending flutter); X or A:B:STEP.", "X"});
    p.addOption(
        {"start",
         "Start of a constant-root-angle line: boundary (default; continued from the U-g point) "
         "or onset (where the steady branch loses stability: wash-in bending flutter).",
         "HOW"});
    p.addOption({"verify",
                 "Verify every converged cycle by time marching and Floquet multipliers (slow)."});
}

// The amplitudes of the line: tip twists [rad] (given in degrees) or tip deflections [m].
std::vector<double> amplitudes(const QCommandLineParser& p, bool twist) {
    const QString option = twist ? "twist-amplitude-deg" : "bending-amplitude-m";
    // Cap (docs/cli/aeroelastic.md, "Caps"): each amplitude is a harmonic-balance solve.
    std::vector<double> amps = parseRange(p.value(option), option, 1000);
    for (double& a : amps) {
        if (a == 0) throw InputError(option.toStdString(), "0", "the amplitude must be non-zero");
        if (twist) a = units::degToRad(a);
    }
    return amps;
}

void printJsonResult(const AeroelasticModel& m, const LcoLineResult& r,
                     const std::vector<LcoVerification>& checks, bool verified,
                     const HbSettings& hb) {
    QJsonArray a;
    size_t c = 0;
    for (const auto& pt : r.points) {
        QJsonObject o = lcoPointJson(pt);
        if (verified && pt.status.converged) {
            const auto& v = checks[c++];
            o["time_marching"] = QJsonObject{{"stayed", v.stayed},
                                             {"amplitude_difference", v.amplitudeDifference},
                                             {"mean_difference_rad", v.meanDifference},
                                             {"frequency_difference", v.frequencyDifference},
                                             {"note", QString::fromStdString(v.note)}};
        }
        a.append(o);
    }
    printJson(QJsonObject{{"specimen", QString::fromStdString(m.structure().specimenCode)},
                          {"points", a},
                          {"hb", hbSettingsJson(hb)},
                          {"converged", r.status.converged},
                          {"start", QString::fromStdString(r.start)},
                          {"reason", QString::fromStdString(r.status.reason)},
                          {"reason_code", reasonCode(r.status)}});
}

void printTextResult(const LcoLineResult& r) {
    QTextStream out(stdout);
    if (!r.start.empty()) out << "# start: " << QString::fromStdString(r.start) << "\n";
    out << "velocity_mps  root_angle_deg  frequency_hz  tip_twist_mean_deg  tip_twist_amp_deg  "
           "tip_defl_mean_mm  tip_defl_amp_mm  converged\n";
    for (const auto& pt : r.points) {
        out << pt.state.velocity << "  " << units::radToDeg(pt.state.rootAngle) << "  "
            << pt.frequencyHz << "  " << units::radToDeg(pt.tipTwist.mean) << "  "
            << units::radToDeg(pt.tipTwistHarmonics.size() > 1 ? pt.tipTwistPeakAmplitude
                                                               : pt.tipTwist.amplitude())
            << "  " << units::mToMm(pt.tipDeflection.mean) << "  "
            << units::mToMm(pt.tipDeflection.amplitude()) << "  "
            << (pt.status.converged ? "yes" : "no");
        if (pt.stable) out << (*pt.stable ? "  stable" : "  unstable");
        if (!pt.note.empty()) out << "  # " << QString::fromStdString(pt.note);
        out << "\n";
    }
}

int runLco(const QStringList& args) {
    QCommandLineParser p;
    addOptions(p);
    if (!parseArgs(p, args,
                   "Stall-flutter limit cycles by harmonic balance (thesis 2.11, Appendix F)."))
        return 0;
    if (p.isSet("root-angle-deg") == p.isSet("velocity"))
        throw UsageError("give exactly one of --root-angle-deg, --velocity");
    if (p.isSet("twist-amplitude-deg") == p.isSet("bending-amplitude-m"))
        throw UsageError("give exactly one of --twist-amplitude-deg, --bending-amplitude-m");
    const bool twist = p.isSet("twist-amplitude-deg");
    const std::vector<double> amps = amplitudes(p, twist);  // capped before the model is built
    const HbSettings hb = hbSettingsFromOptions(p);
    const auto m = aeroelasticModelFromOptions(p);
    const LcoLine line =
        p.isSet("velocity") ? LcoLine::ConstantVelocity : LcoLine::ConstantRootAngle;
    const double fixed = line == LcoLine::ConstantVelocity
                             ? requireDouble(p, "velocity")
                             : anglesFromOption(p, "root-angle-deg").front();
    if (line == LcoLine::ConstantVelocity) requirePositive("velocity", fixed);
    FlutterBoundaryOptions fo;
    const QString start = p.value("start");
    if (!start.isEmpty() && start != "boundary" && start != "onset")
        throw UsageError("--start must be boundary or onset");
    if (start == "onset") fo.start = LcoStart::SteadyOnset;
    fo.hb = hb;
    LcoLineResult r =
        lcoLine(m, twist ? AmplitudeParameter::TipTwist : AmplitudeParameter::TipDeflection, line,
                fixed, amps, fo);
    std::vector<LcoVerification> checks;
    if (p.isSet("verify"))
        for (auto& pt : r.points) {
            if (!pt.status.converged) continue;
            checks.push_back(verifyLco(m, pt));
            pt.stable = checks.back().stable;
        }
    if (p.isSet("json"))
        printJsonResult(m, r, checks, p.isSet("verify"), hb);
    else
        printTextResult(r);
    std::string reason = r.status.reason;
    for (const auto& pt : r.points)
        if (!pt.status.converged) {
            reason = pt.status.reason;
            break;
        }
    return convergenceExit(r.status.converged, "limit-cycle harmonic balance", reason);
}

RegisterCommand reg{
    {"analyze", "lco", "stall-flutter limit cycles (harmonic balance)", false, &runLco}};

}  // namespace
}  // namespace flutter::app
