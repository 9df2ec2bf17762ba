#include "ui/analysis/ModelOptions.h"

#include "core/common/Error.h"
#include "db/MetadataRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"

#include <set>

namespace flutter::ui {

Json ModelOptions::toJson() const {
    Json j{Json::Object{}};
    j["modes"] = Json(modes);
    j["cubic_stiffening"] = Json(cubicStiffening);
    j["nonlinear_aerodynamics"] = Json(nonlinearAerodynamics);
    j["spanwise_lift_drop"] = Json(spanwiseDrop);
    j["finite_span_reduction"] = Json(finiteSpanReduction);
    j["exact_angle"] = Json(exactAngle);
    j["flutter_boundary"] = Json(flutterBoundary);
    j["curve_set"] = Json(curveSet);
    j["onera_set"] = Json(oneraSet);
    if (harmonics != 1) j["harmonics"] = Json(harmonics);
    if (hbMethod != "thesis") j["hb"] = Json(hbMethod);
    if (airDensity) j["air_density"] = Json(*airDensity);
    return j;
}

ModelOptions ModelOptions::fromJson(const Json& j, const std::string& field) {
    ModelOptions o;
    if (!j.isObject()) return o;
    auto b = [&](const char* k, bool& v) {
        if (j.contains(k)) v = j.at(k).asBool(field + k);
    };
    auto str = [&](const char* k, std::string& v) {
        if (j.contains(k)) v = j.at(k).asString(field + k);
    };
    auto integer = [&](const char* k, int& v) {
        if (j.contains(k)) v = static_cast<int>(j.at(k).asNumber(field + k));
    };
    integer("modes", o.modes);
    b("cubic_stiffening", o.cubicStiffening);
    b("nonlinear_aerodynamics", o.nonlinearAerodynamics);
    b("spanwise_drop", o.spanwiseDrop);  // the key of session 1's GUI
    b("spanwise_lift_drop", o.spanwiseDrop);
    b("finite_span_reduction", o.finiteSpanReduction);
    b("exact_angle", o.exactAngle);
    b("flutter_boundary", o.flutterBoundary);
    str("curve_set", o.curveSet);
    str("onera_set", o.oneraSet);
    integer("harmonics", o.harmonics);
    str("hb", o.hbMethod);
    if (j.contains("air_density")) {
        o.airDensity = j.at("air_density").asNumber(field + "air_density");
        requirePositive(field + "air_density", *o.airDensity);
    }
    return o;
}

bool ModelOptions::reads(const std::string& key) {
    static const std::set<std::string> keys = {
        "modes",         "cubic_stiffening",   "nonlinear_aerodynamics",
        "spanwise_drop", "spanwise_lift_drop", "finite_span_reduction",
        "exact_angle",   "flutter_boundary",   "curve_set",
        "onera_set",     "harmonics",          "hb",
        "air_density"};
    return keys.count(key) > 0;
}

aeroelastic::AeroelasticConfig ModelOptions::config() const {
    aeroelastic::AeroelasticConfig c;
    c.modes = modes;
    c.cubicStiffening = cubicStiffening;
    c.spanwiseLiftDrop = spanwiseDrop;
    c.finiteSpanReduction = finiteSpanReduction;
    c.exactAngle = exactAngle;
    c.curveSet = curveSet;
    c.oneraSet = oneraSet;
    if (airDensity) c.airDensity = *airDensity;
    return c;
}

aeroelastic::HbSettings ModelOptions::hbSettings() const {
    aeroelastic::HbSettings s;
    s.harmonics = harmonics;
    s.method = aeroelastic::hbMethodFromName(hbMethod);
    s.validate();
    return s;
}

ModelOptions loadModelOptions(db::Connection& c, std::int64_t seriesId) {
    if (const auto s = db::SeriesRepository(c).find(seriesId)) {
        const Json j = Json::parse(s->modelOptionsJson.empty() ? "{}" : s->modelOptionsJson);
        if (j.isObject() && !j.asObject("model options").empty()) return ModelOptions::fromJson(j);
    }
    const auto legacy = db::MetadataRepository(c).get("test_series", seriesId, "model_options");
    return legacy ? ModelOptions::fromJson(*legacy) : ModelOptions{};
}

SeriesAirDensity seriesAirDensity(const ModelOptions& o,
                                  const std::vector<lab::WindTunnelRun>& runs) {
    SeriesAirDensity rho;
    if (o.airDensity) {
        rho.value = *o.airDensity;
        return rho;
    }
    double sum = 0;
    for (const auto& r : runs)
        if (r.airDensity) sum += *r.airDensity, ++rho.runs;
    rho.assumed = rho.runs == 0;
    rho.value = rho.assumed ? aeroelastic::AeroelasticConfig{}.airDensity : sum / rho.runs;
    return rho;
}

ModelOptions loadPredictionOptions(db::Connection& c, std::int64_t seriesId) {
    ModelOptions o = loadModelOptions(c, seriesId);
    o.airDensity = seriesAirDensity(o, db::RunRepository(c).forSeries(seriesId)).value;
    return o;
}

std::int64_t storeModelOptions(db::Connection& c, std::int64_t seriesId, const ModelOptions& o) {
    db::SeriesRepository repo(c);
    auto s = repo.find(seriesId);
    if (!s)
        throw InputError("series id", std::to_string(seriesId), "is not a series in the database");
    const Json old = Json::parse(s->modelOptionsJson.empty() ? "{}" : s->modelOptionsJson);
    Json::Object merged = old.isObject() ? old.asObject("model options") : Json::Object{};
    merged.erase("spanwise_drop");  // session 1's name of spanwise_lift_drop
    const Json gui = o.toJson();    // named: a range-for over a temporary's member would dangle
    for (const auto& [key, value] : gui.asObject("model options")) merged[key] = value;
    s->modelOptionsJson = Json(merged).dump();
    return repo.update(*s);
}

}  // namespace flutter::ui
