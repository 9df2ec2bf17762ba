#include "core/aero/AirfoilFrame.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/io/Csv.h"
#include "core/lab/LabRecords.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/AirfoilRepository.h"
#include "db/ExportFolder.h"
#include "db/GaugeRepository.h"
#include "db/LabCsv.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace flutter::db {

namespace u = flutter::units;

namespace {

// Row access by header name with record-naming errors ("gauges CSV line 4 gauge_factor").
class Rows {
public:
    Rows(const std::string& text, const std::string& what, const std::vector<std::string>& allowed)
        : what_(what) {
        t_ = csv::parse(text);
        std::set<std::string> seen;
        for (const auto& h : t_.header) {
            if (std::find(allowed.begin(), allowed.end(), h) == allowed.end())
                throw InputError(what + " CSV header", h,
                                 "is not a known column (see docs/database.md)");
            if (!seen.insert(h).second) throw InputError(what + " CSV header", h, "appears twice");
        }
        for (size_t r = 0; r < t_.rows.size(); ++r)
            if (t_.rows[r].size() != t_.header.size())
                throw InputError(what + " CSV line " + std::to_string(t_.rowLines[r]) + " fields",
                                 std::to_string(t_.rows[r].size()),
                                 "must equal the header's " + std::to_string(t_.header.size()));
    }
    size_t size() const { return t_.rows.size(); }
    void at(size_t r) { r_ = r; }
    std::string where(const std::string& col) const {
        return what_ + " CSV line " + std::to_string(t_.rowLines[r_]) + " " + col;
    }
    bool has(const std::string& col) const { return t_.column(col) >= 0; }
    std::string text(const std::string& col, const std::string& fallback = "") const {
        int c = t_.column(col);
        return c < 0 ? fallback : t_.rows[r_][static_cast<size_t>(c)];
    }
    std::string required(const std::string& col) const {
        if (!has(col)) throw InputError(what_ + " CSV header", col, "column is missing");
        return text(col);
    }
    double num(const std::string& col) const { return csv::toDouble(required(col), where(col)); }
    std::optional<double> opt(const std::string& col) const {
        const std::string s = text(col);
        if (s.empty()) return std::nullopt;
        return csv::toDouble(s, where(col));
    }
    int integer(const std::string& col, int fallback) const {
        const std::string s = text(col);
        if (s.empty()) return fallback;
        const double d = csv::toDouble(s, where(col));
        if (!(std::fabs(d) <= 1e9) || d != std::floor(d))
            throw InputError(where(col), s, "must be an integer");
        return static_cast<int>(d);
    }
    std::int64_t id(const std::string& col) const { return integer(col, 0); }
    bool flag(const std::string& col) const {
        const std::string s = text(col);
        if (s.empty() || s == "0" || s == "false" || s == "no") return false;
        if (s == "1" || s == "true" || s == "yes") return true;
        throw InputError(where(col), s, "must be 0/1, true/false or yes/no");
    }
    const csv::Table& table() const { return t_; }

private:
    csv::Table t_;
    std::string what_;
    size_t r_ = 0;
};

template <class F> std::optional<double> mapOpt(const std::optional<double>& v, F f) {
    if (!v) return std::nullopt;
    return f(*v);
}

std::string label(const std::string& entity, const std::string& source) {
    return source.empty() ? entity : source;
}

int importMaterials(Connection& c, const std::string& text) {
    const laminate::MaterialLibrary lib =
        laminate::MaterialLibrary::fromCsv(text);  // validates each row
    MaterialRepository repo(c);
    for (const auto& m : lib.plies) repo.insert(m);
    for (const auto& m : lib.isotropic) repo.insert(m);
    return static_cast<int>(lib.plies.size() + lib.isotropic.size());
}

int importSpecimens(Connection& c, const std::string& text, const std::string& what) {
    std::vector<structure::Specimen> list;
    const csv::Table probe = csv::parse(text);
    if (probe.column("id") >= 0 && probe.column("free_length_m") >= 0) {
        list = structure::specimensFromCsv(text);  // the resources/specimens.csv format
    } else {
        Rows rows(text, what, csvHeader(CsvEntity::Specimens));
        for (size_t r = 0; r < rows.size(); ++r) {
            rows.at(r);
            structure::Specimen s;
            s.code = rows.required("code");
            s.layup = rows.required("layup");
            s.kind = structure::specimenKindFromString(rows.required("kind"));
            s.freeLength = u::mmToM(rows.num("free_length_mm"));
            s.chord = u::mmToM(rows.num("chord_mm"));
            s.plies = rows.integer("plies", 0);
            s.plyMaterial = rows.text("ply_material", s.plyMaterial);
            s.fairing = rows.text("fairing", "none");
            if (s.fairing.empty()) s.fairing = "none";
            s.fairingMaterial = rows.text("fairing_material", s.fairingMaterial);
            if (auto v = rows.opt("fairing_start_fraction")) s.fairingStart = *v;
            if (auto v = rows.opt("thickness_ratio"))
                s.thicknessRatio = *v;
            else if (s.hasFairing() && s.fairing.size() == 8)
                s.thicknessRatio = std::atoi(s.fairing.c_str() + 6) / 100.0;
            s.measuredThickness = mapOpt(rows.opt("measured_thickness_mm"), u::mmToM);
            s.measuredMass = mapOpt(rows.opt("measured_mass_g"), u::gToKg);
            s.cubicTorsionStiffness = rows.opt("k22c");
            s.cubicTorsionProvenance = rows.text("k22c_provenance");
            s.notes = rows.text("notes");
            s.validate();
            list.push_back(s);
        }
    }
    SpecimenRepository repo(c);
    for (const auto& s : list) repo.insert(s);
    return static_cast<int>(list.size());
}

int importGauges(Connection& c, const std::string& text, const std::string& what) {
    Rows rows(text, what, csvHeader(CsvEntity::Gauges));
    std::vector<lab::StrainGauge> list;
    for (size_t r = 0; r < rows.size(); ++r) {
        rows.at(r);
        lab::StrainGauge g;
        g.specimenCode = rows.required("specimen");
        g.channel = lab::gaugeChannelFromString(rows.required("channel"), rows.where("channel"));
        g.model = rows.text("model");
        g.serial = rows.required("serial");
        g.gaugeFactor = rows.num("gauge_factor");
        g.bridge =
            lab::bridgeTypeFromString(rows.required("bridge_type"), rows.where("bridge_type"));
        g.excitation = rows.num("excitation_V");
        g.amplifierGain = rows.num("amplifier_gain");
        g.spanwisePosition = u::mmToM(rows.num("spanwise_position_mm"));
        g.location = rows.text("location");
        g.calibrationDue = rows.text("calibration_due");
        g.validate();
        list.push_back(g);
    }
    GaugeRepository repo(c);
    for (const auto& g : list) repo.insert(g);
    return static_cast<int>(list.size());
}

int importStaticPoints(Connection& c, const std::string& text, const std::string& what,
                       int& simulated) {
    Rows rows(text, what, csvHeader(CsvEntity::StaticPoints));
    std::vector<lab::StaticTest> tests;  // in order of first appearance
    std::map<std::pair<std::string, std::string>, size_t> index;
    for (size_t r = 0; r < rows.size(); ++r) {
        rows.at(r);
        lab::StaticTest t;
        t.specimenCode = rows.required("specimen");
        t.label = rows.required("test");
        t.date = rows.text("date");
        t.operatorName = rows.text("operator");
        if (auto v = rows.opt("load_chord_fraction")) t.loadChordPosition = *v;
        t.outputUnit =
            lab::outputUnitFromString(rows.required("output_unit"), rows.where("output_unit"));
        t.simulated = rows.flag("simulated");
        if (const std::string k = rows.text("load_kind"); !k.empty())
            t.loadKind = lab::staticLoadKindFromString(k, rows.where("load_kind"));
        auto key = std::make_pair(t.specimenCode, t.label);
        auto it = index.find(key);
        if (it == index.end()) {
            it = index.emplace(key, tests.size()).first;
            tests.push_back(t);
        } else {
            const auto& first = tests[it->second];
            if (first.date != t.date || first.operatorName != t.operatorName ||
                first.outputUnit != t.outputUnit ||
                first.loadChordPosition != t.loadChordPosition || first.simulated != t.simulated ||
                first.loadKind != t.loadKind)
                throw InputError(
                    rows.where("date/operator/output_unit/load_chord_fraction/simulated/load_kind"),
                    t.label, "must be the same on every row of a test");
        }
        lab::StaticTestPoint p;
        p.sequence = rows.integer("point", static_cast<int>(tests[it->second].points.size()));
        p.load = rows.opt("load_N");
        p.weights = mapOpt(rows.opt("weights_g"), u::gToKg);
        p.pointerLeading = mapOpt(rows.opt("pointer_leading_mm"), u::mmToM);
        p.pointerTrailing = mapOpt(rows.opt("pointer_trailing_mm"), u::mmToM);
        p.bendingOutput = rows.num("bending_output");
        p.torsionOutput = rows.num("torsion_output");
        p.deflection = mapOpt(rows.opt("deflection_mm"), u::mmToM);
        p.twist = mapOpt(rows.opt("twist_deg"), u::degToRad);
        tests[it->second].points.push_back(p);
    }
    StaticTestRepository repo(c);
    int n = 0;
    for (const auto& t : tests) {
        t.validate();
        n += static_cast<int>(t.points.size());
        if (t.simulated) simulated += static_cast<int>(t.points.size());
    }
    for (const auto& t : tests) {
        if (auto id = repo.findId(t.specimenCode, t.label)) {
            if (repo.find(*id)->simulated != t.simulated)
                throw InputError("static test '" + t.label + "' of specimen " + t.specimenCode +
                                     " simulated",
                                 t.simulated ? "1" : "0", "must match the stored test");
            repo.addPoints(*id, t.points);
        } else {
            repo.insert(t);
        }
    }
    return n;
}

// One run of a runs CSV row (lab units converted to SI here); `specimenCode` is the row's.
lab::WindTunnelRun runFromRow(Rows& rows, const std::string& specimenCode, int& simulated) {
    lab::WindTunnelRun w;
    w.specimenCode = specimenCode;
    w.sequence = rows.integer("sequence", -1);
    if (w.sequence < 0)
        throw InputError(rows.where("sequence"), rows.text("sequence"), "is required, >= 0");
    w.startedAt = rows.required("started_at");
    w.endedAt = rows.text("ended_at");
    w.status = lab::runStatusFromString(rows.required("status"), rows.where("status"));
    w.abortReason = rows.text("abort_reason");
    w.velocity = rows.num("velocity_m_s");
    w.manometerReading = rows.opt("manometer_reading");
    w.manometerUnit = rows.text("manometer_unit");
    w.airTemperature = mapOpt(rows.opt("air_temperature_C"), u::celsiusToKelvin);
    w.airPressure = mapOpt(rows.opt("air_pressure_kPa"), u::kpaToPa);
    w.airDensity = rows.opt("air_density_kg_m3");
    w.rootAngle = u::degToRad(rows.num("root_angle_deg"));
    w.outputUnit =
        lab::outputUnitFromString(rows.required("output_unit"), rows.where("output_unit"));
    w.zeroBendingBefore = rows.opt("zero_bending_before");
    w.zeroTorsionBefore = rows.opt("zero_torsion_before");
    w.zeroBendingAfter = rows.opt("zero_bending_after");
    w.zeroTorsionAfter = rows.opt("zero_torsion_after");
    w.meanBending = rows.opt("mean_bending");
    w.meanTorsion = rows.opt("mean_torsion");
    w.oscBending = rows.opt("osc_bending");
    w.oscTorsion = rows.opt("osc_torsion");
    w.tipDeflectionMean = mapOpt(rows.opt("tip_deflection_mean_mm"), u::mmToM);
    w.tipDeflectionAmplitude = mapOpt(rows.opt("tip_deflection_amplitude_mm"), u::mmToM);
    w.tipTwistMean = mapOpt(rows.opt("tip_twist_mean_deg"), u::degToRad);
    w.tipTwistAmplitude = mapOpt(rows.opt("tip_twist_amplitude_deg"), u::degToRad);
    w.flutterObserved = rows.flag("flutter_observed");
    w.divergenceObserved = rows.flag("divergence_observed");
    w.frequency = rows.opt("frequency_Hz");
    w.simulated = rows.flag("simulated");
    if (w.simulated) ++simulated;
    w.bendingCalibrationId = rows.id("bending_calibration_id");
    w.torsionCalibrationId = rows.id("torsion_calibration_id");
    w.notes = rows.text("notes");
    return w;
}

int importRuns(Connection& c, const std::string& text, const std::string& what, int& simulated) {
    Rows rows(text, what, csvHeader(CsvEntity::Runs));
    std::vector<lab::TestSeries> series;
    std::map<std::string, std::vector<lab::WindTunnelRun>> runs;
    for (size_t r = 0; r < rows.size(); ++r) {
        rows.at(r);
        lab::TestSeries s;
        s.name = rows.required("series");
        s.specimenCode = rows.text("specimen");
        s.kind = lab::seriesKindFromString(rows.required("series_kind"), rows.where("series_kind"));
        s.tunnel = rows.text("tunnel");
        s.date = rows.text("series_date");
        s.operatorName = rows.text("operator");
        s.modelOptionsJson = rows.text("model_options_json", "{}");
        if (s.modelOptionsJson.empty()) s.modelOptionsJson = "{}";
        s.simulated = rows.flag("series_simulated");
        if (!runs.count(s.name)) {
            s.validate();
            series.push_back(s);
        } else {  // every row of a series names the series' specimen
            const auto first = std::find_if(series.begin(), series.end(),
                                            [&](const auto& x) { return x.name == s.name; });
            if (first->specimenCode != s.specimenCode)
                throw InputError(rows.where("specimen"), s.specimenCode,
                                 "must be the specimen of series '" + s.name +
                                     "' on its first row (" + first->specimenCode + ")");
        }
        lab::WindTunnelRun w = runFromRow(rows, s.specimenCode, simulated);
        w.validate();
        runs[s.name].push_back(w);
    }
    SeriesRepository sr(c);
    RunRepository rr(c);
    int n = 0;
    for (const auto& s : series) {
        std::int64_t sid;
        std::vector<lab::WindTunnelRun> all;
        if (auto old = sr.find(s.name)) {
            if (old->specimenCode != s.specimenCode || old->kind != s.kind)
                throw InputError("series '" + s.name + "' specimen/kind",
                                 s.specimenCode + "/" + lab::toString(s.kind),
                                 "must match the stored series (" + old->specimenCode + "/" +
                                     lab::toString(old->kind) + ")");
            sid = old->id;
            all = rr.forSeries(sid);
        } else {
            sid = sr.insert(s);
        }
        auto& mine = runs[s.name];
        for (auto& w : mine) w.seriesId = sid;
        all.insert(all.end(), mine.begin(), mine.end());
        lab::validateRunSequence(all);  // stored and new runs together: unique, monotone
        for (const auto& w : mine) rr.insert(w, false);
        n += static_cast<int>(mine.size());
    }
    return n;
}

// Measured mode-shape points (docs/database.md): each row names a stored vibration test by id
// (and optionally its specimen, checked), a mode by its 1-based number or its label, and a
// point in mm with its amplitude. The points of every mode named replace its stored ones.
int importModeShapes(Connection& c, const std::string& text, const std::string& what) {
    Rows rows(text, what, csvHeader(CsvEntity::ModeShapes));
    VibrationRepository repo(c);
    std::map<std::int64_t, lab::VibrationTest> tests;
    std::set<std::pair<std::int64_t, size_t>> replaced;
    for (size_t r = 0; r < rows.size(); ++r) {
        rows.at(r);
        const std::int64_t id = rows.id("test");
        auto it = tests.find(id);
        if (it == tests.end()) {
            auto t = repo.find(id);
            if (!t)
                throw InputError(rows.where("test"), rows.text("test"),
                                 "is not a stored vibration test id");
            it = tests.emplace(id, *t).first;
        }
        auto& t = it->second;
        if (rows.has("specimen") && !rows.text("specimen").empty() &&
            rows.text("specimen") != t.specimenCode)
            throw InputError(rows.where("specimen"), rows.text("specimen"),
                             "must be the test's specimen (" + t.specimenCode + ")");
        const std::string m = rows.required("mode");
        size_t k = t.modes.size();
        for (size_t i = 0; i < t.modes.size(); ++i)
            if (t.modes[i].label == m) k = i;
        if (k == t.modes.size()) {
            const int n = rows.integer("mode", 0);
            if (n < 1 || n > static_cast<int>(t.modes.size()))
                throw InputError(rows.where("mode"), m,
                                 "must be a mode label or number 1.." +
                                     std::to_string(t.modes.size()) + " of vibration test " +
                                     std::to_string(id));
            k = static_cast<size_t>(n - 1);
        }
        if (replaced.insert({id, k}).second) t.modes[k].shapePoints.clear();
        t.modes[k].shapePoints.push_back(
            {u::mmToM(rows.num("x_mm")), u::mmToM(rows.num("y_mm")), rows.num("amplitude")});
    }
    for (const auto& [id, t] : tests) repo.update(t);  // validates every point
    return static_cast<int>(rows.size());
}

std::string frameNameOf(const std::string& source) {
    std::string base = source.substr(source.find_last_of('/') + 1);
    if (base.rfind("frame_", 0) == 0 && base.size() > 10 &&
        base.substr(base.size() - 4) == ".csv") {
        // `db export` writes frame_<exportName(name)>.csv (db/ExportFolder.h)
        const std::string stem = base.substr(6, base.size() - 10);
        return decodeExportName(stem).value_or(stem);
    }
    if (auto dot = base.rfind('.'); dot != std::string::npos) return base.substr(0, dot);
    return base;
}

}  // namespace

ImportResult importCsv(Connection& c, CsvEntity e, const std::string& text,
                       const std::string& source) {
    const std::string what = label(toString(e), source);
    Transaction tx(c);  // one transaction per import: all records or none
    ImportResult r;
    r.entity = e;
    switch (e) {
    case CsvEntity::Materials: r.records = importMaterials(c, text); break;
    case CsvEntity::Specimens: r.records = importSpecimens(c, text, what); break;
    case CsvEntity::Gauges: r.records = importGauges(c, text, what); break;
    case CsvEntity::StaticPoints: r.records = importStaticPoints(c, text, what, r.simulated); break;
    case CsvEntity::Runs: r.records = importRuns(c, text, what, r.simulated); break;
    case CsvEntity::ModeShapes: r.records = importModeShapes(c, text, what); break;
    case CsvEntity::Frame: {
        const std::string name = frameNameOf(source.empty() ? "frame" : source);
        AirfoilRepository(c).insertFrame(aero::parseAirfoilFrame(text, name));
        r.records = 1;
        break;
    }
    }
    tx.commit();
    return r;
}

ImportResult importCsvFile(Connection& c, CsvEntity e, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("CSV file", path, "cannot be opened");
    std::stringstream ss;
    ss << in.rdbuf();
    return importCsv(c, e, ss.str(), path);
}

}  // namespace flutter::db
