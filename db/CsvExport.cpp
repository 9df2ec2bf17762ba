#include "core/aero/AirfoilFrame.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/io/Csv.h"
#include "core/io/NumberText.h"
#include "db/AirfoilRepository.h"
#include "db/ExportFolder.h"
#include "db/GaugeRepository.h"
#include "db/LabCsv.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenJson.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <unistd.h>

namespace flutter::db {

namespace u = flutter::units;

std::string toString(CsvEntity e) {
    switch (e) {
    case CsvEntity::Materials: return "materials";
    case CsvEntity::Specimens: return "specimens";
    case CsvEntity::Gauges: return "gauges";
    case CsvEntity::StaticPoints: return "static-points";
    case CsvEntity::Runs: return "runs";
    case CsvEntity::Frame: return "frame";
    case CsvEntity::ModeShapes: return "mode-shapes";
    case CsvEntity::CubicTorsionFits: return "k22c-fits";
    }
    return "materials";
}

const std::vector<CsvEntity>& allCsvEntities() {
    static const std::vector<CsvEntity> v = {CsvEntity::Materials,  CsvEntity::Specimens,
                                             CsvEntity::Gauges,     CsvEntity::StaticPoints,
                                             CsvEntity::Runs,       CsvEntity::Frame,
                                             CsvEntity::ModeShapes, CsvEntity::CubicTorsionFits};
    return v;
}

CsvEntity csvEntityFromString(const std::string& s) {
    std::string all;
    for (auto e : allCsvEntities()) {
        if (toString(e) == s) return e;
        all += (all.empty() ? "" : ", ") + toString(e);
    }
    throw InputError("entity", s, "must be one of " + all);
}

namespace {
using Header = std::vector<std::string>;
// Both kinds in one table: an isotropic material writes E as E_L and E_T, G as G_LT, nu as
// nu_LT, and no ply thickness.
Header materialsHeader() {
    return {"name",    "kind",          "E_L_Pa",          "E_T_Pa", "nu_LT",
            "G_LT_Pa", "density_kg_m3", "ply_thickness_m", "status", "source"};
}
// Lengths in mm, the measured mass in g.
Header specimensHeader() {
    return {"code",
            "layup",
            "kind",
            "free_length_mm",
            "chord_mm",
            "plies",
            "ply_material",
            "fairing",
            "fairing_material",
            "fairing_start_fraction",
            "thickness_ratio",
            "measured_thickness_mm",
            "measured_mass_g",
            "k22c",
            "k22c_provenance",
            "notes"};
}
Header gaugesHeader() {
    return {"specimen",     "channel",        "model",
            "serial",       "gauge_factor",   "bridge_type",
            "excitation_V", "amplifier_gain", "spanwise_position_mm",
            "location",     "calibration_due"};
}
// One row per point, the test's fields repeated; loads as N or as the mass hung
// in g.
Header staticPointsHeader() {
    return {"specimen",
            "test",
            "date",
            "operator",
            "load_chord_fraction",
            "output_unit",
            "point",
            "load_N",
            "weights_g",
            "pointer_leading_mm",
            "pointer_trailing_mm",
            "bending_output",
            "torsion_output",
            "deflection_mm",
            "twist_deg",
            "simulated",
            "load_kind"};
}
// One row per run, its series' fields repeated; angles in degrees, tip
// deflections in mm.
Header runsHeader() {
    return {"series",
            "specimen",
            "series_kind",
            "tunnel",
            "series_date",
            "operator",
            "model_options_json",
            "series_simulated",
            "sequence",
            "started_at",
            "ended_at",
            "status",
            "abort_reason",
            "velocity_m_s",
            "manometer_reading",
            "manometer_unit",
            "air_temperature_C",
            "air_pressure_kPa",
            "air_density_kg_m3",
            "root_angle_deg",
            "output_unit",
            "zero_bending_before",
            "zero_torsion_before",
            "zero_bending_after",
            "zero_torsion_after",
            "mean_bending",
            "mean_torsion",
            "osc_bending",
            "osc_torsion",
            "tip_deflection_mean_mm",
            "tip_deflection_amplitude_mm",
            "tip_twist_mean_deg",
            "tip_twist_amplitude_deg",
            "flutter_observed",
            "divergence_observed",
            "frequency_Hz",
            "simulated",
            "bending_calibration_id",
            "torsion_calibration_id",
            "notes"};
}
}  // namespace

std::vector<std::string> csvHeader(CsvEntity e) {
    switch (e) {
    case CsvEntity::Materials: return materialsHeader();
    case CsvEntity::Specimens: return specimensHeader();
    case CsvEntity::Gauges: return gaugesHeader();
    case CsvEntity::StaticPoints: return staticPointsHeader();
    case CsvEntity::Runs: return runsHeader();
    case CsvEntity::Frame: return {"quantity", "alpha_deg", "value"};
    case CsvEntity::ModeShapes: return {"specimen", "test", "mode", "x_mm", "y_mm", "amplitude"};
    // One row per static test a fit used, the fit's fields repeated (docs/database.md).
    case CsvEntity::CubicTorsionFits:
        return {"specimen", "k22c", "k22c_std_error", "modes", "points", "static_test"};
    }
    return {};
}

// docs/database.md, "Numbers": as printf("%.17g") / ("%.15g") in the C locale, in any locale.
std::string formatExact(double v) { return numtext::significant(v, 17); }
std::string formatLab(double v) { return numtext::significant(v, 15); }

namespace {
std::string opt(const std::optional<double>& v) { return v ? formatExact(*v) : std::string(); }
template <class F> std::string optLab(const std::optional<double>& v, F f) {
    return v ? formatLab(f(*v)) : std::string();
}
std::string flag(bool b) { return b ? "1" : "0"; }
std::string idText(std::int64_t id) { return id ? std::to_string(id) : std::string(); }

struct Writer {
    std::string out;
    explicit Writer(CsvEntity e) { row(csvHeader(e)); }
    void row(const std::vector<std::string>& f) { out += csv::joinRow(f) + "\n"; }
};
}  // namespace

namespace {
void materialRows(Connection& c, Writer& w) {
    const auto lib = MaterialRepository(c).library();
    for (const auto& m : lib.plies)
        w.row({m.name, "ply", formatExact(m.E_L), formatExact(m.E_T), formatExact(m.nu_LT),
               formatExact(m.G_LT), formatExact(m.density), formatExact(m.plyThickness),
               laminate::toString(m.status), m.source});
    for (const auto& m : lib.isotropic)
        w.row({m.name, "isotropic", formatExact(m.E), formatExact(m.E), formatExact(m.nu),
               formatExact(m.G), formatExact(m.density), "", laminate::toString(m.status),
               m.source});
}

void specimenRows(Connection& c, Writer& w) {
    for (const auto& s : SpecimenRepository(c).all())
        w.row({s.code, s.layup, structure::toString(s.kind), formatLab(u::mToMm(s.freeLength)),
               formatLab(u::mToMm(s.chord)), std::to_string(s.plies), s.plyMaterial, s.fairing,
               s.fairingMaterial, formatExact(s.fairingStart), formatExact(s.thicknessRatio),
               optLab(s.measuredThickness, u::mToMm), optLab(s.measuredMass, u::kgToG),
               opt(s.cubicTorsionStiffness), s.cubicTorsionProvenance, s.notes});
}

void gaugeRows(Connection& c, Writer& w) {
    for (const auto& g : GaugeRepository(c).all())
        w.row({g.specimenCode, lab::toString(g.channel), g.model, g.serial,
               formatExact(g.gaugeFactor), lab::toString(g.bridge), formatExact(g.excitation),
               formatExact(g.amplifierGain), formatLab(u::mToMm(g.spanwisePosition)), g.location,
               g.calibrationDue});
}

void staticPointRows(Connection& c, Writer& w) {
    for (const auto& t : StaticTestRepository(c).all())
        for (const auto& p : t.points)
            w.row({t.specimenCode, t.label, t.date, t.operatorName,
                   formatExact(t.loadChordPosition), lab::toString(t.outputUnit),
                   std::to_string(p.sequence), opt(p.load), optLab(p.weights, u::kgToG),
                   optLab(p.pointerLeading, u::mToMm), optLab(p.pointerTrailing, u::mToMm),
                   formatExact(p.bendingOutput), formatExact(p.torsionOutput),
                   optLab(p.deflection, u::mToMm), optLab(p.twist, u::radToDeg), flag(t.simulated),
                   lab::toString(t.loadKind)});
}

// The fitted K22^C of every specimen that has one; its static tests by label (the static
// points CSV names tests so), in the order of the record.
void cubicTorsionRows(Connection& c, Writer& w) {
    SpecimenRepository specimens(c);
    StaticTestRepository tests(c);
    for (const auto& s : specimens.all()) {
        const auto fit = specimens.cubicTorsionRecord(s.code);
        if (!fit) continue;
        for (std::int64_t id : fit->staticTests) {
            const auto t = tests.find(id);
            w.row({s.code, formatExact(fit->value), formatExact(fit->standardError),
                   std::to_string(fit->modes), std::to_string(fit->points),
                   t ? t->label : std::to_string(id)});
        }
    }
}

std::vector<std::string> runRow(const lab::TestSeries& s, const lab::WindTunnelRun& r) {
    return {s.name,
            s.specimenCode,
            lab::toString(s.kind),
            s.tunnel,
            s.date,
            s.operatorName,
            s.modelOptionsJson,
            flag(s.simulated),
            std::to_string(r.sequence),
            r.startedAt,
            r.endedAt,
            lab::toString(r.status),
            r.abortReason,
            formatExact(r.velocity),
            opt(r.manometerReading),
            r.manometerUnit,
            optLab(r.airTemperature, u::kelvinToCelsius),
            optLab(r.airPressure, u::paToKpa),
            opt(r.airDensity),
            formatLab(u::radToDeg(r.rootAngle)),
            lab::toString(r.outputUnit),
            opt(r.zeroBendingBefore),
            opt(r.zeroTorsionBefore),
            opt(r.zeroBendingAfter),
            opt(r.zeroTorsionAfter),
            opt(r.meanBending),
            opt(r.meanTorsion),
            opt(r.oscBending),
            opt(r.oscTorsion),
            optLab(r.tipDeflectionMean, u::mToMm),
            optLab(r.tipDeflectionAmplitude, u::mToMm),
            optLab(r.tipTwistMean, u::radToDeg),
            optLab(r.tipTwistAmplitude, u::radToDeg),
            flag(r.flutterObserved),
            flag(r.divergenceObserved),
            opt(r.frequency),
            flag(r.simulated),
            idText(r.bendingCalibrationId),
            idText(r.torsionCalibrationId),
            r.notes};
}

void runRows(Connection& c, Writer& w) {
    RunRepository rr(c);
    for (const auto& s : SeriesRepository(c).all())
        for (const auto& r : rr.forSeries(s.id)) w.row(runRow(s, r));
}

void modeShapeRows(Connection& c, Writer& w) {
    for (const auto& t : VibrationRepository(c).all())
        for (size_t k = 0; k < t.modes.size(); ++k)
            for (const auto& p : t.modes[k].shapePoints)
                w.row({t.specimenCode, std::to_string(t.id), std::to_string(k + 1),
                       formatLab(u::mToMm(p.x)), formatLab(u::mToMm(p.y)),
                       formatExact(p.amplitude)});
}
}  // namespace

std::string exportCsv(Connection& c, CsvEntity e) {
    Writer w(e);
    switch (e) {
    case CsvEntity::Materials: materialRows(c, w); break;
    case CsvEntity::Specimens: specimenRows(c, w); break;
    case CsvEntity::Gauges: gaugeRows(c, w); break;
    case CsvEntity::StaticPoints: staticPointRows(c, w); break;
    case CsvEntity::Runs: runRows(c, w); break;
    case CsvEntity::Frame:
        throw InputError("entity", "frame", "is exported one frame at a time (exportFrameCsv)");
    case CsvEntity::ModeShapes: modeShapeRows(c, w); break;
    case CsvEntity::CubicTorsionFits: cubicTorsionRows(c, w); break;
    }
    return w.out;
}

std::string exportFrameCsv(Connection& c, const std::string& name) {
    auto f = AirfoilRepository(c).frame(name);
    if (!f) throw InputError("airfoil frame", name, "is not in the database");
    return aero::formatAirfoilFrame(*f);
}

namespace {
constexpr char kHex[] = "0123456789ABCDEF";
bool plainByte(unsigned char ch) {
    return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
           ch == '-';
}
int hexValue(char ch) {
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
    return -1;  // lower-case hex is never written, so never read: one spelling per name
}
std::string fnv1a64Hex(const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char ch : s) h = (h ^ ch) * 0x100000001b3ull;
    std::string out(16, '0');
    for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = kHex[h & 0xF];
    return out;
}
}  // namespace

std::string exportName(const std::string& name) {
    std::string out;
    for (unsigned char ch : name) {
        if (plainByte(ch)) {
            out += static_cast<char>(ch);
        } else {
            out += '%';
            out += kHex[ch >> 4];
            out += kHex[ch & 0xF];
        }
    }
    if (out.size() <= kMaxExportNameBytes) return out;
    std::size_t cut = kMaxExportNameBytes - 17;  // room for '~' and the hash
    while (cut > 0 && (out[cut - 1] == '%' || (cut > 1 && out[cut - 2] == '%'))) --cut;
    return out.substr(0, cut) + "~" + fnv1a64Hex(name);
}

std::optional<std::string> decodeExportName(const std::string& stem) {
    std::string out;
    for (std::size_t i = 0; i < stem.size(); ++i) {
        const auto ch = static_cast<unsigned char>(stem[i]);
        if (plainByte(ch)) {
            out += stem[i];
            continue;
        }
        if (ch != '%' || i + 2 >= stem.size()) return {};
        const int hi = hexValue(stem[i + 1]), lo = hexValue(stem[i + 2]);
        if (hi < 0 || lo < 0) return {};
        const auto byte = static_cast<unsigned char>(hi * 16 + lo);
        if (plainByte(byte)) return {};  // never encoded: not an exportName()
        out += static_cast<char>(byte);
        i += 2;
    }
    return out;
}

namespace {
namespace fs = std::filesystem;

void writeWhole(const fs::path& path, const std::string& text) {
    std::FILE* f = std::fopen(path.c_str(), "wbx");  // x: never an existing file
    auto fail = [&](int e) {
        throw DbError("cannot write '" + path.string() + "': " + std::strerror(e));
    };
    if (!f) fail(errno);
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() &&
                    std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    const int e = errno;
    if (std::fclose(f) != 0 || !ok) fail(ok ? errno : e);
}

// The export folder being written: its files go into the temporary folder, each name once.
struct PartialFolder {
    fs::path target, tmp;
    std::set<std::string> names;
    std::vector<std::string> written;
    void add(const std::string& name, const std::string& text, const std::string& record) {
        if (!names.insert(name).second)
            throw DbError("export: two records give the file name '" + name + "' (the last is " +
                          record + "); nothing was exported");
        writeWhole(tmp / name, text);
        written.push_back((target / name).string());
    }
};

fs::path checkedTarget(const std::string& outDir) {
    if (outDir.empty()) throw InputError("export folder", "", "must name a folder");
    fs::path target = fs::path(outDir).lexically_normal();
    if (!target.has_filename()) target = target.parent_path();  // "dir/" names "dir"
    if (target.empty() || target.filename() == "." || target.filename() == "..")
        throw InputError("export folder", outDir, "must name a folder by its name");
    std::error_code ec;
    const auto st = fs::symlink_status(target, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st))
            throw InputError("export folder", outDir, "exists and is not a folder");
        if (!fs::is_empty(target, ec))
            throw InputError("export folder", outDir,
                             "exists and is not empty; an export is written whole into a new or "
                             "empty folder, never merged with other files");
    }
    return target;
}

void writeDocuments(Connection& c, PartialFolder& f, const std::optional<std::string>& only) {
    if (only) {
        f.add("specimen_" + exportName(*only) + ".json", exportSpecimenJson(c, *only),
              "specimen " + *only);
        return;
    }
    for (auto e : allCsvEntities())
        if (e != CsvEntity::Frame) f.add(toString(e) + ".csv", exportCsv(c, e), toString(e));
    for (const auto& name : AirfoilRepository(c).frameNames())
        f.add("frame_" + exportName(name) + ".csv", exportFrameCsv(c, name), "frame " + name);
    for (const auto& s : SpecimenRepository(c).all())
        f.add("specimen_" + exportName(s.code) + ".json", exportSpecimenJson(c, s.code),
              "specimen " + s.code);
}
}  // namespace

std::vector<std::string> exportFolder(Connection& c, const std::string& outDir,
                                      const std::optional<std::string>& specimen) {
    PartialFolder f;
    f.target = checkedTarget(outDir);
    const fs::path parent = f.target.has_parent_path() ? f.target.parent_path() : fs::path(".");
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw DbError("cannot create folder '" + parent.string() + "': " + ec.message());
    f.tmp =
        parent / ("." + f.target.filename().string() + ".partial-" + std::to_string(::getpid()));
    fs::remove_all(f.tmp, ec);
    if (!fs::create_directory(f.tmp, ec))
        throw DbError("cannot create folder '" + f.tmp.string() + "': " + ec.message());
    try {
        writeDocuments(c, f, specimen);
        // rename(2) onto an absent or empty folder: the export appears complete or not at all.
        if (std::rename(f.tmp.c_str(), f.target.c_str()) != 0)
            throw DbError("cannot move the export to '" + f.target.string() +
                          "': " + std::strerror(errno));
    } catch (...) {
        fs::remove_all(f.tmp, ec);
        throw;
    }
    return f.written;
}

}  // namespace flutter::db
