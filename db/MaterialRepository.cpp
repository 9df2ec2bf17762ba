#include "db/MaterialRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"
#include "db/RowVersion.h"

namespace flutter::db {

using laminate::IsotropicMaterial;
using laminate::PlyMaterial;

namespace {
const char* const kInsert =
    "INSERT INTO materials(name, kind, e_l_pa, e_t_pa, nu_lt, g_lt_pa, "
    "e_pa, nu, g_pa, density_kg_m3,"
    " ply_thickness_m, status, source, sw_version, written_at, written_by) VALUES "
    "(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)";
const char* const kSelect = "SELECT name, kind, e_l_pa, e_t_pa, nu_lt, g_lt_pa, e_pa, nu, g_pa, "
                            "density_kg_m3, ply_thickness_m,"
                            " status, source, row_version FROM materials";

PlyMaterial plyFrom(const Statement& s) {
    PlyMaterial m;
    m.name = s.getText(0);
    m.E_L = s.getDouble(2);
    m.E_T = s.getDouble(3);
    m.nu_LT = s.getDouble(4);
    m.G_LT = s.getDouble(5);
    m.density = s.getDouble(9);
    m.plyThickness = s.getDouble(10);
    m.status = laminate::materialStatusFromString(s.getText(11));
    m.source = s.getText(12);
    m.rowVersion = s.getInt(13);
    return m;
}
IsotropicMaterial isoFrom(const Statement& s) {
    IsotropicMaterial m;
    m.name = s.getText(0);
    m.E = s.getDouble(6);
    m.nu = s.getDouble(7);
    m.G = s.getDouble(8);
    m.density = s.getDouble(9);
    m.status = laminate::materialStatusFromString(s.getText(11));
    m.source = s.getText(12);
    m.rowVersion = s.getInt(13);
    return m;
}
}  // namespace

namespace {
// The first 15 columns of kInsert / kUpdate in order (a ply binds NULL for the isotropic constants
// and vice versa).
void bindPly(Statement& st, const PlyMaterial& m) {
    st.bindAll(m.name, "ply", m.E_L, m.E_T, m.nu_LT, m.G_LT, nullptr, nullptr, nullptr, m.density,
               m.plyThickness, laminate::toString(m.status), m.source, softwareVersion(),
               writeTime());
}
void bindIso(Statement& st, const IsotropicMaterial& m) {
    st.bindAll(m.name, "isotropic", nullptr, nullptr, nullptr, nullptr, m.E, m.nu, m.G, m.density,
               nullptr, laminate::toString(m.status), m.source, softwareVersion(), writeTime());
}
const char* const kUpdate = "UPDATE materials SET name = ?, kind = ?, e_l_pa = ?, e_t_pa = ?, "
                            "nu_lt = ?, g_lt_pa = ?, e_pa = ?, nu = ?,"
                            " g_pa = ?, density_kg_m3 = ?, ply_thickness_m = ?, status = ?, source "
                            "= ?, sw_version = ?, written_at = ?"
                            " WHERE name = ?";

void run(Statement& st, const std::string& name) {
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "material name", name);
    }
}

// The stored kind of `name` ("ply", "isotropic"); InputError when absent.
std::string kindOf(Connection& c, const std::string& name) {
    Statement st(c, "SELECT kind FROM materials WHERE name = ?");
    st.bind(1, name);
    if (!st.step()) throw InputError("material name", name, "is not a material in the database");
    return st.getText(0);
}
}  // namespace

std::int64_t MaterialRepository::insert(const PlyMaterial& m) {
    m.validate();
    Statement st(c_, kInsert);
    bindPly(st, m);
    st.bind(16, c_.author());
    run(st, m.name);
    return c_.lastInsertId();
}

std::int64_t MaterialRepository::insert(const IsotropicMaterial& m) {
    m.validate();
    Statement st(c_, kInsert);
    bindIso(st, m);
    st.bind(16, c_.author());
    run(st, m.name);
    return c_.lastInsertId();
}

std::int64_t MaterialRepository::update(const PlyMaterial& m) {
    if (kindOf(c_, m.name) != "ply")
        throw InputError("material name", m.name,
                         "is an isotropic material; update it as isotropic");
    checkUpdate(c_, "material " + m.name, findPly(m.name), m,
                [](const PlyMaterial& x) { x.validate(); });
    Transaction t(c_);
    const std::int64_t version =
        claimNextVersion(c_, "materials", "name", m.name, m.rowVersion, "material " + m.name);
    Statement st(c_, kUpdate);
    bindPly(st, m);
    st.bind(16, m.name);
    run(st, m.name);
    t.commit();
    return version;
}

std::int64_t MaterialRepository::update(const IsotropicMaterial& m) {
    if (kindOf(c_, m.name) != "isotropic")
        throw InputError("material name", m.name, "is a ply material; update it as a ply");
    checkUpdate(c_, "material " + m.name, findIsotropic(m.name), m,
                [](const IsotropicMaterial& x) { x.validate(); });
    Transaction t(c_);
    const std::int64_t version =
        claimNextVersion(c_, "materials", "name", m.name, m.rowVersion, "material " + m.name);
    Statement st(c_, kUpdate);
    bindIso(st, m);
    st.bind(16, m.name);
    run(st, m.name);
    t.commit();
    return version;
}

void MaterialRepository::remove(const std::string& name) {
    kindOf(c_, name);
    const std::int64_t id = materialIdOf(c_, name, "material name");
    const std::string deps =
        dependentsOf(c_, id,
                     {{"specimens", "SELECT code FROM specimens WHERE ply_material_id = ?1 OR "
                                    "fairing_material_id = ?1 ORDER BY code"}});
    if (!deps.empty())
        throw InputError("material name", name, "cannot be removed: used by " + deps);
    deleteRow(c_, "materials", id);
}

std::optional<PlyMaterial> MaterialRepository::findPly(const std::string& name) {
    Statement st(c_, (std::string(kSelect) + " WHERE name = ? AND kind = 'ply'").c_str());
    st.bind(1, name);
    if (!st.step()) return std::nullopt;
    return plyFrom(st);
}

std::optional<IsotropicMaterial> MaterialRepository::findIsotropic(const std::string& name) {
    Statement st(c_, (std::string(kSelect) + " WHERE name = ? AND kind = 'isotropic'").c_str());
    st.bind(1, name);
    if (!st.step()) return std::nullopt;
    return isoFrom(st);
}

bool MaterialRepository::contains(const std::string& name) {
    Statement st(c_, "SELECT 1 FROM materials WHERE name = ?");
    st.bind(1, name);
    return st.step();
}

laminate::MaterialLibrary MaterialRepository::library() {
    laminate::MaterialLibrary lib;
    Statement st(c_, (std::string(kSelect) + " ORDER BY name").c_str());
    while (st.step()) {
        if (st.getText(1) == "ply")
            lib.plies.push_back(plyFrom(st));
        else
            lib.isotropic.push_back(isoFrom(st));
    }
    return lib;
}

}  // namespace flutter::db
