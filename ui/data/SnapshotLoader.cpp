#include "ui/data/SnapshotLoader.h"

#include "core/common/Units.h"
#include "core/io/NumberText.h"
#include "db/AirfoilRepository.h"
#include "db/CalibrationRepository.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

#include <cstdio>

namespace flutter::ui {
namespace {

std::string num(double v, int decimals = 3) { return numtext::fixed(v, decimals); }
// A value converted to its lab unit (core/common/Units.h), or "—" when not recorded.
std::string opt(const std::optional<double>& v, double (*toLabUnit)(double), int decimals,
                const std::string& unit) {
    return v ? num(toLabUnit(*v), decimals) + " " + unit : "—";
}

std::vector<std::string> materialNames(db::Database& d) {
    const auto lib = db::MaterialRepository(d.connection()).library();
    std::vector<std::string> names;
    for (const auto& p : lib.plies) names.push_back(p.name);
    for (const auto& f : lib.isotropic) names.push_back(f.name);
    return names;
}

}  // namespace

std::string materialName(db::Database& d, std::int64_t id) {
    const auto names = materialNames(d);
    return id >= 1 && id <= static_cast<std::int64_t>(names.size()) ? names[id - 1] : std::string();
}

std::string frameName(db::Database& d, std::int64_t id) {
    const auto names = db::AirfoilRepository(d.connection()).frameNames();
    return id >= 1 && id <= static_cast<std::int64_t>(names.size()) ? names[id - 1] : std::string();
}

namespace {

// Materials in the repository's order (plies, then isotropic), numbered from 1.
void addMaterials(ProjectSnapshot& s, const laminate::MaterialLibrary& lib) {
    std::int64_t mid = 0;
    for (const auto& p : lib.plies) {
        SnapshotItem m{
            ++mid, p.name, p.status == laminate::MaterialStatus::Assumed ? "assumed" : "", {}};
        m.properties = {{"Kind", "ply"},
                        {"E_L", num(p.E_L / 1e9, 2) + " GPa"},
                        {"E_T", num(p.E_T / 1e9, 2) + " GPa"},
                        {"nu_LT", num(p.nu_LT, 3)},
                        {"G_LT", num(p.G_LT / 1e9, 2) + " GPa"},
                        {"Density", num(p.density, 0) + " kg/m³"},
                        {"Ply thickness", num(units::mToMm(p.plyThickness), 4) + " mm"},
                        {"Status", laminate::toString(p.status)},
                        {"Source", p.source}};
        s.materials.push_back(m);
    }
    for (const auto& f : lib.isotropic) {
        SnapshotItem m{
            ++mid, f.name, f.status == laminate::MaterialStatus::Assumed ? "assumed" : "", {}};
        m.properties = {{"Kind", "isotropic"},
                        {"E", num(f.E / 1e6, 2) + " MPa"},
                        {"nu", num(f.nu, 3)},
                        {"G", num(f.G / 1e6, 2) + " MPa"},
                        {"Density", num(f.density, 1) + " kg/m³"},
                        {"Status", laminate::toString(f.status)},
                        {"Source", f.source}};
        s.materials.push_back(m);
    }
}

// The specimen's own line: "assumed" when its ply or fairing material is.
void describeSpecimen(SpecimenItem& item, const structure::Specimen& sp,
                      const laminate::MaterialLibrary& lib) {
    item.label = sp.code + " " + sp.layup;
    const auto* ply = lib.findPly(sp.plyMaterial);
    const auto* foam = sp.hasFairing() ? lib.findIsotropic(sp.fairingMaterial) : nullptr;
    if ((ply && ply->status == laminate::MaterialStatus::Assumed) ||
        (foam && foam->status == laminate::MaterialStatus::Assumed))
        item.provenance = "assumed";
    item.properties = {
        {"Code", sp.code},
        {"Layup", sp.layup},
        {"Kind", structure::toString(sp.kind)},
        {"Free length", num(units::mToMm(sp.freeLength), 1) + " mm"},
        {"Chord", num(units::mToMm(sp.chord), 1) + " mm"},
        {"Ply material", sp.plyMaterial},
        {"Fairing", sp.fairing},
        {"Measured mass", opt(sp.measuredMass, units::kgToG, 2, "g")},
        {"K22^C", sp.cubicTorsionStiffness ? num(*sp.cubicTorsionStiffness, 1) + " N/m³" : "none"},
        {"Notes", sp.notes}};
}

// Static tests, calibration versions and vibration tests of the specimen.
void addTests(SpecimenItem& item, db::Connection& c, const std::string& code) {
    for (const auto& t : db::StaticTestRepository(c).forSpecimen(code)) {
        item.staticTests.push_back({t.id,
                                    t.label,
                                    t.simulated ? "simulated" : "",
                                    {{"Date", t.date},
                                     {"Operator", t.operatorName},
                                     {"Points", std::to_string(t.points.size())},
                                     {"Output unit", lab::toString(t.outputUnit)},
                                     {"Simulated", t.simulated ? "yes" : "no"}}});
    }
    for (const auto& cal : db::CalibrationRepository(c).forSpecimen(code))
        item.calibrations.push_back({cal.id,
                                     lab::toString(cal.channel) + " v" + std::to_string(cal.id) +
                                         (cal.supersededBy ? " (superseded)" : ""),
                                     cal.simulated ? "simulated" : "",
                                     {{"Slope", num(cal.slope, 6)},
                                      {"Intercept", num(cal.intercept, 6)},
                                      {"R²", num(cal.rSquared, 4)},
                                      {"n", std::to_string(cal.n)},
                                      {"Simulated", cal.simulated ? "yes" : "no"}}});
    for (const auto& v : db::VibrationRepository(c).forSpecimen(code)) {
        SnapshotItem vi{v.id,
                        lab::toString(v.method) + " " + v.date,
                        v.simulated ? "simulated" : "",
                        {{"Operator", v.operatorName}, {"Simulated", v.simulated ? "yes" : "no"}}};
        for (const auto& m : v.modes)
            vi.properties.push_back({"Mode " + m.label, num(m.frequency, 2) + " Hz"});
        item.vibrationTests.push_back(vi);
    }
}

SnapshotItem runItem(const lab::WindTunnelRun& r) {
    return {r.id,
            "Run " + std::to_string(r.sequence) + ": " + num(r.velocity, 1) + " m/s, " +
                num(units::radToDeg(r.rootAngle), 1) + "° (" + lab::toString(r.status) + ")",
            r.simulated ? "simulated" : "",
            {{"Status", lab::toString(r.status)},
             {"Velocity", num(r.velocity, 2) + " m/s"},
             {"Root angle", num(units::radToDeg(r.rootAngle), 2) + " deg"},
             {"Tip deflection mean", opt(r.tipDeflectionMean, units::mToMm, 2, "mm")},
             {"Tip twist mean", opt(r.tipTwistMean, units::radToDeg, 2, "deg")},
             {"Flutter observed", r.flutterObserved ? "yes" : "no"},
             {"Abort reason", r.status == lab::RunStatus::Aborted
                                  ? (r.abortReason.empty() ? "(none given)" : r.abortReason)
                                  : "—"},
             {"Data", r.simulated ? "simulated" : "measured"},
             {"Notes", r.notes}}};
}

// Test series with their runs; a series is flagged simulated when it or one of its runs is.
void addSeries(SpecimenItem& item, db::Connection& c, const std::string& code) {
    db::RunRepository runs(c);
    for (const auto& ts : db::SeriesRepository(c).forSpecimen(code)) {
        TestSeriesItem si;
        si.id = ts.id;
        si.label = ts.name;
        si.properties = {{"Kind", lab::toString(ts.kind)},
                         {"Tunnel", ts.tunnel},
                         {"Date", ts.date},
                         {"Model options", ts.modelOptionsJson},
                         {"Simulated", ts.simulated ? "yes" : "no"}};
        bool simulated = ts.simulated;
        for (const auto& r : runs.forSeries(ts.id)) {
            simulated |= r.simulated;
            si.runs.push_back(runItem(r));
        }
        if (simulated) si.provenance = "simulated";
        item.testSeries.push_back(si);
    }
}

void addGauges(SpecimenItem& item, db::Connection& c, const std::string& code) {
    for (const auto& g : db::GaugeRepository(c).forSpecimen(code)) {
        item.gauges.push_back({g.id,
                               lab::toString(g.channel) + " " + g.serial,
                               "",
                               {{"Model", g.model},
                                {"Gauge factor", num(g.gaugeFactor, 3)},
                                {"Bridge", lab::toString(g.bridge)},
                                {"Excitation", num(g.excitation, 2) + " V"},
                                {"Position", num(units::mToMm(g.spanwisePosition), 1) + " mm"}}});
    }
}

}  // namespace

ProjectSnapshot loadSnapshot(db::Database& d) {
    auto& c = d.connection();
    ProjectSnapshot s;
    s.databasePath = d.path();
    const auto lib = db::MaterialRepository(c).library();
    addMaterials(s, lib);
    db::SpecimenRepository specimens(c);
    for (const auto& sp : specimens.all()) {
        SpecimenItem item;
        item.id = specimens.idOf(sp.code);
        describeSpecimen(item, sp, lib);
        addTests(item, c, sp.code);
        addSeries(item, c, sp.code);
        addGauges(item, c, sp.code);
        s.specimens.push_back(std::move(item));
    }
    std::int64_t fid = 0;
    db::AirfoilRepository airfoils(c);
    for (const auto& name : airfoils.frameNames()) s.airfoilFrames.push_back({++fid, name, "", {}});
    return s;
}

}  // namespace flutter::ui
