#include "db/SpecimenRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"

namespace flutter::db {

using structure::Specimen;

namespace {
const char* const kSelect =
    "SELECT s.code, s.layup, s.kind, s.free_length_m, s.chord_m, s.plies, pm.name, s.fairing, "
    "fm.name,"
    " s.fairing_start, s.thickness_ratio, s.measured_thickness_m, s.measured_mass_kg, s.k22c,"
    " s.k22c_provenance, s.notes FROM specimens s JOIN materials pm ON pm.id = s.ply_material_id"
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
    return s;
}
}  // namespace

namespace {
// Resolves the material names and binds the 18 columns (code ... written_at) of INSERT /
// UPDATE from parameter 1.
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
        " measured_mass_kg, k22c, k22c_provenance, notes, sw_version, written_at)"
        " VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    s.validate();
    bindSpecimen(c_, st, s);
    run(st, s);
    return c_.lastInsertId();
}

void SpecimenRepository::update(const Specimen& s) {
    specimenIdOf(c_, s.code, "specimen code");
    checkUpdate(c_, "specimen " + s.code, find(s.code), s, [](const Specimen& x) { x.validate(); });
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

}  // namespace flutter::db
