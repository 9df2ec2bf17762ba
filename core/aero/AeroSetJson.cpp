#include "core/aero/AeroSetJson.h"

#include "core/common/Error.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>

namespace flutter::aero {

Json toJson(const StaticCurve& c) {
    Json v = Json(Json::Object{});
    v["a0_per_rad"] = c.a0();
    Json regs = Json(Json::Array{});
    for (const auto& r : c.regions()) {
        Json o = Json(Json::Object{});
        o["start_rad"] = r.start;
        o["coeffs"] = Json::numbers(r.coeffs);
        regs.push(o);
    }
    v["regions"] = regs;
    return v;
}

Json toJson(const StaticCurveSet& s) {
    Json v = Json(Json::Object{});
    v["kind"] = "static_curve_set";
    v["name"] = s.name;
    v["description"] = s.description;
    v["lift"] = toJson(s.lift);
    v["moment"] = toJson(s.moment);
    Json d = Json(Json::Object{});
    d["coeffs"] = Json::numbers(s.drag.coeffs);
    d["aspect_ratio"] = s.drag.aspectRatio;
    v["drag"] = d;
    return v;
}

StaticCurve staticCurveFromJson(const Json& v, const std::string& path) {
    std::vector<StallRegion> regs;
    const auto& items = v.at("regions", path).asArray(path + ".regions");
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string p = path + ".regions[" + std::to_string(i) + "]";
        regs.push_back({items[i].at("start_rad", p).asNumber(p + ".start_rad"),
                        items[i].at("coeffs", p).asNumbers(p + ".coeffs")});
    }
    return StaticCurve(v.at("a0_per_rad", path).asNumber(path + ".a0_per_rad"), std::move(regs));
}

StaticCurveSet curveSetFromJson(const Json& v) {
    StaticCurveSet s;
    s.name = v.at("name", "curves").asString("curves.name");
    if (v.contains("description"))
        s.description = v.at("description").asString("curves.description");
    s.lift = staticCurveFromJson(v.at("lift", "curves"), "curves.lift");
    s.moment = staticCurveFromJson(v.at("moment", "curves"), "curves.moment");
    if (v.contains("drag")) {
        const auto& d = v.at("drag");
        s.drag.coeffs = d.at("coeffs", "curves.drag").asNumbers("curves.drag.coeffs");
        if (d.contains("aspect_ratio"))
            s.drag.aspectRatio = d.at("aspect_ratio").asNumber("curves.drag.aspect_ratio");
    }
    return s;
}

namespace {
Json linearJson(const OneraLinear& z) {
    Json v = Json(Json::Object{});
    v["s"] = z.s;
    v["kv"] = z.kv;
    v["lambda"] = z.lambda;
    v["alpha"] = z.alpha;
    v["sigma"] = z.sigma;
    return v;
}
OneraLinear linearFrom(const Json& v, const std::string& p) {
    return {v.at("s", p).asNumber(p + ".s"), v.at("kv", p).asNumber(p + ".kv"),
            v.at("lambda", p).asNumber(p + ".lambda"), v.at("alpha", p).asNumber(p + ".alpha"),
            v.at("sigma", p).asNumber(p + ".sigma")};
}
Json lawJson(const StallLaw& l) {
    return Json::numbers(std::vector<double>{l.a0, l.a2, l.r0, l.r2, l.e0, l.e2});
}
StallLaw lawFrom(const Json& v, const std::string& p) {
    const auto x = v.asNumbers(p);
    if (x.size() != 6)
        throw InputError(p, std::to_string(x.size()) + " numbers",
                         "a stall law is [a0, a2, r0, r2, e0, e2]");
    return {x[0], x[1], x[2], x[3], x[4], x[5]};
}
}  // namespace

namespace {
Json rangeJson(double lo, double hi) { return Json::numbers(std::vector<double>{lo, hi}); }
std::pair<double, double> rangeFrom(const Json& v, const std::string& p) {
    const auto x = v.asNumbers(p);
    if (x.size() != 2 || !(x[0] >= 0) || !(x[0] <= x[1]))
        throw InputError(p, v.dump(), "a range is [low, high] with 0 <= low <= high");
    return {x[0], x[1]};
}
Json provenanceJson(const OneraProvenance& p) {
    Json v = Json(Json::Object{});
    Json fr = Json(Json::Array{});
    for (const auto& f : p.frames) fr.push(f);
    v["frames"] = fr;
    v["mach_range"] = rangeJson(p.machMin, p.machMax);
    v["reduced_frequency_range"] = rangeJson(p.kMin, p.kMax);
    return v;
}
OneraProvenance provenanceFrom(const Json& v) {
    const std::string p = "onera.provenance";
    OneraProvenance out;
    out.known = true;
    for (const auto& f : v.at("frames", p).asArray(p + ".frames"))
        out.frames.push_back(f.asString(p + ".frames[]"));
    std::tie(out.machMin, out.machMax) = rangeFrom(v.at("mach_range", p), p + ".mach_range");
    std::tie(out.kMin, out.kMax) =
        rangeFrom(v.at("reduced_frequency_range", p), p + ".reduced_frequency_range");
    return out;
}
// NaN (a flow condition not stated) as JSON null and back.
Json optionalNumber(double x) { return std::isfinite(x) ? Json(x) : Json(); }
double optionalNumberFrom(const Json& v, const std::string& p) {
    return v.isNull() ? std::numeric_limits<double>::quiet_NaN() : v.asNumber(p);
}
}  // namespace

Json toJson(const OneraCoefficients& c) {
    Json v = Json(Json::Object{});
    v["kind"] = "onera_coefficients";
    v["name"] = c.name;
    v["description"] = c.description;
    v["lift"] = linearJson(c.lift);
    v["moment"] = linearJson(c.moment);
    v["sigma_lift_follows_a0"] = c.sigmaLiftFollowsA0;
    v["critical_reynolds"] =
        std::min(c.criticalReynolds, std::numeric_limits<double>::max());  // ∞ → DBL_MAX
    Json laws = Json(Json::Object{});
    laws["lift_low_re"] = lawJson(c.liftLowRe);
    laws["lift_high_re"] = lawJson(c.liftHighRe);
    laws["moment_low_re"] = lawJson(c.momentLowRe);
    laws["moment_high_re"] = lawJson(c.momentHighRe);
    v["stall_laws"] = laws;
    if (c.provenance.known) v["provenance"] = provenanceJson(c.provenance);
    return v;
}

OneraCoefficients oneraFromJson(const Json& v) {
    OneraCoefficients c;
    c.name = v.at("name", "onera").asString("onera.name");
    if (v.contains("description"))
        c.description = v.at("description").asString("onera.description");
    c.lift = linearFrom(v.at("lift", "onera"), "onera.lift");
    c.moment = linearFrom(v.at("moment", "onera"), "onera.moment");
    if (v.contains("sigma_lift_follows_a0"))
        c.sigmaLiftFollowsA0 = v.at("sigma_lift_follows_a0").asBool("onera.sigma_lift_follows_a0");
    if (v.contains("critical_reynolds"))
        c.criticalReynolds = v.at("critical_reynolds").asNumber("onera.critical_reynolds");
    const auto& L = v.at("stall_laws", "onera");
    c.liftLowRe = lawFrom(L.at("lift_low_re", "onera.stall_laws"), "onera.stall_laws.lift_low_re");
    c.liftHighRe =
        lawFrom(L.at("lift_high_re", "onera.stall_laws"), "onera.stall_laws.lift_high_re");
    c.momentLowRe =
        lawFrom(L.at("moment_low_re", "onera.stall_laws"), "onera.stall_laws.moment_low_re");
    c.momentHighRe =
        lawFrom(L.at("moment_high_re", "onera.stall_laws"), "onera.stall_laws.moment_high_re");
    if (v.contains("provenance")) c.provenance = provenanceFrom(v.at("provenance"));
    return c;
}

Json toJson(const StaticCurveFamily& f) {
    Json v = Json(Json::Object{});
    v["kind"] = "static_curve_family";
    v["name"] = f.name;
    v["description"] = f.description;
    Json members = Json(Json::Array{});
    for (const auto& m : f.members) {
        Json o = Json(Json::Object{});
        o["mach"] = optionalNumber(m.mach);
        o["reynolds"] = optionalNumber(m.reynolds);
        Json fr = Json(Json::Array{});
        for (const auto& n : m.frames) fr.push(n);
        o["frames"] = fr;
        o["curves"] = toJson(m.curves);
        members.push(o);
    }
    v["members"] = members;
    return v;
}

StaticCurveFamily curveFamilyFromJson(const Json& v) {
    StaticCurveFamily f;
    f.name = v.at("name", "curve_family").asString("curve_family.name");
    if (v.contains("description"))
        f.description = v.at("description").asString("curve_family.description");
    const auto& items = v.at("members", "curve_family").asArray("curve_family.members");
    if (items.empty())
        throw InputError("curve_family.members", "[]", "a family needs at least one member");
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string p = "curve_family.members[" + std::to_string(i) + "]";
        MachCurves m;
        m.mach = optionalNumberFrom(items[i].at("mach", p), p + ".mach");
        m.reynolds = optionalNumberFrom(items[i].at("reynolds", p), p + ".reynolds");
        for (const auto& n : items[i].at("frames", p).asArray(p + ".frames"))
            m.frames.push_back(n.asString(p + ".frames[]"));
        m.curves = curveSetFromJson(items[i].at("curves", p));
        if (!f.members.empty() && !(m.mach > f.members.back().mach))
            throw InputError(p + ".mach", InputError::str(m.mach),
                             "members must be sorted by increasing Mach number");
        f.members.push_back(std::move(m));
    }
    return f;
}

std::vector<std::string> builtinCurveSetNames() {
    return {"appendix-c-wing", "naca0012-2d", "naca0012-mcalister-static"};
}

std::string readTextFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError("file", path, "cannot be opened for reading");
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    if (!f) throw InputError("file", path, "cannot be opened for writing");
    f << text;
    if (!f) throw InputError("file", path, "write failed");
}

StaticCurveSet resolveCurveSet(const std::string& s) {
    if (s == "appendix-c-wing") return appendixCWing();
    if (s == "naca0012-2d") return naca0012TwoD();
    if (s == "naca0012-mcalister-static") return naca0012McAlisterStatic();
    if (s.size() < 5 || s.substr(s.size() - 5) != ".json")
        throw InputError("curve", s,
                         "unknown curve set: use appendix-c-wing, naca0012-2d, "
                         "naca0012-mcalister-static or a .json file");
    const Json v = Json::parse(readTextFile(s), s);
    return curveSetFromJson(v.contains("curves") ? v.at("curves") : v);
}

OneraCoefficients resolveOnera(const std::string& s) {
    if (s == "appendix-d") return appendixD();
    if (s == "appendix-d-low-re") {
        OneraCoefficients c = appendixD();
        c.name = "appendix-d-low-re";
        c.description += "; the low-Re law at every Reynolds number (as the thesis applied it)";
        c.criticalReynolds = std::numeric_limits<double>::infinity();
        return c;
    }
    if (s.size() < 5 || s.substr(s.size() - 5) != ".json")
        throw InputError(
            "coefficients", s,
            "unknown coefficient set: use appendix-d, appendix-d-low-re or a .json file");
    const Json v = Json::parse(readTextFile(s), s);
    return oneraFromJson(v.contains("onera") ? v.at("onera") : v);
}

StaticCurveFamily resolveCurveFamily(const std::string& s) {
    if (s.size() < 5 || s.substr(s.size() - 5) != ".json")
        return singleSetFamily(resolveCurveSet(s));
    const Json v = Json::parse(readTextFile(s), s);
    if (v.contains("curve_family")) return curveFamilyFromJson(v.at("curve_family"));
    if (v.contains("kind") && v.at("kind").isString() &&
        v.at("kind").asString() == "static_curve_family")
        return curveFamilyFromJson(v);
    return singleSetFamily(curveSetFromJson(v.contains("curves") ? v.at("curves") : v));
}

}  // namespace flutter::aero
