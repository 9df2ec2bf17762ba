#pragma once
#include "core/laminate/Material.h"
#include "db/Connection.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// Ply and isotropic materials (table `materials`). Names are unique; a stored material is
// never silently replaced: inserting an existing name is an InputError.
class MaterialRepository {
public:
    explicit MaterialRepository(Connection& c) : c_(c) {}
    std::int64_t insert(const laminate::PlyMaterial& m);        // validates first
    std::int64_t insert(const laminate::IsotropicMaterial& m);  // validates first
    // Replace the stored material of the same name (and kind); validate like insert;
    // InputError when the name is unknown or of the other kind.
    // ConflictError (db/RowVersion.h) when m.rowVersion is no longer the stored version.
    // Return the new version.
    std::int64_t update(const laminate::PlyMaterial& m);
    std::int64_t update(const laminate::IsotropicMaterial& m);
    // Removes a material; refuses (InputError naming them) while specimens use it.
    void remove(const std::string& name);
    std::optional<laminate::PlyMaterial> findPly(const std::string& name);
    std::optional<laminate::IsotropicMaterial> findIsotropic(const std::string& name);
    bool contains(const std::string& name);
    laminate::MaterialLibrary library();  // all of them, ordered by name

private:
    Connection& c_;
};

}  // namespace flutter::db
