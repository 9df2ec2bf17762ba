#include "ui/analysis/SeriesAnalysis.h"

#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Units.h"
#include "core/io/NumberText.h"
#include "core/structure/StructuralModel.h"

#include <cmath>
#include <cstdio>

namespace flutter::ui {
namespace {

Json arr(const std::vector<double>& v) {
    Json::Array a;
    for (double x : v) a.emplace_back(x);
    return Json(a);
}
std::vector<double> vec(const Json& j) {
    std::vector<double> v;
    if (j.isArray())
        for (const auto& x : j.asArray()) v.push_back(x.asNumber());
    return v;
}
bool step(const ProgressCallback& p, double f, const std::string& m) {
    if (p && !p(f, m)) throw Cancelled();
    return true;
}

std::string degText(double rad) { return numtext::fixed(units::radToDeg(rad), 2); }

// Tip-twist amplitudes 0.25° to 8° by 0.25° (as the report's LCO correlation), continued from
// the flutter boundary at θ_R; only converged cycles on the near branch are kept.
LcoPrediction lcoPrediction(const aeroelastic::AeroelasticModel& model, double rootAngle,
                            const aeroelastic::HbSettings& hb, const ProgressCallback& p) {
    std::vector<double> amps;
    for (int i = 1; i <= 32; ++i) amps.push_back(units::degToRad(0.25 * i));
    LcoPrediction out;
    out.rootAngle = rootAngle;
    aeroelastic::FlutterBoundaryOptions fo;
    fo.hb = hb;
    const auto line =
        aeroelastic::lcoLine(model, aeroelastic::AmplitudeParameter::TipTwist,
                             aeroelastic::LcoLine::ConstantRootAngle, rootAngle, amps, fo, p);
    for (const auto& c : line.points) {
        if (!c.status.converged || c.farBranch) continue;
        out.velocity.push_back(c.state.velocity);
        out.meanTipDeflection.push_back(c.tipDeflection.mean);
        out.totalTipAngle.push_back(rootAngle +
                                    c.tipTwist.mean);  // thesis §5: root angle + tip twist
        out.deflectionAmplitude.push_back(c.tipDeflection.amplitude());
        out.twistAmplitude.push_back(c.tipTwist.amplitude());
    }
    if (out.velocity.empty())
        out.note = "LCO at root angle " + degText(rootAngle) + " deg not converged: " +
                   (line.status.reason.empty() ? "no converged cycle" : line.status.reason);
    else if (!line.status.converged)
        out.note = "LCO at root angle " + degText(rootAngle) + " deg: " + line.status.reason;
    return out;
}

}  // namespace

Json SeriesAnalysisInputs::cacheKey() const {
    Json j{Json::Object{}};
    j["specimen"] = specimenJson.isNull() ? Json(specimen.code) : specimenJson;
    j["options"] = options.toJson();
    j["velocities"] = arr(velocities);
    j["root_angles"] = arr(rootAngles);
    j["lco_root_angles"] = arr(lcoRootAngles);
    return j;
}

Json SeriesPrediction::toJson() const {
    Json j{Json::Object{}};
    Json::Array st;
    for (const auto& l : steady) {
        Json o{Json::Object{}};
        o["velocity"] = Json(l.velocity);
        o["root_angle"] = arr(l.rootAngle);
        o["tip_deflection"] = arr(l.tipDeflection);
        o["tip_twist"] = arr(l.tipTwist);
        st.push_back(o);
    }
    j["steady"] = Json(st);
    Json::Array ugs;
    for (const auto& b : ug) {
        Json o{Json::Object{}};
        o["name"] = Json(b.name);
        o["velocity"] = arr(b.velocity);
        o["damping"] = arr(b.damping);
        o["frequency_hz"] = arr(b.frequencyHz);
        ugs.push_back(o);
    }
    j["ug"] = Json(ugs);
    Json::Array bs;
    for (const auto& b : boundary) {
        Json o{Json::Object{}};
        o["root_angle"] = Json(b.rootAngle);
        o["velocity"] = Json(b.velocity);
        o["frequency_hz"] = Json(b.frequencyHz);
        o["kind"] = Json(b.kind);
        o["origin"] = Json(b.origin);
        o["first"] = Json(b.first);
        bs.push_back(o);
    }
    j["boundary"] = Json(bs);
    Json::Array lc;
    for (const auto& l : lco) {
        Json o{Json::Object{}};
        o["root_angle"] = Json(l.rootAngle);
        o["velocity"] = arr(l.velocity);
        o["mean_tip_deflection"] = arr(l.meanTipDeflection);
        o["total_tip_angle"] = arr(l.totalTipAngle);
        o["deflection_amplitude"] = arr(l.deflectionAmplitude);
        o["twist_amplitude"] = arr(l.twistAmplitude);
        o["note"] = Json(l.note);
        lc.push_back(o);
    }
    j["lco"] = Json(lc);
    Json::Array n;
    for (const auto& s : notes) n.emplace_back(s);
    j["notes"] = Json(n);
    return j;
}

SeriesPrediction SeriesPrediction::fromJson(const Json& j) {
    SeriesPrediction p;
    for (const auto& o : j.get("steady").isArray() ? j.at("steady").asArray() : Json::Array{})
        p.steady.push_back({o.at("velocity").asNumber(), vec(o.get("root_angle")),
                            vec(o.get("tip_deflection")), vec(o.get("tip_twist"))});
    for (const auto& o : j.get("ug").isArray() ? j.at("ug").asArray() : Json::Array{})
        p.ug.push_back({o.at("name").asString(), vec(o.get("velocity")), vec(o.get("damping")),
                        vec(o.get("frequency_hz"))});
    for (const auto& o : j.get("boundary").isArray() ? j.at("boundary").asArray() : Json::Array{})
        p.boundary.push_back({o.at("root_angle").asNumber(), o.at("velocity").asNumber(),
                              o.at("frequency_hz").asNumber(), o.at("kind").asString(),
                              o.at("origin").asString(), o.at("first").asBool()});
    for (const auto& o : j.get("lco").isArray() ? j.at("lco").asArray() : Json::Array{})
        p.lco.push_back({o.at("root_angle").asNumber(), vec(o.get("velocity")),
                         vec(o.get("mean_tip_deflection")), vec(o.get("total_tip_angle")),
                         vec(o.get("deflection_amplitude")), vec(o.get("twist_amplitude")),
                         o.get("note").isString() ? o.at("note").asString() : ""});
    if (j.get("notes").isArray())
        for (const auto& n : j.at("notes").asArray()) p.notes.push_back(n.asString());
    return p;
}

SeriesPrediction computeSeriesPrediction(const SeriesAnalysisInputs& in,
                                         const ProgressCallback& progress) {
    SeriesPrediction out;
    const auto config = in.options.config();
    config.validate();
    const aeroelastic::HbSettings hb = in.options.hbSettings();
    const aeroelastic::AeroelasticModel model(in.specimen, in.materials, config);
    const double nLines = std::max<double>(1.0, static_cast<double>(in.velocities.size()));
    const double steadyShare =
        in.options.flutterBoundary && in.options.nonlinearAerodynamics ? 0.3 : 0.8;
    for (std::size_t i = 0; i < in.velocities.size(); ++i) {
        const double U = in.velocities[i];
        step(progress, steadyShare * i / nLines,
             "steady deflection at " + std::to_string(int(std::lround(U))) + " m/s");
        SteadyLine line;
        line.velocity = U;
        if (in.options.nonlinearAerodynamics) {
            aeroelastic::SteadyOptions so;
            so.cubicStiffening = in.options.cubicStiffening;
            const auto pts = aeroelastic::steadyOverRootAngle(model, U, in.rootAngles, so);
            for (const auto& p : pts)
                if (p.status.converged) {
                    line.rootAngle.push_back(p.rootAngle);
                    line.tipDeflection.push_back(p.tipDeflection);
                    line.tipTwist.push_back(p.tipTwist);
                }
            if (pts.size() != line.rootAngle.size())
                out.notes.push_back(
                    "steady: " + std::to_string(pts.size() - line.rootAngle.size()) +
                    " points did not converge at " + numtext::shortest(U) + " m/s");
        } else {
            for (double a : in.rootAngles) {
                const auto q = aeroelastic::linearStaticSolution(model, U, a);
                line.rootAngle.push_back(a);
                line.tipDeflection.push_back(structure::tipDeflection(model.structure(), q));
                line.tipTwist.push_back(
                    structure::tipTwist(model.structure(), q, in.options.exactAngle));
            }
        }
        out.steady.push_back(line);
    }
    step(progress, steadyShare, "U-g");
    const auto ug = aeroelastic::analyzeUg(model);
    for (const auto& b : ug.branches) {
        Branch br;
        br.name = "branch " + std::to_string(b.index + 1) + " (" + b.startMode + ")";
        for (const auto& p : b.points)
            if (std::isfinite(p.velocity)) {
                br.velocity.push_back(p.velocity);
                br.damping.push_back(p.damping);
                br.frequencyHz.push_back(p.frequencyHz);
            }
        out.ug.push_back(br);
    }
    if (!ug.status.converged) out.notes.push_back("U-g: " + ug.status.reason);
    if (in.options.flutterBoundary && in.options.nonlinearAerodynamics) {
        const double base = steadyShare + 0.1;
        ProgressCallback sub = [&](double f, const std::string& m) {
            return !progress || progress(base + (1 - base) * f, "stability boundary: " + m);
        };
        aeroelastic::StabilityBoundaryOptions sbo;
        sbo.continued.hb = hb;
        const auto sb = aeroelastic::stabilityBoundary(model, in.rootAngles, sbo, sub);
        for (const auto& p : sb.points)
            for (const auto& b : p.branches)
                out.boundary.push_back({p.rootAngle, b.velocity, b.frequencyHz,
                                        aeroelastic::toString(b.kind), b.origin, b.first});
        if (!sb.status.converged) out.notes.push_back("stability boundary: " + sb.status.reason);
        if (!sb.continued.status.converged)
            out.notes.push_back("flutter boundary continued from the U-g point: " +
                                sb.continued.status.reason);
    } else {
        out.notes.push_back("flutter boundary not computed (model options)");
    }
    for (std::size_t i = 0; i < in.lcoRootAngles.size(); ++i) {
        const double f0 = 0.9 + 0.1 * i / in.lcoRootAngles.size(),
                     f1 = 0.9 + 0.1 * (i + 1) / in.lcoRootAngles.size();
        ProgressCallback sub = [&](double f, const std::string& m) {
            return !progress || progress(f0 + (f1 - f0) * f, "LCO: " + m);
        };
        step(progress, f0, "LCO");
        out.lco.push_back(lcoPrediction(model, in.lcoRootAngles[i], hb, sub));
    }
    step(progress, 1.0, "done");
    return out;
}

}  // namespace flutter::ui
