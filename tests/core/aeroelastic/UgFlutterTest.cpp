// U-g flutter and divergence against independent determinant computations and limit cases.
#include "core/aeroelastic/UgFlutter.h"
#include "core/aeroelastic/StripAerodynamics.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;
using cd = std::complex<double>;

namespace {
AeroelasticModel model(const char* code, int modes = 2, double rho = 1.226) {
    AeroelasticConfig c;
    c.modes = modes;
    c.airDensity = rho;
    return AeroelasticModel(structure::bundledSpecimen(code), c);
}

// The two roots of det(B − Z K) = 0 for 2×2 matrices (the seed's (2-37) in matrix form):
// det K Z² − (B11 K22 + B22 K11 − B12 K21 − B21 K12) Z + det B = 0.
std::pair<cd, cd> twoModeRoots(const Eigen::Matrix2cd& B, const Eigen::Matrix2d& K) {
    const cd a = K.determinant();
    const cd b = -(B(0, 0) * K(1, 1) + B(1, 1) * K(0, 0) - B(0, 1) * K(1, 0) - B(1, 0) * K(0, 1));
    const cd c = B.determinant();
    const cd s = std::sqrt(b * b - 4.0 * a * c);
    return {(-b + s) / (2.0 * a), (-b - s) / (2.0 * a)};
}
}  // namespace

// At the reported flutter point the 2-mode determinant (independent quadratic) has a root with
// g = 0 whose ω gives the reported frequency and U = ωb/k.
TEST(UgFlutter, TwoModeFlutterPointIsARootOfTheClosedFormDeterminant) {
    for (const char* code : {"P-0290", "P+1520", "W-1520"}) {
        const AeroelasticModel m = model(code);
        const UgResult r = analyzeUg(m);
        ASSERT_FALSE(r.flutter.empty()) << code;
        const FlutterPoint& f = r.flutter.front();
        const double b = m.semiChord();
        const Eigen::Matrix2cd B =
            m.structure().M.cast<cd>() + m.rho() * b * b / (2 * f.k * f.k) * linearOperator(m, f.k);
        const auto [z1, z2] = twoModeRoots(B, m.structure().K);
        const cd z = std::abs(z1.imag() / z1.real()) < std::abs(z2.imag() / z2.real()) ? z1 : z2;
        EXPECT_LT(std::abs(z.imag() / z.real()), 1e-8) << code;
        const double w = 1 / std::sqrt(z.real());
        EXPECT_NEAR(units::radPerSToHz(w), f.frequencyHz, 1e-7 * f.frequencyHz) << code;
        EXPECT_NEAR(w * b / f.k, f.velocity, 1e-7 * f.velocity) << code;
    }
}

// In vacuo (ρ → 0) every branch keeps the natural frequency of K q = ω² M q at every k.
TEST(UgFlutter, VacuumBranchesAreTheNaturalFrequencies) {
    const AeroelasticModel m = model("W-0290", 3, 1e-12);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.structure().K, m.structure().M);
    UgOptions o;
    o.kPoints = 20;
    const UgResult r = analyzeUg(m, o);
    ASSERT_EQ(r.branches.size(), 3u);
    for (int a = 0; a < 3; ++a) {
        const double fn = units::radPerSToHz(std::sqrt(es.eigenvalues()[a]));
        for (const auto& p : r.branches[a].points) {
            EXPECT_NEAR(p.frequencyHz, fn, 1e-6 * fn);
            EXPECT_NEAR(p.damping, 0.0, 1e-9);
        }
    }
    EXPECT_TRUE(r.flutter.empty());
}

// Divergence: the 2-mode closed form det(K − λ A(0)) = 0 (a real quadratic in λ = ½ρU²),
// and for 3 modes the determinant vanishing at U_D.
TEST(UgFlutter, DivergenceMatchesClosedFormDeterminant) {
    for (const char* code : {"P-0290", "W-1520"}) {
        const AeroelasticModel m = model(code);
        const Eigen::Matrix2d K = m.structure().K, A = linearOperator(m, 0.0).real();
        const double a = A.determinant(),
                     b = -(K(0, 0) * A(1, 1) + K(1, 1) * A(0, 0) - K(0, 1) * A(1, 0) -
                           K(1, 0) * A(0, 1)),
                     c = K.determinant();
        // A(0)'s bending column is zero (heave gives no angle at k = 0), so det A(0) = 0 and the
        // quadratic degenerates to b λ + c = 0 — the classical torsional divergence with the
        // bending coupling K12 condensed out: λ = det K / (K11 A22 − K21 A12).
        EXPECT_LT(std::abs(a), 1e-12 * A.squaredNorm());
        const double lam = -c / b;
        ASSERT_GT(lam, 0) << code;
        const auto ud = divergenceVelocity(m);
        ASSERT_TRUE(ud.has_value()) << code;
        EXPECT_NEAR(*ud, std::sqrt(2 * lam / m.rho()), 1e-9 * *ud) << code;
    }
    const AeroelasticModel m3 = model("P-9002", 3);
    const auto ud = divergenceVelocity(m3);
    ASSERT_TRUE(ud);
    const Eigen::MatrixXd A0 = linearOperator(m3, 0.0).real();
    const Eigen::MatrixXd D = m3.structure().K - 0.5 * m3.rho() * *ud * *ud * A0;
    EXPECT_LT(std::abs(D.determinant()), 1e-9 * m3.structure().K.determinant());
}

// [+15_2/0]s washes out (D16 > 0, model.md §2): no divergence.
TEST(UgFlutter, WashOutLayupHasNoDivergence) {
    EXPECT_FALSE(divergenceVelocity(model("P+1520")).has_value());
    EXPECT_FALSE(divergenceVelocity(model("W+1520", 3)).has_value());
}

// Branches followed by eigenvector continuity are smooth: no frequency jump between sweep
// points larger than the sweep's own resolution allows (a swap between the bending and torsion
// branches would jump by their frequency gap).
TEST(UgFlutter, BranchesAreContinuousAcrossTheSweep) {
    const AeroelasticModel m = model("P-9002", 3);
    const UgResult r = analyzeUg(m);
    for (const auto& br : r.branches)
        for (size_t i = 1; i < br.points.size(); ++i) {
            const auto &a = br.points[i - 1], &b = br.points[i];
            if (!std::isfinite(a.frequencyHz) || !std::isfinite(b.frequencyHz)) continue;
            EXPECT_LT(std::abs(b.frequencyHz - a.frequencyHz), 0.1 * a.frequencyHz)
                << br.startMode << " at k = " << b.k;
        }
}

// Structural damping g_s: flutter where g = g_s, at a higher speed than with g_s = 0.
TEST(UgFlutter, StructuralDampingRaisesTheFlutterSpeed) {
    const AeroelasticModel m = model("W-9002");
    const UgResult r0 = analyzeUg(m);
    UgOptions o;
    o.structuralDamping = 0.03;
    const UgResult r1 = analyzeUg(m, o);
    ASSERT_FALSE(r0.flutter.empty());
    ASSERT_FALSE(r1.flutter.empty());
    EXPECT_GT(r1.flutter.front().velocity, r0.flutter.front().velocity);
    const UgEigen e = ugEigen(m, r1.flutter.front().k);
    double best = 1e9;
    for (int j = 0; j < e.Z.size(); ++j)
        best = std::min(best, std::abs(e.Z[j].imag() / e.Z[j].real() - 0.03));
    EXPECT_LT(best, 1e-8);
}

TEST(UgFlutter, RejectsBadOptions) {
    const AeroelasticModel m = model("P-0290");
    UgOptions o;
    o.kMin = 2;
    o.kMax = 1;
    EXPECT_THROW(analyzeUg(m, o), InputError);
    o = {};
    o.kPoints = 1;
    EXPECT_THROW(analyzeUg(m, o), InputError);
    bool called = false;
    EXPECT_THROW(analyzeUg(m, {}, [&](double, const std::string&) { return called = true, false; }),
                 Cancelled);
}
