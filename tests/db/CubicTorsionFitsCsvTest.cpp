// The fitted K22^C travels through export and import (k22c-fits CSV, docs/database.md): value,
// standard error, modes, points and the static tests it was fitted to (by label), byte for
// byte; a row whose test is not stored, or whose fields differ from the specimen's first row,
// is refused naming the cell, and nothing is written.
#include "Fixtures.h"
#include "TestDb.h"
#include "db/Database.h"
#include "db/LabCsv.h"
#include "db/RepoSupport.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"

#include <functional>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::db;
using dbtest::errorOf;
using dbtest::TempFile;

namespace {

// A database with W-0290's two static tests and a fit to both (ids 1 and 2).
struct FittedDb {
    TempFile f;
    Database db;
    Connection& c;
    explicit FittedDb(const char* name) : f(name), db(f.path), c(db.connection()) {
        dbtest::fillBundled(c);
        StaticTestRepository st(c);
        auto t = dbtest::staticTest("W-0290");
        const auto a = st.insert(t);
        t.label = "moment, 15 g steps";  // a label with a comma: quoted in the CSV
        const auto b = st.insert(t);
        calibration::CubicTorsionRecord r;
        r.value = 151194.54759974181;
        r.standardError = 5527.9906714173048;
        r.staticTests = {a, b};
        r.modes = 5;
        r.points = 8;
        SpecimenRepository(c).storeCubicTorsion("W-0290", r);
    }
};
}  // namespace

TEST(CubicTorsionFitsCsv, RoundTripsTheFitWithItsStaticTests) {
    FittedDb a("fits_a");
    const std::string fits = exportCsv(a.c, CsvEntity::CubicTorsionFits);
    EXPECT_EQ(fits, "specimen,k22c,k22c_std_error,modes,points,static_test\n"
                    "W-0290,151194.54759974181,5527.9906714173048,5,8,bending 1\n"
                    "W-0290,151194.54759974181,5527.9906714173048,5,8,\"moment, 15 g steps\"\n")
        << fits;
    // Into a second database: the specimens, the static points, then the fits.
    TempFile fb("fits_b");
    Database b(fb.path);
    importCsv(b.connection(), CsvEntity::Materials, exportCsv(a.c, CsvEntity::Materials));
    importCsv(b.connection(), CsvEntity::Specimens, exportCsv(a.c, CsvEntity::Specimens));
    importCsv(b.connection(), CsvEntity::StaticPoints, exportCsv(a.c, CsvEntity::StaticPoints));
    EXPECT_EQ(importCsv(b.connection(), CsvEntity::CubicTorsionFits, fits).records, 2);
    const auto ra = SpecimenRepository(a.c).cubicTorsionRecord("W-0290");
    const auto rb = SpecimenRepository(b.connection()).cubicTorsionRecord("W-0290");
    ASSERT_TRUE(ra && rb);
    EXPECT_EQ(rb->value, ra->value);
    EXPECT_EQ(rb->standardError, ra->standardError);
    EXPECT_EQ(rb->modes, ra->modes);
    EXPECT_EQ(rb->points, ra->points);
    EXPECT_EQ(rb->staticTests, ra->staticTests);
    for (auto e : {CsvEntity::Specimens, CsvEntity::CubicTorsionFits})
        EXPECT_EQ(exportCsv(b.connection(), e), exportCsv(a.c, e)) << toString(e);
}

TEST(CubicTorsionFitsCsv, RefusalsNameTheCellAndWriteNothing) {
    FittedDb a("fits_c");
    TempFile fb("fits_d");
    Database b(fb.path);
    auto& c = b.connection();
    importCsv(c, CsvEntity::Materials, exportCsv(a.c, CsvEntity::Materials));
    importCsv(c, CsvEntity::Specimens, exportCsv(a.c, CsvEntity::Specimens));
    const std::string before = exportCsv(c, CsvEntity::Specimens);
    const std::string fits = exportCsv(a.c, CsvEntity::CubicTorsionFits);
    // Static tests not imported yet.
    EXPECT_EQ(errorOf([&] { importCsv(c, CsvEntity::CubicTorsionFits, fits); }),
              "k22c-fits CSV line 2 static_test = bending 1: is not a static test of specimen "
              "W-0290 in this database (import the static points first)");
    importCsv(c, CsvEntity::StaticPoints, exportCsv(a.c, CsvEntity::StaticPoints));
    // The second row's value differs from the first's.
    std::string changed = fits;
    changed.replace(changed.rfind("151194.54759974181"), 18, "151194.5");
    EXPECT_EQ(errorOf([&] { importCsv(c, CsvEntity::CubicTorsionFits, changed); }),
              "k22c-fits CSV line 3 k22c = 151194.5: the fit's fields must be the same on every "
              "row of specimen W-0290 (as on line 2)");
    // A negative standard error breaks the record's rule.
    std::string negative = fits;
    for (size_t p = 0; (p = negative.find(",5527.9906714173048,", p)) != std::string::npos;)
        negative.replace(p, 20, ",-1,"), p += 4;
    EXPECT_NE(errorOf([&] { importCsv(c, CsvEntity::CubicTorsionFits, negative); }), "");
    EXPECT_EQ(exportCsv(c, CsvEntity::Specimens), before);
    EXPECT_FALSE(SpecimenRepository(c).cubicTorsionRecord("W-0290"));
}
