#include "core/laminate/LaminateStiffness.h"

#include "core/common/Units.h"

#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::laminate;

namespace {
PlyMaterial as4() { return MaterialLibrary::bundled().ply("AS4/3501-6 (flexural)"); }
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST(LaminateStiffness, ReducedStiffnessFromEngineeringConstants) {
    // Independent route: invert the compliance matrix S = [[1/EL, -νLT/EL], [-νLT/EL, 1/ET]].
    const PlyMaterial p = as4();
    Eigen::Matrix2d S;
    S << 1 / p.E_L, -p.nu_LT / p.E_L, -p.nu_LT / p.E_L, 1 / p.E_T;
    const Eigen::Matrix2d Q = S.inverse();
    const ReducedStiffness q = reducedStiffness(p);
    EXPECT_LT(rel(q.Q11, Q(0, 0)), 1e-12);
    EXPECT_LT(rel(q.Q22, Q(1, 1)), 1e-12);
    EXPECT_LT(rel(q.Q12, Q(0, 1)), 1e-12);
    EXPECT_EQ(q.Q66, p.G_LT);
}

TEST(LaminateStiffness, RotationMatchesTensorTransformation) {
    // (2-3) via invariants against the explicit transformation Q̄ = T⁻¹ Q R T R⁻¹ (Reuter form)
    // with the rotation from the span axis toward +y (the leading edge).
    const ReducedStiffness q = reducedStiffness(as4());
    Eigen::Matrix3d Q0;
    Q0 << q.Q11, q.Q12, 0, q.Q12, q.Q22, 0, 0, 0, q.Q66;
    for (double deg : {-75.0, -30.0, 15.0, 45.0, 90.0}) {
        const double t = units::degToRad(deg), c = std::cos(t), s = std::sin(t);
        Eigen::Matrix3d T;  // stress transformation global -> ply axes
        T << c * c, s * s, 2 * s * c, s * s, c * c, -2 * s * c, -s * c, s * c, c * c - s * s;
        const Eigen::Matrix3d R = Eigen::Vector3d(1, 1, 2).asDiagonal();
        const Eigen::Matrix3d Qbar = T.inverse() * Q0 * R * T * R.inverse();
        const Eigen::Matrix3d Q = rotatedStiffness(q, t);
        EXPECT_LT((Q - Qbar).cwiseAbs().maxCoeff(), 1e-6 * q.Q11) << deg;
    }
    // +15°: the fibre leans toward the leading edge, so Q16 > 0.
    EXPECT_GT(rotatedStiffness(q, units::degToRad(15))(0, 2), 0);
}

TEST(LaminateStiffness, InvariantIdentities) {
    const ReducedStiffness q = reducedStiffness(as4());
    const Invariants v = invariants(q);
    // (2-2) inverted: Q11 = I1 + I2 + R1 + R2, Q22 = I1 + I2 - R1 + R2, Q12 = I1 - I2 - R2, Q66 =
    // I2 - R2.
    EXPECT_LT(rel(v.I1 + v.I2 + v.R1 + v.R2, q.Q11), 1e-14);
    EXPECT_LT(rel(v.I1 + v.I2 - v.R1 + v.R2, q.Q22), 1e-14);
    EXPECT_LT(rel(v.I1 - v.I2 - v.R2, q.Q12), 1e-14);
    EXPECT_LT(rel(v.I2 - v.R2, q.Q66), 1e-14);
    // Q11 + Q22 + 2Q12 = 4 I1 and Q66 - Q12 = 2 I2 - I1 ... are rotation invariant.
    for (double deg : {10.0, 37.0, 66.0}) {
        const Eigen::Matrix3d Q = rotatedStiffness(q, units::degToRad(deg));
        EXPECT_LT(rel(Q(0, 0) + Q(1, 1) + 2 * Q(0, 1), 4 * v.I1), 1e-14);
        EXPECT_LT(rel(Q(2, 2) - Q(0, 1), 2 * v.I2 - v.I1), 1e-12);
    }
}

TEST(LaminateStiffness, UnidirectionalClosedForm) {
    const PlyMaterial p = as4();
    const LaminateStiffness L = laminateStiffness(parseLayup("[0_6]T"), p);
    const double h = 6 * p.plyThickness;
    EXPECT_NEAR(L.thickness, h, 1e-18);
    EXPECT_LT(rel(L.D(0, 0), reducedStiffness(p).Q11 * h * h * h / 12), 1e-12);
    EXPECT_LT(rel(L.A(0, 0), reducedStiffness(p).Q11 * h), 1e-12);
    EXPECT_FALSE(L.unsymmetric);
    EXPECT_LT(rel(L.massPerArea, p.density * h), 1e-14);
}

TEST(LaminateStiffness, SymmetricStacksHaveNoB) {
    for (const char* s : {"[0_2/90]s", "[+15_2/0]s", "[±45]s", "[0/90]2s", "[-30_2/0]s"}) {
        const LaminateStiffness L = laminateStiffness(parseLayup(s), as4());
        EXPECT_FALSE(L.unsymmetric) << s;
        EXPECT_LT(L.B.cwiseAbs().maxCoeff(), 1e-12 * L.A.cwiseAbs().maxCoeff() * L.thickness) << s;
    }
    const LaminateStiffness U = laminateStiffness(parseLayup("[0/90]T"), as4());
    EXPECT_TRUE(U.unsymmetric);
    EXPECT_FALSE(U.warning.empty());
    // [0/90]T: B11 = (Q11(0) - Q11(90)) (z1² - z0²)/2 with z = -t, 0: B11 = -(Q11 - Q22) t²/2.
    const ReducedStiffness q = reducedStiffness(as4());
    const double t = as4().plyThickness;
    EXPECT_LT(rel(U.B(0, 0), -(q.Q11 - q.Q22) * t * t / 2), 1e-12);
}

TEST(LaminateStiffness, AngleSignChecks) {
    const PlyMaterial p = as4();
    const LaminateStiffness plus = laminateStiffness(parseLayup("[+15_2/0]s"), p);
    const LaminateStiffness minus = laminateStiffness(parseLayup("[-15_2/0]s"), p);
    EXPECT_GT(plus.D(0, 2), 0);  // model.md §2: [+15_2/0]s gives D16 > 0
    EXPECT_LT(rel(minus.D(0, 2), -plus.D(0, 2)), 1e-14);
    EXPECT_LT(rel(minus.D(0, 0), plus.D(0, 0)), 1e-14);
    // [θ/-θ]T: A16 = 0 (balanced) but B16 ≠ 0 and D16 = 0.
    const LaminateStiffness tm = laminateStiffness(parseLayup("[30/-30]T"), p);
    EXPECT_LT(std::abs(tm.A(0, 2)), 1e-9 * tm.A(0, 0));
    EXPECT_LT(std::abs(tm.D(0, 2)), 1e-12 * tm.D(0, 0));
    EXPECT_TRUE(tm.unsymmetric);
    // [±θ]s: balanced, A16 = 0, D16 > 0 (outer ply +θ dominates).
    const LaminateStiffness pm = laminateStiffness(parseLayup("[±30]s"), p);
    EXPECT_LT(std::abs(pm.A(0, 2)), 1e-9 * pm.A(0, 0));
    EXPECT_GT(pm.D(0, 2), 0);
    // D16 of [±θ]s by hand, plies bottom→top +θ [-2t,-t], -θ [-t,0], -θ [0,t], +θ [t,2t]:
    // Q16 (7t³ + 7t³)/3 - Q16 (t³ + t³)/3 = 4 Q16 t³.
    const double t = p.plyThickness;
    const double q16 = rotatedStiffness(reducedStiffness(p), units::degToRad(30))(0, 2);
    const double expectedTotal = 4 * q16 * t * t * t;
    EXPECT_LT(rel(pm.D(0, 2), expectedTotal), 1e-12);
}

TEST(LaminateStiffness, BadInput) {
    PlyMaterial p = as4();
    Layup empty;
    EXPECT_THROW(laminateStiffness(empty, p), flutter::InputError);
    Layup bad;
    bad.angles = {0, 120};
    try {
        laminateStiffness(bad, p);
        FAIL();
    } catch (const flutter::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("120"), std::string::npos);
    }
    p.plyThickness = -1;
    try {
        laminateStiffness(parseLayup("[0]T"), p);
        FAIL();
    } catch (const flutter::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("thickness"), std::string::npos) << e.what();
    }
    EXPECT_THROW(MaterialLibrary::bundled().ply("unobtainium"), flutter::InputError);
}
