#include "ui/views/EntityPredictions.h"

#include "core/aero/AeroSetJson.h"
#include "core/aero/FrameLoop.h"
#include "core/common/Units.h"
#include "core/lab/LabStaticTest.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/ModeShape.h"
#include "core/structure/StaticSolver.h"
#include "db/AirfoilRepository.h"
#include "db/MaterialRepository.h"
#include "db/SpecimenJson.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/views/CorrelationPlots.h"

#include <algorithm>
#include <cmath>

namespace flutter::ui {
namespace {

void step(const ProgressCallback& p, double f, const std::string& m) {
    if (p && !p(f, m)) throw Cancelled();
}

Json xyArray(const std::vector<XY>& pts) {
    Json::Array a;
    for (const auto& p : pts) a.push_back(Json(Json::Array{Json(p.x), Json(p.y)}));
    return Json(a);
}
std::vector<XY> xyFrom(const Json& j) {
    std::vector<XY> v;
    if (j.isArray())
        for (const auto& p : j.asArray()) {
            const auto xy = p.asNumbers("point");
            if (xy.size() == 2) v.push_back({xy[0], xy[1]});
        }
    return v;
}

}  // namespace

structure::Specimen storedSpecimen(db::Database& d, const std::string& code) {
    auto s = db::SpecimenRepository(d.connection()).find(code);
    if (!s) throw InputError("specimen", code, "is not in the database");
    return *s;
}

Json specimenModelJson(db::Database& d, const std::string& code) {
    const Json all = db::specimenToJson(d.connection(), code);
    Json key{Json::Object{}};
    key["format"] = all.get("format");
    key["format_version"] = all.get("format_version");
    key["materials"] = all.get("materials");
    Json specimen = all.get("specimen");
    if (specimen.isObject()) specimen["notes"] = Json();
    key["specimen"] = specimen;
    return key;
}

Json curvesToJson(const std::vector<PredictedCurve>& curves) {
    Json::Array a;
    for (const auto& c : curves) {
        Json o{Json::Object{}};
        o["name"] = Json(c.name.toStdString());
        o["style"] = Json(static_cast<int>(c.style));
        o["points"] = xyArray(c.points);
        a.push_back(o);
    }
    return Json(a);
}

std::vector<PredictedCurve> curvesFromJson(const Json& j) {
    std::vector<PredictedCurve> out;
    if (!j.isArray()) return out;
    for (const auto& o : j.asArray())
        out.push_back({QString::fromStdString(o.at("name").asString()), xyFrom(o.get("points")),
                       static_cast<LineStyle>(static_cast<int>(o.at("style").asNumber()))});
    return out;
}

PredictionRequest staticTestPrediction(db::Database& d, std::int64_t id) {
    const auto all = db::StaticTestRepository(d.connection()).all();
    const auto t =
        std::find_if(all.begin(), all.end(), [&](const lab::StaticTest& x) { return x.id == id; });
    if (t == all.end())
        throw InputError("static test", std::to_string(id), "is not in the database");
    const auto spec = storedSpecimen(d, t->specimenCode);
    const auto lib = db::MaterialRepository(d.connection()).library();
    // Tip force and moment per unit load (core/lab/LabStaticTest.h: a couple test has no force).
    const auto unit = calibration::tipLoadPerUnit(*t, spec.chord);
    const double arm = unit.moment, forcePerLoad = unit.force;
    double maxLoad = 0;
    for (const auto& p : t->points)
        maxLoad =
            std::max(maxLoad, std::abs(p.load ? *p.load
                                              : p.weights.value_or(0.0) * units::kStandardGravity));
    if (maxLoad <= 0) maxLoad = 1.0;
    Json key{Json::Object{}};
    key["specimen"] = specimenModelJson(d, spec.code);
    key["max_load"] = Json(maxLoad);
    key["arm"] = Json(arm);
    key["force_per_load"] = Json(forcePerLoad);
    PredictionRequest r{"static_prediction_v2", key, {}};  // v2: couple tests, K22^C's modes
    r.job = [spec, lib, arm, forcePerLoad, maxLoad](const ProgressCallback& progress) {
        std::vector<structure::TipLoad> loads;
        for (int i = 0; i <= 20; ++i)
            loads.push_back({maxLoad * forcePerLoad * i / 20.0, maxLoad * arm * i / 20.0});
        std::vector<PredictedCurve> deflection, twist;
        for (bool cubic : {false, true}) {
            if (cubic && !spec.cubicTorsionStiffness) break;
            step(progress, cubic ? 0.5 : 0.0, cubic ? "cubic stiffening" : "linear");
            structure::StructuralOptions o;
            o.cubicStiffening = cubic;
            // A fitted K22^C is used in the modes it was fitted in (Specimen.h).
            if (cubic && spec.cubicTorsionModes) o.modes = *spec.cubicTorsionModes;
            const auto model = structure::buildStructuralModel(spec, lib, o);
            PredictedCurve pd{cubic ? QString("cubic stiffening (%1 modes)").arg(o.modes)
                                    : QString("linear"),
                              {},
                              cubic ? LineStyle::Dashed : LineStyle::Solid};
            PredictedCurve pt = pd;
            for (const auto& s : structure::loadSweep(model, loads)) {
                pd.points.push_back({s.load.force, s.tipDeflection});
                pt.points.push_back({s.load.moment, s.tipTwist});
            }
            deflection.push_back(pd);
            twist.push_back(pt);
        }
        Json out{Json::Object{}};
        out["load_deflection"] = curvesToJson(deflection);
        out["moment_twist"] = curvesToJson(twist);
        return out;
    };
    return r;
}

PredictionRequest vibrationTestPrediction(db::Database& d, std::int64_t id) {
    for (const auto& spec : db::SpecimenRepository(d.connection()).all())
        for (const auto& v : db::VibrationRepository(d.connection()).forSpecimen(spec.code)) {
            if (v.id != id) continue;
            const auto lib = db::MaterialRepository(d.connection()).library();
            Json key{Json::Object{}};
            key["specimen"] = specimenModelJson(d, spec.code);
            key["modes"] = Json(5);
            PredictionRequest r{"vibration_prediction_v1", key, {}};
            r.job = [spec, lib](const ProgressCallback& progress) {
                structure::StructuralOptions o;
                o.modes = 5;
                step(progress, 0.0, "free vibration");
                const auto model = structure::buildStructuralModel(spec, lib, o);
                const auto fv = structure::freeVibration(model);
                Json::Array modes;
                for (Eigen::Index k = 0; k < fv.frequenciesHz.size(); ++k) {
                    step(progress, 0.2 + 0.8 * k / fv.frequenciesHz.size(), "node lines");
                    Json m{Json::Object{}};
                    m["hz"] = Json(fv.frequenciesHz(k));
                    Json::Array lines;
                    const auto grid = structure::sampleModeShape(model, fv.shapes.col(k));
                    for (const auto& line : structure::nodeLines(grid)) {
                        std::vector<XY> pts;
                        for (const auto& p : line)
                            pts.push_back({p.x(), spec.chord / 2 - p.y()});  // y from the LE
                        lines.push_back(xyArray(pts));
                    }
                    m["lines"] = Json(lines);
                    modes.push_back(m);
                }
                Json out{Json::Object{}};
                out["modes"] = Json(modes);
                return out;
            };
            return r;
        }
    throw InputError("vibration test", std::to_string(id), "is not in the database");
}

PredictionRequest airfoilFramePrediction(db::Database& d, const std::string& name) {
    const auto f = db::AirfoilRepository(d.connection()).frame(name);
    if (!f) throw InputError("airfoil frame", name, "is not in the database");
    Json key{Json::Object{}};
    key["frame"] = Json(name);
    key["curves"] = Json("naca0012-mcalister-static");
    key["onera"] = Json("appendix-d");
    key["points"] = Json(static_cast<int>(f->cl.size()));
    PredictionRequest r{"frame_prediction_v1", key, {}};
    r.job = [frame = *f](const ProgressCallback& progress) {
        step(progress, 0.0, "ONERA loop");
        const auto loop =
            aero::predictFrameLoop(frame, aero::resolveCurveSet("naca0012-mcalister-static"),
                                   aero::resolveOnera("appendix-d"));
        PredictedCurve pc{"ONERA (appendix-d)", {}, LineStyle::Solid};
        for (std::size_t i = 0; i < loop.alpha.size(); ++i)
            pc.points.push_back({loop.alpha[i], loop.cl[i]});
        if (!pc.points.empty()) pc.points.push_back(pc.points.front());  // close the loop
        Json out{Json::Object{}};
        out["loop"] = curvesToJson({pc});
        return out;
    };
    return r;
}

PredictionRequest seriesPredictionRequest(db::Database& d, std::int64_t seriesId) {
    // v2: with the LCO lines; v3: stability boundary
    auto in = seriesAnalysisInputs(d, seriesId);
    PredictionRequest r{"series_prediction_v3", in.cacheKey(), {}};
    r.job = [in = std::move(in)](const ProgressCallback& p) {
        return computeSeriesPrediction(in, p).toJson();
    };
    return r;
}

}  // namespace flutter::ui
