#include "core/aero/AirfoilFrame.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/io/Csv.h"
#include "core/io/NumberText.h"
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
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace flutter::db {

namespace u = flutter::units;

namespace {

// Row access by header name, one row at a time from a csv::Reader (the file is never held whole),
// with record-naming errors ("gauges CSV line 4 gauge_factor"). Every value is read from the text
// as typed; errors name the column and that text (docs/database.md, "CSV files").
class Rows {
public:
    // Reads the header row; a file without one is refused (csv::throwNoDataRows).
    Rows(csv::Reader& in, const std::string& what) : in_(in), what_(what) {
        if (!in_.next(header_)) csv::throwNoDataRows(what_, false);
    }
    // Refuses a column outside `allowed` (a unit typo such as free_length_m for free_length_mm
    // would otherwise drop the value) and a column named twice.
    void allow(const std::vector<std::string>& allowed) const {
        std::set<std::string> seen;
        for (const auto& h : header_) {
            if (std::find(allowed.begin(), allowed.end(), h) == allowed.end())
                throw InputError(what_ + " CSV header", h,
                                 "is not a known column (see docs/database.md)");
            if (!seen.insert(h).second) throw InputError(what_ + " CSV header", h, "appears twice");
        }
    }
    // The next data row; false after the last. A file with a header and no data row is refused.
    bool next() {
        if (!in_.next(row_)) {
            if (count_ == 0) csv::throwNoDataRows(what_, true);
            return false;
        }
        ++count_;
        if (row_.size() != header_.size())
            throw InputError(what_ + " CSV line " + std::to_string(in_.line()) + " fields",
                             std::to_string(row_.size()),
                             "must equal the header's " + std::to_string(header_.size()));
        return true;
    }
    int count() const { return count_; }
    int line() const { return in_.line(); }
    const std::string& what() const { return what_; }
    std::string where(const std::string& col) const {
        return what_ + " CSV line " + std::to_string(in_.line()) + " " + col;
    }
    int column(const std::string& col) const {
        for (size_t i = 0; i < header_.size(); ++i)
            if (header_[i] == col) return static_cast<int>(i);
        return -1;
    }
    bool has(const std::string& col) const { return column(col) >= 0; }
    std::string text(const std::string& col, const std::string& fallback = "") const {
        const int c = column(col);
        return c < 0 ? fallback : row_[static_cast<size_t>(c)];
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
    // A decimal integer (numtext::parseInteger: no fraction, exponent or hex, no overflow)
    // within [lo, hi]; `fallback` when the cell is empty or the column absent.
    std::int64_t integer(const std::string& col, std::int64_t fallback,
                         std::int64_t lo = std::numeric_limits<int>::min(),
                         std::int64_t hi = std::numeric_limits<int>::max()) const {
        const std::string s = text(col);
        if (s.empty()) return fallback;
        std::string why;
        const auto v = numtext::parseInteger(csv::trim(s), &why);
        if (!v) throw InputError(where(col), s, why);
        if (*v < lo || *v > hi)
            throw InputError(where(col), s,
                             "must be an integer in [" + numtext::integer(lo) + ", " +
                                 numtext::integer(hi) + "]");
        return *v;
    }
    int intValue(const std::string& col, int fallback) const {
        return static_cast<int>(integer(col, fallback));
    }
    std::int64_t id(const std::string& col) const {
        return integer(col, 0, 0, std::numeric_limits<std::int64_t>::max());
    }
    bool flag(const std::string& col) const {
        const std::string s = text(col);
        if (s.empty() || s == "0" || s == "false" || s == "no") return false;
        if (s == "1" || s == "true" || s == "yes") return true;
        throw InputError(where(col), s, "must be 0/1, true/false or yes/no");
    }

private:
    csv::Reader& in_;
    std::string what_;
    std::vector<std::string> header_, row_;
    int count_ = 0;
};

// A record field as its validate() names it, and the lab-unit CSV column (mm, g, deg, °C, kPa) it
// was converted from; `below` is the rule to state instead of "must be positive" when the unit
// has an offset (°C).
struct FieldColumn {
    const char* field;
    const char* column;
    const char* below = nullptr;
};

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Runs a record's parse, validate() and insert (`check`); a refusal names the row. A value
// converted from a lab unit is named by its column and its text as typed, in the unit typed
// (air_temperature_C = -300, not the -26.85 K it became); other fields keep the record's words
// ("specimen X-1 layup = ...").
template <class F>
void validateRow(const Rows& rows, const std::vector<FieldColumn>& columns, F check) {
    try {
        check();
    } catch (const InputError& e) {
        // Names its cell already, or is about the header (a column missing), not this row.
        if (e.field().find(" CSV line ") != std::string::npos ||
            e.field().find(" CSV header") != std::string::npos)
            throw;
        for (const auto& fc : columns) {
            if (!endsWith(e.field(), fc.field) || !rows.has(fc.column)) continue;
            const bool offset = fc.below && e.rule() == "must be positive";
            throw InputError(rows.where(fc.column), rows.text(fc.column),
                             offset ? fc.below : e.rule());
        }
        throw InputError(rows.where(e.field()), e.value(), e.rule());
    }
}

template <class F> std::optional<double> mapOpt(const std::optional<double>& v, F f) {
    if (!v) return std::nullopt;
    return f(*v);
}

std::string label(const std::string& entity, const std::string& source) {
    return source.empty() ? entity : source;
}

// One materials row, validated and stored.
void materialRow(MaterialRepository& repo, const Rows& rows) {
    const std::string kind = rows.text("kind");
    const auto status = laminate::materialStatusFromString(rows.text("status"));
    if (kind == "ply") {
        laminate::PlyMaterial m;
        m.name = rows.text("name");
        m.E_L = rows.num("E_L_Pa");
        m.E_T = rows.num("E_T_Pa");
        m.nu_LT = rows.num("nu_LT");
        m.G_LT = rows.num("G_LT_Pa");
        m.density = rows.num("density_kg_m3");
        m.plyThickness = rows.num("ply_thickness_m");
        m.status = status;
        m.source = rows.text("source");
        m.validate();
        repo.insert(m);
    } else if (kind == "isotropic") {
        laminate::IsotropicMaterial m;
        m.name = rows.text("name");
        m.E = rows.num("E_L_Pa");
        m.nu = rows.num("nu_LT");
        m.G = rows.opt("G_LT_Pa").value_or(m.E / (2 * (1 + m.nu)));
        m.density = rows.num("density_kg_m3");
        m.status = status;
        m.source = rows.text("source");
        m.validate();
        repo.insert(m);
    } else {
        throw InputError(rows.where("kind"), kind, "must be 'ply' or 'isotropic'");
    }
}

// The resources/materials.csv format, one row at a time (the rules are the materials'
// validate()); stored as it comes.
int importMaterials(Connection& c, Rows& rows) {
    rows.allow(csvHeader(CsvEntity::Materials));
    for (const char* col : {"name", "kind", "E_L_Pa", "nu_LT", "density_kg_m3", "status"})
        if (!rows.has(col)) throw InputError(rows.what() + " CSV header", col, "column is missing");
    MaterialRepository repo(c);
    while (rows.next()) validateRow(rows, {}, [&] { materialRow(repo, rows); });
    return rows.count();
}

const std::vector<FieldColumn>& specimenColumns() {
    static const std::vector<FieldColumn> cols = {{"free length", "free_length_mm"},
                                                  {"chord", "chord_mm"},
                                                  {"measured thickness", "measured_thickness_mm"},
                                                  {"measured mass", "measured_mass_g"}};
    return cols;
}

// The thickness ratio a NACA00tt fairing names (0.tt).
double nacaThickness(const structure::Specimen& s) {
    return std::atoi(s.fairing.c_str() + 6) / 100.0;
}

// One row of the resources/specimens.csv format (SI): id, layup, kind, free_length_m, chord_m,
// plies, fairing, fairing_start_fraction, notes.
structure::Specimen resourcesSpecimen(const Rows& rows) {
    structure::Specimen s;
    s.code = rows.required("id");
    s.layup = rows.required("layup");
    s.kind = structure::specimenKindFromString(rows.required("kind"));
    s.freeLength = rows.num("free_length_m");
    s.chord = rows.num("chord_m");
    s.plies = rows.intValue("plies", 0);
    s.fairing = rows.text("fairing", "none");
    if (s.fairing.empty()) s.fairing = "none";
    if (s.hasFairing()) {
        if (auto v = rows.opt("fairing_start_fraction")) s.fairingStart = *v;
        if (s.fairing.size() == 8) s.thicknessRatio = nacaThickness(s);
    }
    s.notes = rows.text("notes");
    return s;
}

// One row of the specimens CSV (lab units: mm, g).
structure::Specimen labSpecimen(const Rows& rows) {
    structure::Specimen s;
    s.code = rows.required("code");
    s.layup = rows.required("layup");
    s.kind = structure::specimenKindFromString(rows.required("kind"));
    s.freeLength = u::mmToM(rows.num("free_length_mm"));
    s.chord = u::mmToM(rows.num("chord_mm"));
    s.plies = rows.intValue("plies", 0);
    s.plyMaterial = rows.text("ply_material", s.plyMaterial);
    s.fairing = rows.text("fairing", "none");
    if (s.fairing.empty()) s.fairing = "none";
    s.fairingMaterial = rows.text("fairing_material", s.fairingMaterial);
    if (auto v = rows.opt("fairing_start_fraction")) s.fairingStart = *v;
    if (auto v = rows.opt("thickness_ratio"))
        s.thicknessRatio = *v;
    else if (s.hasFairing() && s.fairing.size() == 8)
        s.thicknessRatio = nacaThickness(s);
    s.measuredThickness = mapOpt(rows.opt("measured_thickness_mm"), u::mmToM);
    s.measuredMass = mapOpt(rows.opt("measured_mass_g"), u::gToKg);
    s.cubicTorsionStiffness = rows.opt("k22c");
    s.cubicTorsionProvenance = rows.text("k22c_provenance");
    s.notes = rows.text("notes");
    return s;
}

// Either specimens format (the header tells which), validated and stored row by row.
int importSpecimens(Connection& c, Rows& rows) {
    const bool resources = rows.has("id") && rows.has("free_length_m");
    rows.allow(resources
                   ? std::vector<std::string>{"id", "layup", "kind", "free_length_m", "chord_m",
                                              "plies", "fairing", "fairing_start_fraction", "notes"}
                   : csvHeader(CsvEntity::Specimens));
    SpecimenRepository repo(c);
    while (rows.next())
        validateRow(rows, specimenColumns(),
                    [&] { repo.insert(resources ? resourcesSpecimen(rows) : labSpecimen(rows)); });
    return rows.count();
}

int importGauges(Connection& c, Rows& rows) {
    rows.allow(csvHeader(CsvEntity::Gauges));
    const std::vector<FieldColumn> cols = {{"spanwise position", "spanwise_position_mm"}};
    GaugeRepository repo(c);
    while (rows.next()) {
        validateRow(rows, cols, [&] {
            lab::StrainGauge g;
            g.specimenCode = rows.required("specimen");
            g.channel =
                lab::gaugeChannelFromString(rows.required("channel"), rows.where("channel"));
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
            repo.insert(g);
        });
    }
    return rows.count();
}

const std::vector<FieldColumn>& staticColumns() {
    static const std::vector<FieldColumn> cols = {{"weights", "weights_g"},
                                                  {"pointer leading", "pointer_leading_mm"},
                                                  {"pointer trailing", "pointer_trailing_mm"},
                                                  {"deflection", "deflection_mm"},
                                                  {"twist", "twist_deg"}};
    return cols;
}

// One static-points row: the test's fields and the point, in SI.
std::pair<lab::StaticTest, lab::StaticTestPoint> staticRow(const Rows& rows, int nextSequence) {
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
    lab::StaticTestPoint p;
    p.sequence = rows.intValue("point", nextSequence);
    p.load = rows.opt("load_N");
    p.weights = mapOpt(rows.opt("weights_g"), u::gToKg);
    p.pointerLeading = mapOpt(rows.opt("pointer_leading_mm"), u::mmToM);
    p.pointerTrailing = mapOpt(rows.opt("pointer_trailing_mm"), u::mmToM);
    p.bendingOutput = rows.num("bending_output");
    p.torsionOutput = rows.num("torsion_output");
    p.deflection = mapOpt(rows.opt("deflection_mm"), u::mmToM);
    p.twist = mapOpt(rows.opt("twist_deg"), u::degToRad);
    return {t, p};
}

bool sameTestFields(const lab::StaticTest& a, const lab::StaticTest& b) {
    return a.date == b.date && a.operatorName == b.operatorName && a.outputUnit == b.outputUnit &&
           a.loadChordPosition == b.loadChordPosition && a.simulated == b.simulated &&
           a.loadKind == b.loadKind;
}

// Rows with the same specimen and test form one static test. Each row is validated as it is
// read (as a one-point test, so that a refusal names its line and cell); the tests, whose points
// are a few numbers each, are stored at the end.
int importStaticPoints(Connection& c, Rows& rows, int& simulated) {
    rows.allow(csvHeader(CsvEntity::StaticPoints));
    std::vector<lab::StaticTest> tests;  // in order of first appearance
    std::map<std::pair<std::string, std::string>, size_t> index;
    while (rows.next()) {
        validateRow(rows, staticColumns(), [&] {
            const auto key = std::make_pair(rows.text("specimen"), rows.text("test"));
            const auto it = index.find(key);
            const int next = it == index.end() ? 0 : int(tests[it->second].points.size());
            auto [t, p] = staticRow(rows, next);
            lab::StaticTest one = t;
            one.points = {p};
            one.validate();
            if (it == index.end()) {
                index.emplace(key, tests.size());
                tests.push_back(std::move(one));
            } else if (!sameTestFields(tests[it->second], t)) {
                throw InputError(
                    rows.where("date/operator/output_unit/load_chord_fraction/simulated/load_kind"),
                    t.label, "must be the same on every row of a test");
            } else {
                tests[it->second].points.push_back(p);
            }
        });
    }
    StaticTestRepository repo(c);
    for (const auto& t : tests) {
        t.validate();
        if (t.simulated) simulated += static_cast<int>(t.points.size());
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
    return rows.count();
}

// One run of a runs CSV row (lab units converted to SI here); `specimenCode` is the row's.
lab::WindTunnelRun runFromRow(const Rows& rows, const std::string& specimenCode) {
    lab::WindTunnelRun w;
    w.specimenCode = specimenCode;
    w.sequence = rows.intValue("sequence", -1);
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
    w.bendingCalibrationId = rows.id("bending_calibration_id");
    w.torsionCalibrationId = rows.id("torsion_calibration_id");
    w.notes = rows.text("notes");
    return w;
}

const std::vector<FieldColumn>& runColumns() {
    static const std::vector<FieldColumn> cols = {
        {"air temperature", "air_temperature_C", "must be above absolute zero (-273.15 °C)"},
        {"air pressure", "air_pressure_kPa"},
        {"root angle", "root_angle_deg"},
        {"tip deflection mean", "tip_deflection_mean_mm"},
        {"tip deflection amplitude", "tip_deflection_amplitude_mm"},
        {"tip twist mean", "tip_twist_mean_deg"},
        {"tip twist amplitude", "tip_twist_amplitude_deg"}};
    return cols;
}

// A series of a runs CSV: its id, its specimen and the sequence numbers of its runs (stored and
// read so far).
struct Series {
    std::int64_t id = 0;
    std::string specimenCode;
    std::set<int> sequences;
};

// The series a runs row names: stored (it must match) or created from its first row. Every row
// of a series names the series' specimen.
std::int64_t seriesOfRow(const Rows& rows, Connection& c, std::map<std::string, Series>& seen) {
    SeriesRepository sr(c);
    lab::TestSeries s;
    s.name = rows.required("series");
    s.specimenCode = rows.text("specimen");
    if (const auto it = seen.find(s.name); it != seen.end()) {
        if (it->second.specimenCode != s.specimenCode)
            throw InputError(rows.where("specimen"), s.specimenCode,
                             "must be the specimen of series '" + s.name + "' on its first row (" +
                                 it->second.specimenCode + ")");
        return it->second.id;
    }
    s.kind = lab::seriesKindFromString(rows.required("series_kind"), rows.where("series_kind"));
    s.tunnel = rows.text("tunnel");
    s.date = rows.text("series_date");
    s.operatorName = rows.text("operator");
    s.modelOptionsJson = rows.text("model_options_json", "{}");
    if (s.modelOptionsJson.empty()) s.modelOptionsJson = "{}";
    s.simulated = rows.flag("series_simulated");
    s.validate();
    Series mine{0, s.specimenCode, {}};
    if (auto old = sr.find(s.name)) {
        if (old->specimenCode != s.specimenCode || old->kind != s.kind)
            throw InputError("series '" + s.name + "' specimen/kind",
                             s.specimenCode + "/" + lab::toString(s.kind),
                             "must match the stored series (" + old->specimenCode + "/" +
                                 lab::toString(old->kind) + ")");
        mine.id = old->id;
        for (const auto& w : RunRepository(c).forSeries(old->id)) mine.sequences.insert(w.sequence);
    } else {
        mine.id = sr.insert(s);
    }
    seen.emplace(s.name, mine);
    return mine.id;
}

// Runs are validated and stored row by row; the sequence rules (unique, time stamps monotone)
// are checked per series at the end over its stored and new runs together.
int importRuns(Connection& c, Rows& rows, int& simulated) {
    rows.allow(csvHeader(CsvEntity::Runs));
    RunRepository rr(c);
    std::map<std::string, Series> series;  // by name
    while (rows.next()) {
        validateRow(rows, runColumns(), [&] {
            const std::int64_t sid = seriesOfRow(rows, c, series);
            Series& mine = series.at(rows.text("series"));
            lab::WindTunnelRun w = runFromRow(rows, mine.specimenCode);
            w.seriesId = sid;
            w.validate();
            if (!mine.sequences.insert(w.sequence).second)
                throw InputError(rows.where("sequence"), rows.text("sequence"),
                                 "must be unique in the series (series '" + rows.text("series") +
                                     "' already has a run " + std::to_string(w.sequence) + ")");
            rr.insert(w, false);
            if (w.simulated) ++simulated;
        });
    }
    for (const auto& [name, s] : series) lab::validateRunSequence(rr.forSeries(s.id));
    return rows.count();
}

// Measured mode-shape points (docs/database.md): each row names a stored vibration test by id
// (and optionally its specimen, checked), a mode by its 1-based number or its label, and a
// point in mm with its amplitude. The points of every mode named replace its stored ones.
int importModeShapes(Connection& c, Rows& rows) {
    rows.allow(csvHeader(CsvEntity::ModeShapes));
    VibrationRepository repo(c);
    std::map<std::int64_t, lab::VibrationTest> tests;
    std::set<std::pair<std::int64_t, size_t>> replaced;
    while (rows.next()) {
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
            const int n = rows.intValue("mode", 0);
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
    return rows.count();
}

// The fitted K22^C of each specimen (docs/database.md, "k22c-fits"): one row per static test
// the fit used, by the test's label as the static points CSV names it (import those first);
// the fit's fields are the same on every row of a specimen. Stored with the specimen as
// `calibrate` stores a fit (SpecimenRepository::storeCubicTorsion, the record's validate()).
int importCubicTorsionFits(Connection& c, Rows& rows) {
    rows.allow(csvHeader(CsvEntity::CubicTorsionFits));
    struct Fit {
        calibration::CubicTorsionRecord record;
        int line = 0;
    };
    std::vector<std::pair<std::string, Fit>> fits;  // in file order
    StaticTestRepository tests(c);
    while (rows.next()) {
        validateRow(rows, {}, [&] {
            const std::string code = rows.required("specimen");
            calibration::CubicTorsionRecord r;
            r.value = rows.num("k22c");
            r.standardError = rows.num("k22c_std_error");
            r.modes = static_cast<int>(rows.integer("modes", 0, 0, 1000));
            r.points = static_cast<int>(rows.integer("points", 0, 0, 100000000));
            const std::string label = rows.required("static_test");
            const auto id = tests.findId(code, label);
            if (!id)
                throw InputError(rows.where("static_test"), label,
                                 "is not a static test of specimen " + code +
                                     " in this database (import the static points first)");
            auto it = std::find_if(fits.begin(), fits.end(),
                                   [&](const auto& f) { return f.first == code; });
            if (it == fits.end()) {
                r.staticTests = {*id};
                fits.push_back({code, Fit{r, rows.line()}});
                return;
            }
            const auto& first = it->second.record;
            if (r.value != first.value || r.standardError != first.standardError ||
                r.modes != first.modes || r.points != first.points)
                throw InputError(rows.where("k22c"), rows.text("k22c"),
                                 "the fit's fields must be the same on every row of specimen " +
                                     code + " (as on line " + std::to_string(it->second.line) +
                                     ")");
            it->second.record.staticTests.push_back(*id);
        });
    }
    SpecimenRepository specimens(c);
    for (const auto& [code, fit] : fits) specimens.storeCubicTorsion(code, fit.record);
    return rows.count();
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

// A frame file is one record (the NASA frame format, core/aero/AirfoilFrame.h, small): read whole,
// its byte-order mark dropped, refused like every import when it holds no data row.
int importFrame(Connection& c, std::istream& in, const std::string& source) {
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    int dataLines = 0;
    std::istringstream lines(text);
    for (std::string l; std::getline(lines, l) && dataLines < 2;) {
        const std::string t = csv::trim(l);
        if (!t.empty() && t[0] != '#') ++dataLines;
    }
    if (dataLines < 2) csv::throwNoDataRows(source.empty() ? "frame" : source, dataLines == 1);
    const std::string name = frameNameOf(source.empty() ? "frame" : source);
    AirfoilRepository(c).insertFrame(aero::parseAirfoilFrame(text, name));
    return 1;
}

// A record-list entity, in one transaction: all records or none.
ImportResult importRows(Connection& c, CsvEntity e, csv::Reader& in, const std::string& source) {
    Transaction tx(c);
    ImportResult r;
    r.entity = e;
    Rows rows(in, label(toString(e), source));
    switch (e) {
    case CsvEntity::Materials: r.records = importMaterials(c, rows); break;
    case CsvEntity::Specimens: r.records = importSpecimens(c, rows); break;
    case CsvEntity::Gauges: r.records = importGauges(c, rows); break;
    case CsvEntity::StaticPoints: r.records = importStaticPoints(c, rows, r.simulated); break;
    case CsvEntity::Runs: r.records = importRuns(c, rows, r.simulated); break;
    case CsvEntity::ModeShapes: r.records = importModeShapes(c, rows); break;
    case CsvEntity::CubicTorsionFits: r.records = importCubicTorsionFits(c, rows); break;
    case CsvEntity::Frame: break;  // importFrame
    }
    tx.commit();
    return r;
}

}  // namespace

ImportResult importCsvStream(Connection& c, CsvEntity e, std::istream& in,
                             const std::string& source) {
    if (e != CsvEntity::Frame) {
        csv::Reader reader(in);
        return importRows(c, e, reader, source);
    }
    Transaction tx(c);
    ImportResult r;
    r.entity = e;
    r.records = importFrame(c, in, source);
    tx.commit();
    return r;
}

ImportResult importCsv(Connection& c, CsvEntity e, const std::string& text,
                       const std::string& source) {
    if (e == CsvEntity::Frame) {
        std::istringstream in(text);
        return importCsvStream(c, e, in, source);
    }
    csv::Reader reader{std::string_view(text)};
    return importRows(c, e, reader, source);
}

ImportResult importCsvFile(Connection& c, CsvEntity e, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("CSV file", path, "cannot be opened");
    return importCsvStream(c, e, in, path);
}

}  // namespace flutter::db
