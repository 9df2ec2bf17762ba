#include "db/SpecimenJson.h"

#include "core/common/Error.h"
#include "core/lab/LabRecords.h"
#include "db/CalibrationRepository.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

#include "core/io/NumberText.h"

#include <cmath>
#include <limits>
#include <map>

namespace flutter::db {

namespace {
using lab::toString;

// The document's ids (gauges, static tests, calibrations) against the ids the import stored.
using IdMap = std::map<std::int64_t, std::int64_t>;

Json opt(const std::optional<double>& v) { return v ? Json(*v) : Json(); }
std::optional<double> opt(const Json& j, const std::string& what) {
    if (j.isNull()) return std::nullopt;
    return j.asNumber(what);
}
double num(const Json& o, const std::string& k) { return o.at(k).asNumber(k); }
std::string str(const Json& o, const std::string& k) { return o.at(k).asString(k); }
// A count or sequence number: a JSON number without fraction, within int (6.7 and 1e10 are
// refused, never truncated or overflowed).
int integer(const Json& o, const std::string& k) {
    const double v = num(o, k);
    if (!(v == std::floor(v) && std::fabs(v) <= std::numeric_limits<int>::max()))
        throw InputError(k, numtext::shortest(v), "must be an integer within ±2147483647");
    return static_cast<int>(v);
}
// A document id: a whole number >= 0 that a double holds exactly (below 2^53).
std::int64_t wholeId(const Json& v, const std::string& what) {
    const double d = v.asNumber(what);
    if (!(d == std::floor(d) && d >= 0 && d <= 9007199254740992.0))
        throw InputError(what, numtext::shortest(d), "must be a whole id >= 0 (below 2^53)");
    return static_cast<std::int64_t>(d);
}
// A flag added by format version 2: absent (a version-1 document) reads false.
bool flag(const Json& o, const std::string& k) {
    const Json& v = o.get(k);
    return v.isNull() ? false : v.asBool(k);
}
// A row id in the document: null for none (0).
Json idJson(std::int64_t id) { return id ? Json(static_cast<double>(id)) : Json(); }
std::int64_t documentId(const Json& o) { return wholeId(o.at("id"), "id"); }
// The stored id of a document id (null: none); a dangling reference is refused.
std::int64_t mapId(const IdMap& m, const Json& v, const char* what) {
    if (v.isNull()) return 0;
    auto it = m.find(wholeId(v, what));
    if (it == m.end()) throw InputError(what, v.dump(), "refers to nothing in this document");
    return it->second;
}
template <class T, class F> Json arrayOf(const std::vector<T>& items, F toJson) {
    Json a = Json::Array{};
    for (const auto& x : items) a.push(toJson(x));
    return a;
}

// Materials: "kind" ply or isotropic.
Json plyJson(const laminate::PlyMaterial& m) {
    Json j;
    j["name"] = m.name, j["kind"] = "ply", j["E_L_Pa"] = m.E_L, j["E_T_Pa"] = m.E_T,
    j["nu_LT"] = m.nu_LT;
    j["G_LT_Pa"] = m.G_LT, j["density_kg_m3"] = m.density, j["ply_thickness_m"] = m.plyThickness;
    j["status"] = laminate::toString(m.status), j["source"] = m.source;
    return j;
}
laminate::PlyMaterial plyFromJson(const Json& m) {
    laminate::PlyMaterial p;
    p.name = str(m, "name"), p.E_L = num(m, "E_L_Pa"), p.E_T = num(m, "E_T_Pa"),
    p.nu_LT = num(m, "nu_LT");
    p.G_LT = num(m, "G_LT_Pa"), p.density = num(m, "density_kg_m3"),
    p.plyThickness = num(m, "ply_thickness_m");
    p.status = laminate::materialStatusFromString(str(m, "status")), p.source = str(m, "source");
    return p;
}
Json isoJson(const laminate::IsotropicMaterial& m) {
    Json j;
    j["name"] = m.name, j["kind"] = "isotropic", j["E_Pa"] = m.E, j["nu"] = m.nu, j["G_Pa"] = m.G;
    j["density_kg_m3"] = m.density, j["status"] = laminate::toString(m.status),
    j["source"] = m.source;
    return j;
}
laminate::IsotropicMaterial isoFromJson(const Json& m) {
    laminate::IsotropicMaterial i;
    i.name = str(m, "name"), i.E = num(m, "E_Pa"), i.nu = num(m, "nu"), i.G = num(m, "G_Pa");
    i.density = num(m, "density_kg_m3"),
    i.status = laminate::materialStatusFromString(str(m, "status"));
    i.source = str(m, "source");
    return i;
}
// The specimen's materials: its ply and, when stored, its fairing's.
Json materialsJson(Connection& c, const structure::Specimen& s) {
    MaterialRepository mr(c);
    Json a = Json::Array{};
    if (auto m = mr.findPly(s.plyMaterial)) a.push(plyJson(*m));
    if (auto m = mr.findIsotropic(s.fairingMaterial)) a.push(isoJson(*m));
    return a;
}
// A material already stored under the name must be the document's; a new one is inserted.
void importMaterials(Connection& c, const Json::Array& materials) {
    MaterialRepository mr(c);
    for (const auto& m : materials) {
        const std::string name = str(m, "name");
        Json stored;
        if (auto p = mr.findPly(name))
            stored = plyJson(*p);
        else if (auto i = mr.findIsotropic(name))
            stored = isoJson(*i);
        if (!stored.isNull()) {
            if (stored != m)
                throw InputError("material", name, "differs from the stored material of that name");
            continue;
        }
        if (str(m, "kind") == "ply")
            mr.insert(plyFromJson(m));
        else
            mr.insert(isoFromJson(m));
    }
}

Json specimenJson(const structure::Specimen& s) {
    Json j;
    j["code"] = s.code, j["layup"] = s.layup, j["kind"] = structure::toString(s.kind);
    j["free_length_m"] = s.freeLength, j["chord_m"] = s.chord, j["plies"] = s.plies;
    j["ply_material"] = s.plyMaterial, j["fairing"] = s.fairing,
    j["fairing_material"] = s.fairingMaterial;
    j["fairing_start_fraction"] = s.fairingStart, j["thickness_ratio"] = s.thicknessRatio;
    j["measured_thickness_m"] = opt(s.measuredThickness),
    j["measured_mass_kg"] = opt(s.measuredMass);
    j["k22c"] = opt(s.cubicTorsionStiffness), j["k22c_provenance"] = s.cubicTorsionProvenance;
    j["notes"] = s.notes;
    return j;
}
structure::Specimen specimenFromJson(const Json& j) {
    structure::Specimen s;
    s.code = str(j, "code"), s.layup = str(j, "layup"),
    s.kind = structure::specimenKindFromString(str(j, "kind"));
    s.freeLength = num(j, "free_length_m"), s.chord = num(j, "chord_m"),
    s.plies = integer(j, "plies");
    s.plyMaterial = str(j, "ply_material"), s.fairing = str(j, "fairing"),
    s.fairingMaterial = str(j, "fairing_material");
    s.fairingStart = num(j, "fairing_start_fraction"), s.thicknessRatio = num(j, "thickness_ratio");
    s.measuredThickness = opt(j.get("measured_thickness_m"), "measured_thickness_m");
    s.measuredMass = opt(j.get("measured_mass_kg"), "measured_mass_kg");
    s.cubicTorsionStiffness = opt(j.get("k22c"), "k22c");
    s.cubicTorsionProvenance = str(j, "k22c_provenance"), s.notes = str(j, "notes");
    return s;
}

Json gaugeJson(const lab::StrainGauge& g) {
    Json x;
    x["id"] = static_cast<double>(g.id), x["channel"] = toString(g.channel), x["model"] = g.model;
    x["serial"] = g.serial, x["gauge_factor"] = g.gaugeFactor,
    x["bridge_type"] = toString(g.bridge);
    x["excitation_V"] = g.excitation, x["amplifier_gain"] = g.amplifierGain;
    x["spanwise_position_m"] = g.spanwisePosition, x["location"] = g.location;
    x["calibration_due"] = g.calibrationDue;
    return x;
}
lab::StrainGauge gaugeFromJson(const Json& x, const std::string& specimenCode) {
    lab::StrainGauge g;
    g.specimenCode = specimenCode, g.channel = lab::gaugeChannelFromString(str(x, "channel")),
    g.model = str(x, "model");
    g.serial = str(x, "serial"), g.gaugeFactor = num(x, "gauge_factor");
    g.bridge = lab::bridgeTypeFromString(str(x, "bridge_type")),
    g.excitation = num(x, "excitation_V");
    g.amplifierGain = num(x, "amplifier_gain"), g.spanwisePosition = num(x, "spanwise_position_m");
    g.location = str(x, "location"), g.calibrationDue = str(x, "calibration_due");
    return g;
}

Json staticPointJson(const lab::StaticTestPoint& p) {
    Json q;
    q["sequence"] = p.sequence, q["load_N"] = opt(p.load), q["weights_kg"] = opt(p.weights);
    q["pointer_leading_m"] = opt(p.pointerLeading),
    q["pointer_trailing_m"] = opt(p.pointerTrailing);
    q["bending_output"] = p.bendingOutput, q["torsion_output"] = p.torsionOutput;
    q["deflection_m"] = opt(p.deflection), q["twist_rad"] = opt(p.twist);
    return q;
}
lab::StaticTestPoint staticPointFromJson(const Json& q) {
    lab::StaticTestPoint p;
    p.sequence = integer(q, "sequence"), p.load = opt(q.get("load_N"), "load_N");
    p.weights = opt(q.get("weights_kg"), "weights_kg");
    p.pointerLeading = opt(q.get("pointer_leading_m"), "pointer_leading_m");
    p.pointerTrailing = opt(q.get("pointer_trailing_m"), "pointer_trailing_m");
    p.bendingOutput = num(q, "bending_output"), p.torsionOutput = num(q, "torsion_output");
    p.deflection = opt(q.get("deflection_m"), "deflection_m"),
    p.twist = opt(q.get("twist_rad"), "twist_rad");
    return p;
}
Json staticTestJson(const lab::StaticTest& t) {
    Json x;
    x["id"] = static_cast<double>(t.id), x["label"] = t.label, x["date"] = t.date,
    x["operator"] = t.operatorName;
    x["load_chord_fraction"] = t.loadChordPosition, x["load_kind"] = toString(t.loadKind),
    x["output_unit"] = toString(t.outputUnit), x["notes"] = t.notes;
    x["simulated"] = t.simulated;
    x["points"] = arrayOf(t.points, staticPointJson);
    return x;
}
lab::StaticTest staticTestFromJson(const Json& x, const std::string& specimenCode) {
    lab::StaticTest t;
    t.specimenCode = specimenCode, t.label = str(x, "label"), t.date = str(x, "date"),
    t.operatorName = str(x, "operator");
    t.loadChordPosition = num(x, "load_chord_fraction"),
    t.outputUnit = lab::outputUnitFromString(str(x, "output_unit"));
    t.notes = str(x, "notes"), t.simulated = flag(x, "simulated");
    // Format version 1 had no load kind: a force test.
    if (const Json& k = x.get("load_kind"); !k.isNull())
        t.loadKind = lab::staticLoadKindFromString(k.asString("load_kind"),
                                                   "static test '" + t.label + "' load_kind");
    for (const auto& q : x.at("points").asArray("points"))
        t.points.push_back(staticPointFromJson(q));
    return t;
}

Json calibrationJson(const lab::Calibration& k) {
    Json x;
    x["id"] = static_cast<double>(k.id), x["channel"] = toString(k.channel);
    x["gauge_id"] = idJson(k.gaugeId);
    x["static_test_id"] = idJson(k.staticTestId);
    x["slope"] = k.slope, x["intercept"] = k.intercept, x["slope_std_error"] = k.slopeStdError;
    x["intercept_std_error"] = k.interceptStdError, x["r_squared"] = k.rSquared, x["n"] = k.n;
    x["residual_std_error"] = k.residualStdError, x["operator"] = k.operatorName,
    x["date"] = k.date;
    x["superseded_by"] = idJson(k.supersededBy);
    x["simulated"] = k.simulated;
    x["points"] = Json::Array{};
    for (const auto& [px, py] : k.points) x["points"].push(Json::Array{px, py});
    return x;
}
// The calibration without its superseded_by (set once every version is stored).
lab::Calibration calibrationFromJson(const Json& x, const std::string& specimenCode,
                                     const IdMap& gaugeIds, const IdMap& testIds) {
    lab::Calibration k;
    k.specimenCode = specimenCode, k.channel = lab::gaugeChannelFromString(str(x, "channel"));
    k.gaugeId = mapId(gaugeIds, x.get("gauge_id"), "calibration gauge_id");
    k.staticTestId = mapId(testIds, x.get("static_test_id"), "calibration static_test_id");
    k.slope = num(x, "slope"), k.intercept = num(x, "intercept"),
    k.slopeStdError = num(x, "slope_std_error");
    k.interceptStdError = num(x, "intercept_std_error"), k.rSquared = num(x, "r_squared"),
    k.n = integer(x, "n");
    k.residualStdError = num(x, "residual_std_error"), k.operatorName = str(x, "operator"),
    k.date = str(x, "date");
    k.simulated = flag(x, "simulated");
    for (const auto& p : x.at("points").asArray("points"))
        k.points.emplace_back(p.asArray("point").at(0).asNumber(),
                              p.asArray("point").at(1).asNumber());
    return k;
}
// Inserts every calibration version, then links each to the version that superseded it.
IdMap importCalibrations(Connection& c, const Json::Array& calibrations,
                         const std::string& specimenCode, const IdMap& gaugeIds,
                         const IdMap& testIds) {
    CalibrationRepository cr(c);
    IdMap calIds;
    std::vector<std::pair<std::int64_t, Json>> supersede;
    for (const auto& x : calibrations) {
        const std::int64_t id = cr.insert(calibrationFromJson(x, specimenCode, gaugeIds, testIds));
        calIds[documentId(x)] = id;
        supersede.emplace_back(id, x.get("superseded_by"));
    }
    for (const auto& [id, by] : supersede)
        if (!by.isNull()) {
            Statement up(c, "UPDATE calibrations SET superseded_by = ? WHERE id = ?");
            up.bindAll(mapId(calIds, by, "calibration superseded_by"), id).run();
        }
    return calIds;
}

Json modeJson(const lab::VibrationMode& m) {
    Json y;
    y["label"] = m.label, y["frequency_hz"] = m.frequency, y["damping_ratio"] = opt(m.dampingRatio);
    y["node_line_m"] = Json::Array{};
    for (const auto& n : m.nodeLine) y["node_line_m"].push(Json::Array{n.spanwise, n.chordwise});
    y["shape_points"] = Json::Array{};  // [x_m, y_m, amplitude]
    for (const auto& p : m.shapePoints) y["shape_points"].push(Json::Array{p.x, p.y, p.amplitude});
    return y;
}
lab::VibrationMode modeFromJson(const Json& y) {
    lab::VibrationMode m;
    m.label = str(y, "label"), m.frequency = num(y, "frequency_hz");
    m.dampingRatio = opt(y.get("damping_ratio"), "damping_ratio");
    for (const auto& n : y.at("node_line_m").asArray("node_line_m"))
        m.nodeLine.push_back({n.asArray().at(0).asNumber(), n.asArray().at(1).asNumber()});
    if (!y.get("shape_points").isNull())  // format version 1 had none
        for (const auto& p : y.at("shape_points").asArray("shape_points")) {
            const auto& a = p.asArray("shape point");
            if (a.size() != 3)
                throw InputError("shape point", p.dump(), "must be [x_m, y_m, amplitude]");
            m.shapePoints.push_back({a[0].asNumber(), a[1].asNumber(), a[2].asNumber()});
        }
    return m;
}
Json vibrationTestJson(const lab::VibrationTest& t) {
    Json x;
    x["method"] = toString(t.method), x["date"] = t.date, x["operator"] = t.operatorName,
    x["notes"] = t.notes;
    x["simulated"] = t.simulated;
    x["modes"] = arrayOf(t.modes, modeJson);
    return x;
}
lab::VibrationTest vibrationTestFromJson(const Json& x, const std::string& specimenCode) {
    lab::VibrationTest t;
    t.specimenCode = specimenCode, t.method = lab::vibrationMethodFromString(str(x, "method")),
    t.date = str(x, "date");
    t.operatorName = str(x, "operator"), t.notes = str(x, "notes"),
    t.simulated = flag(x, "simulated");
    for (const auto& y : x.at("modes").asArray("modes")) t.modes.push_back(modeFromJson(y));
    return t;
}

Json runJson(const lab::WindTunnelRun& r) {
    Json y;
    y["sequence"] = r.sequence, y["started_at"] = r.startedAt, y["ended_at"] = r.endedAt;
    y["status"] = toString(r.status), y["abort_reason"] = r.abortReason,
    y["velocity_mps"] = r.velocity;
    y["manometer_reading"] = opt(r.manometerReading), y["manometer_unit"] = r.manometerUnit;
    y["air_temperature_k"] = opt(r.airTemperature), y["air_pressure_pa"] = opt(r.airPressure);
    y["air_density_kg_m3"] = opt(r.airDensity), y["root_angle_rad"] = r.rootAngle;
    y["output_unit"] = toString(r.outputUnit);
    y["zero_bending_before"] = opt(r.zeroBendingBefore),
    y["zero_torsion_before"] = opt(r.zeroTorsionBefore);
    y["zero_bending_after"] = opt(r.zeroBendingAfter),
    y["zero_torsion_after"] = opt(r.zeroTorsionAfter);
    y["mean_bending"] = opt(r.meanBending), y["mean_torsion"] = opt(r.meanTorsion);
    y["osc_bending"] = opt(r.oscBending), y["osc_torsion"] = opt(r.oscTorsion);
    y["tip_deflection_mean_m"] = opt(r.tipDeflectionMean);
    y["tip_deflection_amplitude_m"] = opt(r.tipDeflectionAmplitude);
    y["tip_twist_mean_rad"] = opt(r.tipTwistMean),
    y["tip_twist_amplitude_rad"] = opt(r.tipTwistAmplitude);
    y["flutter_observed"] = r.flutterObserved, y["divergence_observed"] = r.divergenceObserved;
    y["frequency_hz"] = opt(r.frequency);
    y["simulated"] = r.simulated, y["notes"] = r.notes;
    y["bending_calibration_id"] = idJson(r.bendingCalibrationId);
    y["torsion_calibration_id"] = idJson(r.torsionCalibrationId);
    return y;
}
lab::WindTunnelRun runFromJson(const Json& y, std::int64_t seriesId, const IdMap& calIds) {
    lab::WindTunnelRun r;
    r.seriesId = seriesId, r.sequence = integer(y, "sequence"), r.startedAt = str(y, "started_at");
    r.endedAt = str(y, "ended_at"), r.status = lab::runStatusFromString(str(y, "status"));
    r.abortReason = str(y, "abort_reason"), r.velocity = num(y, "velocity_mps");
    r.manometerReading = opt(y.get("manometer_reading"), "manometer_reading");
    r.manometerUnit = str(y, "manometer_unit");
    r.airTemperature = opt(y.get("air_temperature_k"), "air_temperature_k");
    r.airPressure = opt(y.get("air_pressure_pa"), "air_pressure_pa");
    r.airDensity = opt(y.get("air_density_kg_m3"), "air_density_kg_m3");
    r.rootAngle = num(y, "root_angle_rad"),
    r.outputUnit = lab::outputUnitFromString(str(y, "output_unit"));
    const std::pair<const char*, std::optional<double>*> o[] = {
        {"zero_bending_before", &r.zeroBendingBefore},
        {"zero_torsion_before", &r.zeroTorsionBefore},
        {"zero_bending_after", &r.zeroBendingAfter},
        {"zero_torsion_after", &r.zeroTorsionAfter},
        {"mean_bending", &r.meanBending},
        {"mean_torsion", &r.meanTorsion},
        {"osc_bending", &r.oscBending},
        {"osc_torsion", &r.oscTorsion},
        {"tip_deflection_mean_m", &r.tipDeflectionMean},
        {"tip_deflection_amplitude_m", &r.tipDeflectionAmplitude},
        {"tip_twist_mean_rad", &r.tipTwistMean},
        {"tip_twist_amplitude_rad", &r.tipTwistAmplitude},
        {"frequency_hz", &r.frequency}};
    for (const auto& [k, p] : o) *p = opt(y.get(k), k);
    r.flutterObserved = y.at("flutter_observed").asBool("flutter_observed");
    r.divergenceObserved = flag(y, "divergence_observed");
    r.simulated = y.at("simulated").asBool("simulated"), r.notes = str(y, "notes");
    r.bendingCalibrationId =
        mapId(calIds, y.get("bending_calibration_id"), "run bending_calibration_id");
    r.torsionCalibrationId =
        mapId(calIds, y.get("torsion_calibration_id"), "run torsion_calibration_id");
    return r;
}
Json seriesJson(const lab::TestSeries& s, const std::vector<lab::WindTunnelRun>& runs) {
    Json x;
    x["name"] = s.name, x["kind"] = toString(s.kind), x["tunnel"] = s.tunnel, x["date"] = s.date;
    x["operator"] = s.operatorName, x["model_options"] = Json::parse(s.modelOptionsJson),
    x["notes"] = s.notes;
    x["simulated"] = s.simulated;
    x["runs"] = arrayOf(runs, runJson);
    return x;
}
// The series without its runs (they need the series' stored id).
lab::TestSeries seriesFromJson(const Json& x, const std::string& specimenCode) {
    lab::TestSeries ts;
    ts.name = str(x, "name"), ts.specimenCode = specimenCode,
    ts.kind = lab::seriesKindFromString(str(x, "kind"));
    ts.tunnel = str(x, "tunnel"), ts.date = str(x, "date"), ts.operatorName = str(x, "operator");
    ts.modelOptionsJson = x.at("model_options").dump(), ts.notes = str(x, "notes");
    ts.simulated = flag(x, "simulated");
    return ts;
}

// Version 2 added the simulated / divergence_observed flags and the shape points; a
// version-1 document reads them as false / none.
void checkFormat(const Json& d) {
    if (d.get("format") != Json("flutterlab-specimen") ||
        (d.get("format_version") != Json(1) && d.get("format_version") != Json(2)))
        throw InputError("specimen JSON format",
                         d.get("format").dump() + " version " + d.get("format_version").dump(),
                         "must be flutterlab-specimen version 1 or 2");
}
}  // namespace

Json specimenToJson(Connection& c, const std::string& code) {
    auto s = SpecimenRepository(c).find(code);
    if (!s) throw InputError("specimen", code, "is not in the database");
    Json d;
    d["format"] = "flutterlab-specimen";
    d["format_version"] = 2;
    d["materials"] = materialsJson(c, *s);
    d["specimen"] = specimenJson(*s);
    d["gauges"] = arrayOf(GaugeRepository(c).forSpecimen(code), gaugeJson);
    d["static_tests"] = arrayOf(StaticTestRepository(c).forSpecimen(code), staticTestJson);
    d["calibrations"] = arrayOf(CalibrationRepository(c).forSpecimen(code), calibrationJson);
    d["vibration_tests"] = arrayOf(VibrationRepository(c).forSpecimen(code), vibrationTestJson);
    d["series"] = Json::Array{};
    RunRepository rr(c);
    for (const auto& ts : SeriesRepository(c).forSpecimen(code))
        d["series"].push(seriesJson(ts, rr.forSeries(ts.id)));
    return d;
}

std::string exportSpecimenJson(Connection& c, const std::string& code) {
    return specimenToJson(c, code).dump(2) + "\n";
}

std::string importSpecimenJson(Connection& c, const std::string& text) {
    const Json d = Json::parse(text);
    checkFormat(d);
    Transaction tx(c);
    importMaterials(c, d.at("materials").asArray("materials"));
    const structure::Specimen s = specimenFromJson(d.at("specimen"));
    SpecimenRepository(c).insert(s);

    IdMap gaugeIds, testIds;
    for (const auto& x : d.at("gauges").asArray("gauges"))
        gaugeIds[documentId(x)] = GaugeRepository(c).insert(gaugeFromJson(x, s.code));
    for (const auto& x : d.at("static_tests").asArray("static_tests"))
        testIds[documentId(x)] = StaticTestRepository(c).insert(staticTestFromJson(x, s.code));
    const IdMap calIds = importCalibrations(c, d.at("calibrations").asArray("calibrations"), s.code,
                                            gaugeIds, testIds);
    for (const auto& x : d.at("vibration_tests").asArray("vibration_tests"))
        VibrationRepository(c).insert(vibrationTestFromJson(x, s.code));
    RunRepository rr(c);
    for (const auto& x : d.at("series").asArray("series")) {
        const std::int64_t sid = SeriesRepository(c).insert(seriesFromJson(x, s.code));
        for (const auto& y : x.at("runs").asArray("runs")) rr.insert(runFromJson(y, sid, calIds));
    }
    tx.commit();
    return s.code;
}

}  // namespace flutter::db
