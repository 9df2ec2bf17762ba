// flutterlab identify onera --frames F1.csv F2.csv ... [--static Q1.csv Q2.csv] --out SET.json
// Fits the static curves (from quasi-static frames, if given) and the ONERA coefficients
// (from dynamic frames) by bounded Levenberg–Marquardt; writes the named set (docs/cli/aero.md).
#include "app/CliSupport.h"
#include "app/CommandRegistry.h"
#include "app/commands/AeroCliSupport.h"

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
    return v;
}

int runIdentify(const QStringList& rawArgs) {
    const QStringList args = aerocli::expandMultiValued(rawArgs, {"frames", "static"});
    QCommandLineParser p;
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
    if (!parseArgs(p, args,
                   "Identify ONERA coefficients (and static curves) from measured frames."))
        return 0;
    const QStringList frameFiles = p.values("frames");
    if (frameFiles.isEmpty()) throw UsageError("--frames needs at least one file");
    if (!p.isSet("out")) throw UsageError("--out is required");
    const QString which = p.value("fit");
    if (which != "lift" && which != "moment" && which != "both")
        throw UsageError("--fit must be lift, moment or both");
    const int starts = optionalInt(p, "starts", 3), maxIt = optionalInt(p, "max-iterations", 40);
    if (starts < 1 || maxIt < 1) throw UsageError("--starts and --max-iterations must be >= 1");

    std::vector<aero::AirfoilFrame> frames, qs;
    for (const auto& f : frameFiles) frames.push_back(aero::readAirfoilFrame(f.toStdString()));
    for (const auto& f : p.values("static")) qs.push_back(aero::readAirfoilFrame(f.toStdString()));

    Json out = Json(Json::Object{});
    aero::StaticCurveSet curves;
    if (!qs.empty()) {
        aero::StaticFitOptions so;
        so.name = p.value("name").toStdString() + "-static";
        const auto sf = aero::fitStaticCurves(qs, aero::naca0012TwoD(), so);
        curves = sf.curves;
        Json s = Json(Json::Object{});
        Json fr = Json(Json::Array{});
        for (const auto& f : qs) fr.push(f.name);
        s["frames"] = fr;
        s["lift_parameters"] = paramsJson(sf.lift);
        s["moment_parameters"] = paramsJson(sf.moment);
        Json before = Json(Json::Object{}), after = Json(Json::Object{});
        before["cl"] = aerocli::statsJson(sf.liftBefore);
        before["cm"] = aerocli::statsJson(sf.momentBefore);
        after["cl"] = aerocli::statsJson(sf.liftAfter);
        after["cm"] = aerocli::statsJson(sf.momentAfter);
        s["error_before"] = before;
        s["error_after"] = after;
        s["lift_status"] = statusJson(sf.liftStatus);
        s["moment_status"] = statusJson(sf.momentStatus);
        out["static_fit"] = s;
    } else {
        curves = aero::resolveCurveSet(p.value("curve").toStdString());
    }
    const auto initial = aero::resolveOnera(p.value("coefficients").toStdString());
    aero::OneraFitOptions fo;
    fo.fitLift = which != "moment";
    fo.fitMoment = which != "lift";
    fo.starts = starts;
    fo.maxIterations = maxIt;
    fo.name = p.value("name").toStdString();
    const auto r = aero::fitOnera(frames, curves, initial, fo);

    out["name"] = r.set.name;
    out["curves"] = aero::toJson(curves);
    out["onera"] = aero::toJson(r.set);
    Json fit = Json(Json::Object{});
    Json names = Json(Json::Array{});
    for (const auto& f : frames) names.push(f.name);
    fit["frames"] = names;
    fit["error_before"] = aerocli::errorJson(r.before);
    fit["error_after"] = aerocli::errorJson(r.after);
    Json per = Json(Json::Array{});
    for (const auto& fe : r.frames) {
        Json v = Json(Json::Object{});
        v["frame"] = fe.frame;
        v["error_before"] = aerocli::errorJson(fe.before);
        v["error_after"] = aerocli::errorJson(fe.after);
        per.push(v);
    }
    fit["per_frame"] = per;
    fit["parameters"] = paramsJson(r.parameters);
    if (fo.fitLift) fit["lift_status"] = statusJson(r.liftStatus);
    if (fo.fitMoment) fit["moment_status"] = statusJson(r.momentStatus);
    out["fit"] = fit;
    aero::writeTextFile(p.value("out").toStdString(), out.dump(2) + "\n");

    const bool converged =
        (!fo.fitLift || r.liftStatus.converged) && (!fo.fitMoment || r.momentStatus.converged);
    if (!converged)
        std::fprintf(
            stderr,
            "warning: Levenberg-Marquardt stopped before convergence (%s); the set is the best "
            "point reached\n",
            (fo.fitLift && !r.liftStatus.converged ? r.liftStatus.reason : r.momentStatus.reason)
                .c_str());
    if (p.isSet("json")) {
        printJson(aerocli::toQt(out));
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
