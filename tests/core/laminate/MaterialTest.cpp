// Ply and isotropic materials: their rules against the elasticity they stand for, and the
// resources/materials.csv format.
#include "core/laminate/Material.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/laminate/LaminateStiffness.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::laminate;

namespace {
const char* kHeader = "name,kind,E_L_Pa,E_T_Pa,nu_LT,G_LT_Pa,density_kg_m3,ply_thickness_m,"
                      "status,source\n";

PlyMaterial ply(double EL, double ET, double nu) {
    PlyMaterial p;
    p.name = "test ply";
    p.E_L = EL, p.E_T = ET, p.nu_LT = nu, p.G_LT = 5e9, p.density = 1500, p.plyThickness = 1e-4;
    return p;
}
// The in-plane compliance of an orthotropic ply, S = [[1/E_L, −ν_LT/E_L, 0],
// [−ν_LT/E_L, 1/E_T, 0], [0, 0, 1/G_LT]]: a ply exists (has positive strain energy) exactly when
// S is positive definite.
bool compliancePositiveDefinite(const PlyMaterial& p) {
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    S(0, 0) = 1 / p.E_L;
    S(1, 1) = 1 / p.E_T;
    S(0, 1) = S(1, 0) = -p.nu_LT / p.E_L;
    S(2, 2) = 1 / p.G_LT;
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvalues().minCoeff() > 0;
}
bool accepted(const PlyMaterial& p) {
    try {
        p.validate();
        return true;
    } catch (const InputError&) {
        return false;
    }
}
}  // namespace

// The ply rule ν_LT² E_T/E_L < 1 is the positive definiteness of the compliance: on either side
// of the limit ν_LT = √(E_L/E_T) (3.52 for the bundled AS4/3501-6) the rule and the
// eigenvalues of S agree, for a stiff fibre ply and for a ply stiffer across than along. (The
// rule also asks ν_LT > −1, which for E_L > E_T is stricter than positive definiteness; the
// negative ratios probed here stay above −1.)
TEST(Material, PlyRuleIsPositiveDefiniteCompliance) {
    for (auto [EL, ET] : {std::pair{98.0e9, 7.9e9}, std::pair{7.9e9, 98.0e9}}) {
        const double limit = std::sqrt(EL / ET);
        for (double f : {-0.2, 0.0, 0.3, 0.999, 1.001, 1.5}) {
            const PlyMaterial p = ply(EL, ET, f * limit);
            EXPECT_EQ(accepted(p), compliancePositiveDefinite(p)) << EL << " " << f;
        }
    }
    PlyMaterial p = ply(98.0e9, 7.9e9, 3.6);
    try {
        p.validate();
        ADD_FAILURE() << "accepted a ply with negative strain energy";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "material 'test ply' nu_LT");
        EXPECT_EQ(e.value(), "3.6");
        EXPECT_NE(e.rule().find("positive-definite"), std::string::npos);
    }
    p = ply(98.0e9, 7.9e9, 0.28);
    p.G_LT = 0;
    EXPECT_THROW(p.validate(), InputError);
    p = ply(98.0e9, 7.9e9, 0.28);
    p.name = "";
    EXPECT_THROW(p.validate(), InputError);
}

// An isotropic material read without a shear modulus gets G = E/(2(1 + ν)), the one value that
// makes its reduced stiffness invariant under rotation, Q(θ) = Q(0) for every θ (with any
// other G a rotated layer would be stiffer one way than another).
TEST(Material, IsotropicShearModulusDefaultMakesTheLayerIsotropic) {
    const auto lib = MaterialLibrary::fromCsv(
        std::string(kHeader) + "foam,isotropic,20.0e6,,0.30,,40,,assumed placeholder,test\n"
                               "stiff foam,isotropic,20.0e6,,0.30,9e6,40,,measured,test\n");
    const IsotropicMaterial& foam = lib.foam("foam");
    EXPECT_NEAR(foam.G, 20.0e6 / 2.6, 1e-9);
    EXPECT_EQ(foam.status, MaterialStatus::Assumed);
    const ReducedStiffness q = reducedStiffness(foam);
    const Eigen::Matrix3d Q0 = rotatedStiffness(q, 0);
    for (double deg : {15.0, 30.0, 45.0, 72.0}) {
        const Eigen::Matrix3d Q = rotatedStiffness(q, units::degToRad(deg));
        EXPECT_LT((Q - Q0).cwiseAbs().maxCoeff(), 1e-12 * Q0(0, 0)) << deg;
    }
    const Eigen::Matrix3d stiff =
        rotatedStiffness(reducedStiffness(lib.foam("stiff foam")), units::degToRad(45));
    EXPECT_GT(std::abs(stiff(0, 0) - reducedStiffness(lib.foam("stiff foam")).Q11),
              1e-3 * stiff(0, 0));  // a G that is not E/(2(1 + ν)): not isotropic
    EXPECT_EQ(lib.foam("stiff foam").G, 9e6);
}

TEST(Material, StatusWordsAndLookups) {
    for (auto s : {MaterialStatus::Nominal, MaterialStatus::Measured, MaterialStatus::Assumed})
        EXPECT_EQ(materialStatusFromString(toString(s)), s);
    EXPECT_EQ(materialStatusFromString("Literature NOMINAL"), MaterialStatus::Nominal);
    EXPECT_EQ(materialStatusFromString("assumed placeholder"), MaterialStatus::Assumed);
    try {
        materialStatusFromString("guessed");
        ADD_FAILURE() << "accepted an unknown status";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "status");
        EXPECT_EQ(e.value(), "guessed");
    }
    const auto& lib = MaterialLibrary::bundled();
    EXPECT_NE(lib.findPly("AS4/3501-6 (flexural)"), nullptr);
    EXPECT_EQ(lib.findPly("Styrofoam HD-300"), nullptr);  // a foam is not a ply
    EXPECT_EQ(lib.findIsotropic("unobtainium"), nullptr);
    try {
        lib.foam("unobtainium");
        ADD_FAILURE() << "found an unknown foam";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "fairing material");
        EXPECT_EQ(e.value(), "unobtainium");
    }
}

TEST(Material, CsvRowsAreValidatedAndBadRowsNameTheirLine) {
    const auto refusedAt = [](const std::string& rows, const std::string& field) {
        try {
            MaterialLibrary::fromCsv(std::string(kHeader) + rows);
            ADD_FAILURE() << "accepted " << rows;
        } catch (const InputError& e) {
            EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
        }
    };
    refusedAt(
        "p,ply,98e9,7.9e9,0.28,5.6e9,1520,0.134e-3,nominal,x\nq,metal,70e9,,0.3,,2700,,nominal,x\n",
        "materials CSV line 3 kind");
    refusedAt("p,ply,98e9,seven,0.28,5.6e9,1520,0.134e-3,nominal,x\n", "line 2 E_T_Pa");
    refusedAt("p,ply,98e9,7.9e9,0.28,5.6e9,1520,-0.134e-3,nominal,x\n",
              "material 'p' ply thickness");
    refusedAt("f,isotropic,20e6,,0.5,,40,,nominal,x\n", "material 'f' nu");
    refusedAt("p,ply,98e9,7.9e9,0.28\n", "line 2 fields");
    try {
        MaterialLibrary::fromCsv("name,kind\nx,ply\n");
        ADD_FAILURE() << "accepted a header without the columns";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "materials CSV header");
        EXPECT_EQ(e.value(), "E_L_Pa");
    }
}
