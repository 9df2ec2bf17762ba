#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flutter::laminate {

// How much a material's numbers can be trusted; shown wherever its predictions are shown.
enum class MaterialStatus { Nominal, Measured, Assumed };
std::string toString(MaterialStatus s);  // "nominal", "measured", "assumed"
MaterialStatus materialStatusFromString(
    const std::string& s);  // accepts "literature nominal", "assumed placeholder", ...

// An orthotropic unidirectional ply (SI: Pa, kg/m^3, m).
struct PlyMaterial {
    std::string name;
    double E_L = 0, E_T = 0, nu_LT = 0, G_LT = 0;
    double density = 0;
    double plyThickness = 0;
    MaterialStatus status = MaterialStatus::Nominal;
    std::string source;

    // The stored version this copy was read as (a database's row version; 0: not read from
    // one). An update of a version that is no longer the stored one is refused.
    std::int64_t rowVersion = 0;

    void validate() const;  // throws InputError naming the field
};

// An isotropic material (the styrofoam fairing).
struct IsotropicMaterial {
    std::string name;
    double E = 0, nu = 0, G = 0;  // G = E / (2(1+nu)) unless given
    double density = 0;
    MaterialStatus status = MaterialStatus::Nominal;
    std::string source;

    // The stored version this copy was read as (a database's row version; 0: not read from
    // one). An update of a version that is no longer the stored one is refused.
    std::int64_t rowVersion = 0;

    void validate() const;
};

struct MaterialLibrary {
    std::vector<PlyMaterial> plies;
    std::vector<IsotropicMaterial> isotropic;

    const PlyMaterial& ply(const std::string& name) const;         // throws InputError if unknown
    const IsotropicMaterial& foam(const std::string& name) const;  // throws InputError if unknown
    const PlyMaterial* findPly(const std::string& name) const;
    const IsotropicMaterial* findIsotropic(const std::string& name) const;

    // Parses the resources/materials.csv format (columns name,kind,E_L_Pa,E_T_Pa,nu_LT,G_LT_Pa,
    // density_kg_m3,ply_thickness_m,status,source; kind ply|isotropic).
    static MaterialLibrary fromCsv(const std::string& text);
    // The library compiled in from resources/materials.csv.
    static const MaterialLibrary& bundled();
};

}  // namespace flutter::laminate
