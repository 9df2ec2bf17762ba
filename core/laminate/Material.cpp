#include "core/laminate/Material.h"

#include "core/common/Error.h"
#include "core/io/BundledResources.h"
#include "core/io/Csv.h"
#include "core/lab/FieldRules.h"

#include <algorithm>
#include <cctype>

namespace flutter::laminate {

std::string toString(MaterialStatus s) {
    switch (s) {
    case MaterialStatus::Nominal: return "nominal";
    case MaterialStatus::Measured: return "measured";
    case MaterialStatus::Assumed: return "assumed";
    }
    return "nominal";
}

MaterialStatus materialStatusFromString(const std::string& s) {
    std::string l = s;
    std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
    if (l.find("assumed") != std::string::npos) return MaterialStatus::Assumed;
    if (l.find("measured") != std::string::npos) return MaterialStatus::Measured;
    if (l.find("nominal") != std::string::npos) return MaterialStatus::Nominal;
    throw InputError("status", s, "must be one of nominal, measured, assumed");
}

void PlyMaterial::validate() const {
    const std::string p = "material '" + name + "' ";
    lab::requireName("material name", name);
    lab::requireNotes(p + "source", source);
    requirePositive(p + "E_L", E_L);
    requirePositive(p + "E_T", E_T);
    requirePositive(p + "G_LT", G_LT);
    requirePositive(p + "density", density);
    requirePositive(p + "ply thickness", plyThickness);
    requireFinite(p + "nu_LT", nu_LT);
    // Positive-definite compliance: 1 - nu_LT nu_TL > 0 with nu_TL = nu_LT E_T / E_L.
    if (!(nu_LT > -1.0 && nu_LT * nu_LT * E_T / E_L < 1.0))
        throw InputError(p + "nu_LT", InputError::str(nu_LT),
                         "must satisfy nu_LT^2 E_T/E_L < 1 (positive-definite ply)");
}

void IsotropicMaterial::validate() const {
    const std::string p = "material '" + name + "' ";
    lab::requireName("material name", name);
    lab::requireNotes(p + "source", source);
    requirePositive(p + "E", E);
    requirePositive(p + "G", G);
    requirePositive(p + "density", density);
    if (!(nu > -1.0 && nu < 0.5))
        throw InputError(p + "nu", InputError::str(nu), "must lie in (-1, 0.5)");
}

const PlyMaterial* MaterialLibrary::findPly(const std::string& name) const {
    for (const auto& m : plies)
        if (m.name == name) return &m;
    return nullptr;
}
const IsotropicMaterial* MaterialLibrary::findIsotropic(const std::string& name) const {
    for (const auto& m : isotropic)
        if (m.name == name) return &m;
    return nullptr;
}
const PlyMaterial& MaterialLibrary::ply(const std::string& name) const {
    if (auto* m = findPly(name)) return *m;
    throw InputError("ply material", name, "is not a known ply material");
}
const IsotropicMaterial& MaterialLibrary::foam(const std::string& name) const {
    if (auto* m = findIsotropic(name)) return *m;
    throw InputError("fairing material", name, "is not a known isotropic material");
}

MaterialLibrary MaterialLibrary::fromCsv(const std::string& text) {
    csv::Table t = csv::parse(text);
    auto col = [&](const char* n) {
        int c = t.column(n);
        if (c < 0) throw InputError("materials CSV header", n, "column is missing");
        return c;
    };
    const int cName = col("name"), cKind = col("kind"), cEL = col("E_L_Pa"), cET = col("E_T_Pa"),
              cNu = col("nu_LT"), cG = col("G_LT_Pa"), cRho = col("density_kg_m3"),
              cT = col("ply_thickness_m"), cStatus = col("status"), cSrc = col("source");
    MaterialLibrary lib;
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        const std::string where = "materials CSV line " + std::to_string(t.rowLines[r]) + " ";
        if (row.size() != t.header.size())
            throw InputError(where + "fields", std::to_string(row.size()),
                             "must equal the header's " + std::to_string(t.header.size()));
        auto num = [&](int c, const char* f) { return csv::toDouble(row[c], where + f); };
        if (row[cKind] == "ply") {
            PlyMaterial m;
            m.name = row[cName];
            m.E_L = num(cEL, "E_L_Pa");
            m.E_T = num(cET, "E_T_Pa");
            m.nu_LT = num(cNu, "nu_LT");
            m.G_LT = num(cG, "G_LT_Pa");
            m.density = num(cRho, "density_kg_m3");
            m.plyThickness = num(cT, "ply_thickness_m");
            m.status = materialStatusFromString(row[cStatus]);
            m.source = row[cSrc];
            m.validate();
            lib.plies.push_back(m);
        } else if (row[cKind] == "isotropic") {
            IsotropicMaterial m;
            m.name = row[cName];
            m.E = num(cEL, "E_L_Pa");
            m.nu = num(cNu, "nu_LT");
            m.G = row[cG].empty() ? m.E / (2 * (1 + m.nu)) : num(cG, "G_LT_Pa");
            m.density = num(cRho, "density_kg_m3");
            m.status = materialStatusFromString(row[cStatus]);
            m.source = row[cSrc];
            m.validate();
            lib.isotropic.push_back(m);
        } else {
            throw InputError(where + "kind", row[cKind], "must be 'ply' or 'isotropic'");
        }
    }
    return lib;
}

const MaterialLibrary& MaterialLibrary::bundled() {
    static const MaterialLibrary lib = fromCsv(bundled::materialsCsv());
    return lib;
}

}  // namespace flutter::laminate
