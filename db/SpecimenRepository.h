#pragma once
#include "core/calibration/CubicTorsionRecord.h"
#include "core/calibration/StaticReadings.h"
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
    // the code or a material is unknown; ConflictError (db/RowVersion.h) when s.rowVersion is
    // no longer the stored version. Returns the new version.
    std::int64_t update(const structure::Specimen& s);
    // Removes a specimen; refuses (InputError naming them) while gauges, static tests,
    // calibrations, vibration tests or series refer to it.
    void remove(const std::string& code);
    std::optional<structure::Specimen> find(const std::string& code);
    std::vector<structure::Specimen> all();      // ordered by code
    std::int64_t idOf(const std::string& code);  // InputError when absent

    // The fitted K22^C (2-13) stored with the specimen (docs/calibration.md §7, schema 4): sets
    // k22c (what the model uses), k22c_provenance (CubicTorsionRecord::provenance) and the fit's
    // standard error, static tests and modes, in one statement. Validates the record; InputError
    // when the code is unknown or a static test is not one of the specimen's.
    void storeCubicTorsion(const std::string& code, const calibration::CubicTorsionRecord& r);
    // The stored fit; nullopt when the specimen has no K22^C or one given by hand (no static
    // tests). update() with a different K22^C value clears the fit (it no longer describes it).
    std::optional<calibration::CubicTorsionRecord> cubicTorsionRecord(const std::string& code);

private:
    Connection& c_;
};

// Fits K22^C to the pooled points of the specimen's static tests `testIds` (`points`, in SI, as
// calibrateFromStaticTests returns them) on its `modes`-mode linear Ritz model
// (calibration::correlateStiffness) and, when the fit converged and `store` is set, stores it
// with the specimen — only when the tests include a couple (moment) test, whose twist sets
// K22^C. The correlation is returned either way; `stored` is the record kept, `note` says why
// none was.
struct CubicTorsionFit {
    calibration::StiffnessCorrelation correlation;
    std::optional<calibration::CubicTorsionRecord> stored;
    std::string note;
};
CubicTorsionFit fitCubicTorsion(Connection& c, const std::string& code,
                                const std::vector<std::int64_t>& testIds,
                                const std::vector<calibration::StaticReading>& points,
                                int modes = 5, bool store = true);

}  // namespace flutter::db
