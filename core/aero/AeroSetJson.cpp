#include "core/aero/AeroSetJson.h"

#include "core/common/Error.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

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
    return c;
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

}  // namespace flutter::aero
