#include "db/SpecimenRepository.h"

#include "core/common/Error.h"
#include "core/io/Json.h"
#include "db/MaterialRepository.h"
#include "db/RepoSupport.h"
#include "db/RowVersion.h"

#include <cmath>

namespace flutter::db {

using structure::Specimen;

namespace {
const char* const kSelect =
    "SELECT s.code, s.layup, s.kind, s.free_length_m, s.chord_m, s.plies, pm.name, s.fairing, "
    "fm.name,"
    " s.fairing_start, s.thickness_ratio, s.measured_thickness_m, s.measured_mass_kg, s.k22c,"
    " s.k22c_provenance, s.notes, s.k22c_modes, s.row_version FROM specimens s"
    " JOIN materials pm ON pm.id = s.ply_material_id"
    " LEFT JOIN materials fm ON fm.id = s.fairing_material_id";

Specimen from(const Statement& st) {
    Specimen s;
    s.code = st.getText(0);
    s.layup = st.getText(1);
    s.kind = structure::specimenKindFromString(st.getText(2));
    s.freeLength = st.getDouble(3);
    s.chord = st.getDouble(4);
    s.plies = static_cast<int>(st.getInt(5));
    s.plyMaterial = st.getText(6);
    s.fairing = st.getText(7);
    if (!st.isNull(8)) s.fairingMaterial = st.getText(8);
    s.fairingStart = st.getDouble(9);
    s.thicknessRatio = st.getDouble(10);
    s.measuredThickness = st.getOptDouble(11);
    s.measuredMass = st.getOptDouble(12);
    s.cubicTorsionStiffness = st.getOptDouble(13);
    s.cubicTorsionProvenance = st.getText(14);
    s.notes = st.getText(15);
    if (!st.isNull(16)) s.cubicTorsionModes = static_cast<int>(st.getInt(16));
    s.rowVersion = st.getInt(17);
    return s;
}
}  // namespace

namespace {
// Resolves the material names and binds the 18 columns (code ... written_at) of INSERT /
// UPDATE from parameter 1 (INSERT binds written_by as the 19th).
void bindSpecimen(Connection& c, Statement& st, const Specimen& s) {
    const std::string p = "specimen " + s.code + " ";
    const std::int64_t ply = materialIdOf(c, s.plyMaterial, p + "ply material");
    std::int64_t foam = 0;
    if (s.hasFairing()) {
        foam = materialIdOf(c, s.fairingMaterial, p + "fairing material");
    } else {
        Statement f(c, "SELECT id FROM materials WHERE name = ?");
        f.bind(1, s.fairingMaterial);
        if (f.step()) foam = f.getInt(0);
    }
    st.bindAll(s.code, s.layup, structure::toString(s.kind), s.freeLength, s.chord, s.plies, ply,
               s.fairing, nullptr, s.fairingStart, s.thicknessRatio, s.measuredThickness,
               s.measuredMass, s.cubicTorsionStiffness, s.cubicTorsionProvenance, s.notes,
               softwareVersion(), writeTime());
    st.bindId(9, foam);
}

void run(Statement& st, const Specimen& s) {
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "specimen code", s.code);
    }
}
}  // namespace

std::int64_t SpecimenRepository::insert(const Specimen& s) {
    Statement st(
        c_,
        "INSERT INTO specimens(code, layup, kind, free_length_m, chord_m, plies, ply_material_id,"
        " fairing, fairing_material_id, fairing_start, thickness_ratio, measured_thickness_m,"
        " measured_mass_kg, k22c, k22c_provenance, notes, sw_version, written_at, written_by)"
        " VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    s.validate();
    bindSpecimen(c_, st, s);
    st.bind(19, c_.author());
    run(st, s);
    return c_.lastInsertId();
}

std::int64_t SpecimenRepository::update(const Specimen& s) {
    specimenIdOf(c_, s.code, "specimen code");
    const auto old = find(s.code);
    checkUpdate(c_, "specimen " + s.code, old, s, [](const Specimen& x) { x.validate(); });
    Transaction tx(c_);
    const std::int64_t version =
        claimNextVersion(c_, "specimens", "code", s.code, s.rowVersion, "specimen " + s.code);
    if (old && old->cubicTorsionStiffness != s.cubicTorsionStiffness) {
        // A K22^C other than the fitted one: the stored fit no longer describes it.
        Statement clear(c_, "UPDATE specimens SET k22c_std_error = NULL, k22c_static_tests = '',"
                            " k22c_modes = NULL WHERE code = ?");
        clear.bind(1, s.code);
        clear.run();
    }
    Statement st(
        c_,
        "UPDATE specimens SET code = ?, layup = ?, kind = ?, free_length_m = ?, chord_m = ?, plies "
        "= ?,"
        " ply_material_id = ?, fairing = ?, fairing_material_id = ?, fairing_start = ?, "
        "thickness_ratio = ?,"
        " measured_thickness_m = ?, measured_mass_kg = ?, k22c = ?, k22c_provenance = ?, notes = ?,"
        " sw_version = ?, written_at = ? WHERE code = ?");
    st.bind(19, s.code);
    bindSpecimen(c_, st, s);
    run(st, s);
    tx.commit();
    return version;
}

void SpecimenRepository::remove(const std::string& code) {
    const std::int64_t id = specimenIdOf(c_, code, "specimen code");
    const std::string deps = dependentsOf(
        c_, id,
        {{"strain gauges",
          "SELECT quote(serial) FROM strain_gauges WHERE specimen_id = ? ORDER BY serial"},
         {"static tests",
          "SELECT quote(label) FROM static_tests WHERE specimen_id = ? ORDER BY label"},
         {"calibration versions",
          "SELECT CAST(id AS TEXT) FROM calibrations WHERE specimen_id = ? ORDER BY id"},
         {"vibration tests",
          "SELECT CAST(id AS TEXT) FROM vibration_tests WHERE specimen_id = ? ORDER BY id"},
         {"series", "SELECT quote(name) FROM test_series WHERE specimen_id = ? ORDER BY name"}});
    if (!deps.empty())
        throw InputError("specimen code", code, "cannot be removed: used by " + deps);
    deleteRow(c_, "specimens", id);
}

std::optional<Specimen> SpecimenRepository::find(const std::string& code) {
    Statement st(c_, (std::string(kSelect) + " WHERE s.code = ?").c_str());
    st.bind(1, code);
    if (!st.step()) return std::nullopt;
    return from(st);
}

std::vector<Specimen> SpecimenRepository::all() {
    std::vector<Specimen> v;
    Statement st(c_, (std::string(kSelect) + " ORDER BY s.code").c_str());
    while (st.step()) v.push_back(from(st));
    return v;
}

std::int64_t SpecimenRepository::idOf(const std::string& code) { return specimenIdOf(c_, code); }

void SpecimenRepository::storeCubicTorsion(const std::string& code,
                                           const calibration::CubicTorsionRecord& r) {
    const std::int64_t id = specimenIdOf(c_, code, "specimen code");
    r.validate();
    Json ids{Json::Array{}};
    for (std::int64_t t : r.staticTests) {
        Statement st(c_, "SELECT specimen_id FROM static_tests WHERE id = ?");
        st.bind(1, t);
        if (!st.step() || st.getInt(0) != id)
            throw InputError("K22^C static test id", std::to_string(t),
                             "is not a static test of specimen " + code);
        ids.push(Json(static_cast<double>(t)));
    }
    Transaction tx(c_);
    claimNextVersion(c_, "specimens", "id", id, 0, "specimen " + code);  // a fit, not an edit
    Statement st(c_, "UPDATE specimens SET k22c = ?, k22c_provenance = ?, k22c_std_error = ?,"
                     " k22c_static_tests = ?, k22c_modes = ?, sw_version = ?, written_at = ?"
                     " WHERE id = ?");
    st.bindAll(r.value, r.provenance(), r.standardError, ids.dump(), r.modes, softwareVersion(),
               writeTime(), id);
    st.run();
    tx.commit();
}

std::optional<calibration::CubicTorsionRecord>
SpecimenRepository::cubicTorsionRecord(const std::string& code) {
    const std::int64_t id = specimenIdOf(c_, code, "specimen code");
    Statement st(c_, "SELECT k22c, k22c_std_error, k22c_static_tests, k22c_modes FROM specimens"
                     " WHERE id = ?");
    st.bind(1, id);
    st.step();
    if (st.isNull(0) || st.isNull(1) || st.getText(2).empty()) return std::nullopt;
    calibration::CubicTorsionRecord r;
    r.value = st.getDouble(0);
    r.standardError = st.getDouble(1);
    const std::string f = "specimen " + code + " k22c_static_tests";
    for (double t : Json::parse(st.getText(2), f).asNumbers(f))
        r.staticTests.push_back(static_cast<std::int64_t>(std::llround(t)));
    r.modes = st.isNull(3) ? 0 : static_cast<int>(st.getInt(3));
    // The number of points: those of the static tests now stored.
    for (std::int64_t t : r.staticTests) {
        Statement n(c_, "SELECT count(*) FROM static_points WHERE static_test_id = ?");
        n.bind(1, t);
        n.step();
        r.points += static_cast<int>(n.getInt(0));
    }
    return r;
}

CubicTorsionFit fitCubicTorsion(Connection& c, const std::string& code,
                                const std::vector<std::int64_t>& testIds,
                                const std::vector<calibration::StaticReading>& points, int modes,
                                bool store) {
    SpecimenRepository repo(c);
    const auto spec = repo.find(code);
    if (!spec) throw InputError("specimen code", code, "is not in the database");
    structure::StructuralOptions so;
    so.modes = modes;
    so.validate();
    auto model = structure::buildStructuralModel(*spec, MaterialRepository(c).library(), so);
    model.cubicTorsion = 0;  // the fit's model is linear (correlateStiffness ignores it anyway)
    CubicTorsionFit f{calibration::correlateStiffness(model, points), std::nullopt, ""};
    // K22^C is set by the twist of a couple (moment) test: a force test's coupled twist alone
    // leaves it undetermined (a huge standard error), and is not stored.
    bool couple = false;
    for (std::int64_t id : testIds) {
        Statement st(c, "SELECT load_kind FROM static_tests WHERE id = ?");
        st.bind(1, id);
        couple |= st.step() && st.getText(0) == "couple";
    }
    if (!store)
        f.note = "not stored (asked not to)";
    else if (!f.correlation.status.converged)
        f.note = "not stored: the fit did not converge (" + f.correlation.status.reason + ")";
    else if (!couple)
        f.note = "not stored: no couple (moment) test among the static tests";
    if (store && f.correlation.status.converged && couple) {
        f.stored = calibration::cubicTorsionRecord(f.correlation, testIds, modes);
        repo.storeCubicTorsion(code, *f.stored);
    }
    return f;
}

}  // namespace flutter::db
