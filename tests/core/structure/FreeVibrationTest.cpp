#include "core/structure/FreeVibration.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/structure/ModeShape.h"
#include "core/structure/TestSpecimens.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
StructuralModel bundled(const char* code, double kc = 0) {
    StructuralOptions o;
    if (kc > 0) {
        o.cubicStiffening = true;
        o.cubicTorsion = kc;
    }
    return buildStructuralModel(bundledSpecimen(code), laminate::MaterialLibrary::bundled(), o);
}
}  // namespace

TEST(FreeVibration, EigenvectorsAreMassNormalisedAndMatchClosedForms) {
    StructuralOptions o;
    o.modes = 4;
    const StructuralModel m =
        buildStructuralModel(structtest::isotropicPlate(), structtest::isotropicLibrary(), o);
    const VibrationModes v = freeVibration(m);
    ASSERT_TRUE(v.status.converged);
    const Eigen::MatrixXd I = v.shapes.transpose() * m.M * v.shapes;
    EXPECT_LT((I - Eigen::MatrixXd::Identity(4, 4)).norm(), 1e-10);
    const Eigen::MatrixXd W = v.shapes.transpose() * m.K * v.shapes;
    EXPECT_LT((W - Eigen::MatrixXd(v.omega2.asDiagonal())).norm(), 1e-9 * v.omega2.maxCoeff());
    // first bending: f = ε1²/(2π l²) √(D11/m)
    const double e = RitzModeSet::epsilon(1);
    const double f1 = e * e / (2 * units::kPi * m.length * m.length) *
                      std::sqrt(m.laminate.D(0, 0) / m.laminate.massPerArea);
    EXPECT_NEAR(v.frequenciesHz(0), f1, 1e-6 * f1);
}

TEST(FreeVibration, NewtonSchemeReproducesTheEigenproblem) {
    for (const char* code : {"P-0290", "P+1520", "W+1520", "W-3020"}) {
        const StructuralModel m = bundled(code);
        const VibrationModes v = freeVibration(m);
        std::vector<bool> hit(m.size(), false);
        for (int i = 0; i < m.size(); ++i) {
            const NonlinearMode r = amplitudeDependentMode(m, i, 1e-3);
            ASSERT_TRUE(r.status.converged) << code << " " << i << " " << r.status.reason;
            EXPECT_DOUBLE_EQ(r.q(i), 1e-3);
            // The seed's start (2-26) lands on the natural mode dominated by coordinate i; on the
            // coupled wings that is not always the i-th frequency (W-3020: torsion above 2nd
            // bending), so match the nearest eigenpair.
            Eigen::Index k;
            (v.frequenciesHz.array() - r.frequencyHz).abs().minCoeff(&k);
            hit[k] = true;
            EXPECT_NEAR(r.frequencyHz, v.frequenciesHz(k), 1e-9 * v.frequenciesHz(k))
                << code << " " << i;
            EXPECT_NEAR(mac(r.q, v.shapes.col(k)), 1.0, 1e-10) << code << " " << i;
        }
        for (int k = 0; k < m.size(); ++k)
            EXPECT_TRUE(hit[k]) << code << " eigenpair " << k << " not reached";
    }
}

TEST(FreeVibration, TorsionFrequencyRisesWithAmplitudeAsTheHarmonicBalanceSays) {
    // P-0290: the 1st torsion coordinate couples with no other, so the first harmonic gives
    // ω² = (K22 + 0.75 K22^C A²) / M22 exactly.
    const double kc = 1e5;
    const StructuralModel m = bundled("P-0290", kc);
    double previous = 0;
    for (double A : {1e-4, 5e-3, 1e-2, 2e-2}) {
        const NonlinearMode r = amplitudeDependentMode(m, 1, A);
        ASSERT_TRUE(r.status.converged) << r.status.reason;
        const double w2 = (m.K(1, 1) + 0.75 * kc * A * A) / m.M(1, 1);
        EXPECT_NEAR(r.omega2, w2, 1e-10 * w2) << A;
        EXPECT_GT(r.frequencyHz, previous);
        previous = r.frequencyHz;
    }
    // coupled plate: amplitude raises the torsion-dominated frequency too
    const StructuralModel c = bundled("P+1520", kc);
    const NonlinearMode small = amplitudeDependentMode(c, 1, 1e-5),
                        big = amplitudeDependentMode(c, 1, 2e-2);
    ASSERT_TRUE(small.status.converged && big.status.converged);
    EXPECT_NEAR(small.frequencyHz, freeVibration(c).frequenciesHz(1), 1e-6 * small.frequencyHz);
    EXPECT_GT(big.frequencyHz, small.frequencyHz * 1.01);
}

TEST(FreeVibration, BadInput) {
    const StructuralModel m = bundled("P-0290");
    EXPECT_THROW(amplitudeDependentMode(m, 5, 1e-3), InputError);
    EXPECT_THROW(amplitudeDependentMode(m, 0, 0.0), InputError);
    EXPECT_THROW(amplitudeDependentMode(m, 0, std::nan("")), InputError);
}

// The reason codes of the free-vibration solvers when they do not converge, on constructed
// cases: each is a model that cannot vibrate as the solver assumes.
TEST(FreeVibration, NonConvergedSolutionsCarryTheirReasonCode) {
    const StructuralModel good = bundled("P+1520", 1e5);
    EXPECT_EQ(freeVibration(good).status.code, SolverReason::Converged);
    // wrong_branch: a stiffness with a negative eigenvalue (a plate past its buckling load) has
    // a "frequency" with ω² < 0, which is no vibration.
    StructuralModel unstable = good;
    unstable.K(0, 0) = -unstable.K(0, 0);
    const VibrationModes v = freeVibration(unstable);
    EXPECT_FALSE(v.status.converged);
    EXPECT_EQ(v.status.code, SolverReason::WrongBranch) << v.status.reason;
    EXPECT_LT(v.omega2(0), 0.0);
    // The seed's Newton scheme: converged, cut short, and on an all-negative stiffness
    // converged to ω² < 0 (the same equations, the wrong branch).
    const NonlinearMode ok = amplitudeDependentMode(good, 1, 2e-2);
    EXPECT_EQ(ok.status.code, SolverReason::Converged) << ok.status.reason;
    NonlinearModeOptions once;
    once.maxIterations = 1;
    const NonlinearMode cut = amplitudeDependentMode(good, 1, 2e-2, once);
    EXPECT_FALSE(cut.status.converged);
    EXPECT_EQ(cut.status.code, SolverReason::MaxIterations) << cut.status.reason;
    StructuralModel negative = bundled("P-0290");
    negative.K = -negative.K;
    const NonlinearMode wrong = amplitudeDependentMode(negative, 0, 1e-3);
    EXPECT_FALSE(wrong.status.converged);
    EXPECT_EQ(wrong.status.code, SolverReason::WrongBranch) << wrong.status.reason;
    EXPECT_LT(wrong.omega2, 0.0);
    // singular_jacobian: without mass ∂R/∂ω² = −M q vanishes and ω² is not identifiable.
    StructuralModel massless = bundled("P-0290");
    massless.M.setZero();
    NonlinearModeOptions guess;
    guess.omega2Guess = 1.0;
    const NonlinearMode none = amplitudeDependentMode(massless, 0, 1e-3, guess);
    EXPECT_FALSE(none.status.converged);
    EXPECT_EQ(none.status.code, SolverReason::SingularJacobian) << none.status.reason;
    EXPECT_EQ(none.status.iterations, 1);
}
