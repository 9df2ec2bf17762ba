#pragma once
#include "core/structure/Specimen.h"
#include "db/Connection.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// Specimens (table `specimens`); the ply and fairing materials must already be stored.
class SpecimenRepository {
public:
    explicit SpecimenRepository(Connection& c) : c_(c) {}
    // Validates, resolves the material names; InputError if the code exists or a material is
    // unknown.
    std::int64_t insert(const structure::Specimen& s);
    // Replaces the stored specimen of the same code; validates like insert; InputError when
    // the code or a material is unknown.
    void update(const structure::Specimen& s);
    // Removes a specimen; refuses (InputError naming them) while gauges, static tests,
    // calibrations, vibration tests or series refer to it.
    void remove(const std::string& code);
    std::optional<structure::Specimen> find(const std::string& code);
    std::vector<structure::Specimen> all();      // ordered by code
    std::int64_t idOf(const std::string& code);  // InputError when absent

private:
    Connection& c_;
};

}  // namespace flutter::db
