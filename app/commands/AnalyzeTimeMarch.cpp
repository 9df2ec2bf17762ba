// flutterlab analyze timemarch --specimen CODE --velocity V --root-angle-deg A [--initial lco.json]
//   --duration S [--csv] [--perturb-twist-deg X] [--frozen-stall]
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroelasticOptions.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <QJsonArray>
#include <QTextStream>
#include <algorithm>
#include <cmath>

namespace flutter::app {
namespace {

using namespace aeroelastic;

// Caps (docs/cli/aeroelastic.md, "Caps"): at most ten minutes (the longest tunnel run) before
// anything is built, and at most kMaxTimeMarchSteps steps once the model's step rate is known.
void requireDurationCap(double duration) {
    if (duration > 600)
        throw UsageError("--duration = " + InputError::str(duration) +
                         " s: more than the cap of 600 s (ten minutes, the longest tunnel run)");
}

// The march's own step rate (TimeMarchOptions: 256 steps per period of the highest in-vacuo
// mode, K q = w^2 M q) [1/s]; UsageError when the duration needs more steps than the cap.
double cappedStepRate(const AeroelasticModel& m, double duration) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.structure().K, m.structure().M);
    const double sps = 256 * units::radPerSToHz(std::sqrt(es.eigenvalues().maxCoeff()));
    const double steps = std::ceil(duration * sps);
    if (!(steps <= kMaxTimeMarchSteps))
        throw UsageError("--duration = " + InputError::str(duration) + " s: needs " +
                         InputError::str(steps) + " steps (" + InputError::str(sps) +
                         " per second), more than the cap of " +
                         std::to_string(kMaxTimeMarchSteps) + "; shorten it or use fewer --modes");
    return sps;
}

int runTimeMarch(const QStringList& args) {
    QCommandLineParser p;
    addAeroelasticOptions(p);
    p.addOption({"velocity", "Air speed [m/s] (default: the --initial cycle's).", "V"});
    p.addOption({"root-angle-deg", "Root angle [deg] (default: the --initial cycle's).", "A"});
    p.addOption({"initial",
                 "Start on a limit cycle written by `analyze lco --json` (its first point).",
                 "FILE"});
    p.addOption({"duration", "Simulated time [s].", "S"});
    p.addOption({"perturb-twist-deg",
                 "Without --initial: start from the steady deflection plus this tip twist [deg] "
                 "(default 0.1).",
                 "X"});
    p.addOption({"frozen-stall", "Freeze the ONERA stall coefficients at each station's mean (the "
                                 "HB's assumption; needs --initial)."});
    p.addOption({"csv", "Write time_s,tip_deflection_m,tip_twist_rad as CSV on stdout."});
    if (!parseArgs(p, args, "Time marching of the full aeroelastic system (model.md 11)."))
        return 0;
    const double duration = requireDouble(p, "duration");
    requirePositive("duration", duration);
    requireDurationCap(duration);
    if (!p.isSet("initial") && (!p.isSet("velocity") || !p.isSet("root-angle-deg")))
        throw UsageError("--velocity and --root-angle-deg are required without --initial");
    if (p.isSet("frozen-stall") && !p.isSet("initial"))
        throw UsageError("--frozen-stall needs --initial");
    const auto m = aeroelasticModelFromOptions(p);
    const double sps = cappedStepRate(m, duration);
    HarmonicState hs;
    if (p.isSet("initial")) hs = harmonicStateFromJsonFile(p.value("initial"), m.size());
    const double U = p.isSet("velocity") ? requireDouble(p, "velocity") : hs.velocity;
    const double th =
        p.isSet("root-angle-deg") ? anglesFromOption(p, "root-angle-deg").front() : hs.rootAngle;
    requireFlightCondition(U, th);
    AeroelasticTimeSystem sys(m, U, th,
                              p.isSet("frozen-stall") ? aero::StallCoefficients::Frozen
                                                      : aero::StallCoefficients::Instantaneous);
    Eigen::VectorXd x0;
    if (p.isSet("initial")) {
        x0 = sys.stateOnCycle(hs);
    } else {
        const SteadyPoint s = solveSteady(m, U, th);
        Eigen::VectorXd q = s.status.converged ? s.q : Eigen::VectorXd::Zero(m.size());
        const int t = m.torsionIndex();
        if (t >= 0)
            q[t] +=
                units::degToRad(optionalDouble(p, "perturb-twist-deg", 0.1)) / m.tipTwistShape()[t];
        x0 = sys.steadyState(q);
    }
    TimeMarchOptions o;
    // Record every step of a short march, every n-th of a long one, so that about 5000 samples
    // are written.
    o.recordEvery = std::max(1, int(duration * sps / 5000));
    const TimeMarchResult r = timeMarch(sys, x0, duration, o);
    const CycleMeasures tail = measureTail(r.time, r.tipTwist, std::min(duration / 4, duration));
    if (p.isSet("csv")) {
        QTextStream out(stdout);
        out.setRealNumberPrecision(10);
        out << "time_s,tip_deflection_m,tip_twist_rad\n";
        for (size_t i = 0; i < r.time.size(); ++i)
            out << r.time[i] << "," << r.tipDeflection[i] << "," << r.tipTwist[i] << "\n";
    } else if (p.isSet("json")) {
        printJson(QJsonObject{{"specimen", QString::fromStdString(m.structure().specimenCode)},
                              {"velocity_mps", U},
                              {"root_angle_deg", units::radToDeg(th)},
                              {"time_s", toJson(r.time)},
                              {"tip_deflection_m", toJson(r.tipDeflection)},
                              {"tip_twist_rad", toJson(r.tipTwist)},
                              {"tail", QJsonObject{{"tip_twist_mean_rad", tail.mean},
                                                   {"tip_twist_amplitude_rad", tail.amplitude},
                                                   {"frequency_hz", tail.frequencyHz}}},
                              {"converged", r.status.converged},
                              {"reason", QString::fromStdString(r.status.reason)},
                              {"reason_code", reasonCode(r.status)}});
    } else {
        QTextStream out(stdout);
        out << "marched " << duration << " s at U = " << U << " m/s, root angle "
            << units::radToDeg(th) << " deg: " << QString::fromStdString(r.status.reason) << "\n";
        out << "last quarter: tip twist mean " << units::radToDeg(tail.mean) << " deg, amplitude "
            << units::radToDeg(tail.amplitude) << " deg, frequency " << tail.frequencyHz << " Hz\n";
    }
    return convergenceExit(r.status.converged, "time marching", r.status.reason);
}

RegisterCommand reg{
    {"analyze", "timemarch", "time marching of the aeroelastic system", false, &runTimeMarch}};

}  // namespace
}  // namespace flutter::app
