// flutterlab identify onera --frames F1.csv F2.csv ... [--static Q1.csv Q2.csv] --out SET.json
// Fits the static curves (from quasi-static frames, if given) and the ONERA coefficients
// (from dynamic frames) by bounded Levenberg–Marquardt; writes the named set (docs/cli/aero.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroJson.h"

#include "core/aero/AeroSetJson.h"
#include "core/aero/OneraIdentification.h"

#include <QCommandLineParser>
#include <QTextStream>
#include <cmath>
#include <cstdio>

namespace flutter::app {
namespace {

Json paramsJson(const std::vector<aero::ParameterEstimate>& ps) {
    Json a = Json(Json::Array{});
    for (const auto& p : ps) {
        Json v = Json(Json::Object{});
        v["name"] = p.name;
        v["value"] = p.value;
        v["standard_error"] = std::isfinite(p.standardError) ? Json(p.standardError) : Json();
        v["at_bound"] = p.atBound;
        a.push(v);
    }
    return a;
}

Json statusJson(const SolverStatus& s) {
    Json v = Json(Json::Object{});
    v["converged"] = s.converged;
    v["iterations"] = s.iterations;
    v["reason"] = s.reason;
    v["reason_code"] = toString(s.code);
    return v;
}

Json frameNames(const std::vector<aero::AirfoilFrame>& frames) {
    Json names = Json(Json::Array{});
    for (const auto& f : frames) names.push(f.name);
    return names;
}

void addOptions(QCommandLineParser& p) {
    p.addOption({"frames", "Dynamic frame CSVs to fit (one or more).", "FILE.csv"});
    p.addOption({"static", "Quasi-static frame CSVs: fit the static curves first.", "FILE.csv"});
    p.addOption({"curve", "Static curves when --static is not given.", "NAME|FILE.json",
                 "naca0012-mcalister-static"});
    p.addOption({"coefficients", "Initial ONERA set.", "NAME|FILE.json", "appendix-d"});
    p.addOption({"out", "Output JSON file for the identified set.", "SET.json"});
    p.addOption({"name", "Name of the identified set.", "NAME", "onera-fitted"});
    p.addOption(
        {"starts",
         "Levenberg-Marquardt starts (first: the initial set; others random within bounds).", "N",
         "3"});
    p.addOption({"max-iterations", "Iteration limit per start.", "N", "40"});
    p.addOption({"fit", "lift, moment or both.", "WHICH", "both"});
}

// The fit's options from the command line; UsageError when they do not make sense.
aero::OneraFitOptions fitOptions(const QCommandLineParser& p) {
    if (p.values("frames").isEmpty()) throw UsageError("--frames needs at least one file");
    if (!p.isSet("out")) throw UsageError("--out is required");
    const QString which = p.value("fit");
    if (which != "lift" && which != "moment" && which != "both")
        throw UsageError("--fit must be lift, moment or both");
    aero::OneraFitOptions fo;
    fo.fitLift = which != "moment";
    fo.fitMoment = which != "lift";
    fo.starts = optionalInt(p, "starts", 3);
    fo.maxIterations = optionalInt(p, "max-iterations", 40);
    if (fo.starts < 1 || fo.maxIterations < 1)
        throw UsageError("--starts and --max-iterations must be >= 1");
    fo.name = p.value("name").toStdString();
    return fo;
}

// Step 1 (with --static): the static curves fitted to the quasi-static frames, their report
// under "static_fit" in out. Without --static: the curves named by --curve.
aero::StaticCurveSet staticCurves(const QCommandLineParser& p, Json& out) {
    std::vector<aero::AirfoilFrame> qs;
    for (const auto& f : p.values("static")) qs.push_back(aero::readAirfoilFrame(f.toStdString()));
    if (qs.empty()) return aero::resolveCurveSet(p.value("curve").toStdString());
    aero::StaticFitOptions so;
    so.name = p.value("name").toStdString() + "-static";
    const auto sf = aero::fitStaticCurves(qs, aero::naca0012TwoD(), so);
    Json s = Json(Json::Object{});
    s["frames"] = frameNames(qs);
    s["lift_parameters"] = paramsJson(sf.lift);
    s["moment_parameters"] = paramsJson(sf.moment);
    Json before = Json(Json::Object{}), after = Json(Json::Object{});
    before["cl"] = statsJson(sf.liftBefore);
    before["cm"] = statsJson(sf.momentBefore);
    after["cl"] = statsJson(sf.liftAfter);
    after["cm"] = statsJson(sf.momentAfter);
    s["error_before"] = before;
    s["error_after"] = after;
    s["lift_status"] = statusJson(sf.liftStatus);
    s["moment_status"] = statusJson(sf.momentStatus);
    out["static_fit"] = s;
    return sf.curves;
}

// Step 2's report: the fitted frames' loop errors before and after, the parameters and the
// Levenberg-Marquardt status of each fitted coefficient.
Json fitJson(const std::vector<aero::AirfoilFrame>& frames, const aero::OneraFitResult& r,
             const aero::OneraFitOptions& fo) {
    Json fit = Json(Json::Object{});
    fit["frames"] = frameNames(frames);
    fit["error_before"] = errorJson(r.before);
    fit["error_after"] = errorJson(r.after);
    Json per = Json(Json::Array{});
    for (const auto& fe : r.frames) {
        Json v = Json(Json::Object{});
        v["frame"] = fe.frame;
        v["error_before"] = errorJson(fe.before);
        v["error_after"] = errorJson(fe.after);
        per.push(v);
    }
    fit["per_frame"] = per;
    fit["parameters"] = paramsJson(r.parameters);
    if (fo.fitLift) fit["lift_status"] = statusJson(r.liftStatus);
    if (fo.fitMoment) fit["moment_status"] = statusJson(r.momentStatus);
    return fit;
}

// A fit stopped before convergence still gives the best point reached: a warning, exit 0.
void warnUnlessConverged(const aero::OneraFitResult& r, const aero::OneraFitOptions& fo) {
    const bool converged =
        (!fo.fitLift || r.liftStatus.converged) && (!fo.fitMoment || r.momentStatus.converged);
    if (converged) return;
    std::fprintf(
        stderr,
        "warning: Levenberg-Marquardt stopped before convergence (%s); the set is the best "
        "point reached\n",
        (fo.fitLift && !r.liftStatus.converged ? r.liftStatus.reason : r.momentStatus.reason)
            .c_str());
}

int runIdentify(const QStringList& rawArgs) {
    const QStringList args = expandMultiValued(rawArgs, {"frames", "static"});
    QCommandLineParser p;
    addOptions(p);
    if (!parseArgs(p, args,
                   "Identify ONERA coefficients (and static curves) from measured frames."))
        return 0;
    const aero::OneraFitOptions fo = fitOptions(p);
    std::vector<aero::AirfoilFrame> frames;
    for (const auto& f : p.values("frames"))
        frames.push_back(aero::readAirfoilFrame(f.toStdString()));

    Json out = Json(Json::Object{});
    const aero::StaticCurveSet curves = staticCurves(p, out);
    const auto initial = aero::resolveOnera(p.value("coefficients").toStdString());
    const auto r = aero::fitOnera(frames, curves, initial, fo);
    out["name"] = r.set.name;
    out["curves"] = aero::toJson(curves);
    out["onera"] = aero::toJson(r.set);
    out["fit"] = fitJson(frames, r, fo);
    aero::writeTextFile(p.value("out").toStdString(), out.dump(2) + "\n");

    warnUnlessConverged(r, fo);
    if (p.isSet("json")) {
        printJson(toQtJson(out).toObject());
    } else {
        QTextStream s(stdout);
        s << "wrote " << p.value("out") << "\n"
          << "cl rms " << r.before.cl.rms << " -> " << r.after.cl.rms << ", cm rms "
          << r.before.cm.rms << " -> " << r.after.cm.rms << "\n";
    }
    return 0;
}

RegisterCommand reg{{"identify", "onera",
                     "fit ONERA coefficients (and static curves) to measured frames", false,
                     &runIdentify}};

}  // namespace
}  // namespace flutter::app
