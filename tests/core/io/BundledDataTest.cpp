#include "core/common/Error.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace flutter;

TEST(BundledData, MaterialsCarryStatusAndSource) {
    const auto& lib = laminate::MaterialLibrary::bundled();
    const auto& ply = lib.ply("AS4/3501-6 (flexural)");
    EXPECT_DOUBLE_EQ(ply.E_L, 98.0e9);
    EXPECT_DOUBLE_EQ(ply.plyThickness, 0.134e-3);
    EXPECT_EQ(ply.status, laminate::MaterialStatus::Nominal);
    EXPECT_NE(ply.source.find("Hollowell"), std::string::npos);
    const auto& foam = lib.foam("Styrofoam HD-300");
    EXPECT_EQ(foam.status, laminate::MaterialStatus::Assumed);
    EXPECT_THROW(lib.ply("unobtainium"), InputError);
}

TEST(BundledData, TenSpecimensAsInTheThesis) {
    const auto& s = structure::bundledSpecimens();
    ASSERT_EQ(s.size(), 10u);
    const auto& w = structure::bundledSpecimen("W-0290");
    EXPECT_EQ(w.kind, structure::SpecimenKind::Wing);
    EXPECT_DOUBLE_EQ(w.freeLength, 0.305);
    EXPECT_DOUBLE_EQ(w.chord, 0.076);
    EXPECT_NEAR(w.thicknessRatio, 0.12, 1e-15);
    EXPECT_NEAR(w.fairingStart, 1.0 / 6.0, 1e-3);
    EXPECT_FALSE(structure::bundledSpecimen("P+1520").hasFairing());
    EXPECT_THROW(structure::bundledSpecimen("X-0000"), InputError);
}

TEST(BundledData, EmbeddedCopyMatchesResourcesFolder) {
    std::ifstream f(std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/specimens.csv");
    std::stringstream ss;
    ss << f.rdbuf();
    EXPECT_EQ(structure::specimensFromCsv(ss.str()).size(), structure::bundledSpecimens().size());
}
