// Floquet multipliers from the monodromy matrix (FloquetStability.h) against a second method:
// about an equilibrium of a linear system the monodromy over any T is exp(J T), so the
// multipliers are exp(λ T) for the eigenvalues λ of the Jacobian J.
#include "core/aeroelastic/FloquetStability.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Error.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

using namespace flutter;
using namespace flutter::aeroelastic;

// [+15_2/0]s plate at θ_R = 0 and 0.9 U_F, about the state at rest: below the stall break the
// ΔC terms vanish and at θ_R = 0 there is no drag, so the time-marching system is linear there.
// Its Jacobian by central differences of the right-hand side, the eigenvalues λ [per unit τ];
// the multipliers over T = 1/f_F must be exp(λ T_τ) (T_τ = T U/b), to the RK4 error of 400 steps
// per period (≈ (λh)⁴ per period with |λh| ≤ 0.02: < 1e-6). Every state is a motion (the
// λ_M = 0 moment lag is algebraic, TimeMarching.h): one multiplier per eigenvalue.
TEST(FloquetStability, MultipliersOfTheLinearSystemAreExpOfItsEigenvalues) {
    const AeroelasticModel m(structure::bundledSpecimen("P+1520"), {});
    const FlutterPoint f = analyzeUg(m).flutter.front();
    const double U = 0.9 * f.velocity, T = 1 / f.frequencyHz;
    const AeroelasticTimeSystem sys(m, U, 0.0);
    const int N = sys.size();
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(N);
    Eigen::MatrixXd J(N, N);
    for (int j = 0; j < N; ++j) {
        Eigen::VectorXd xp = x0, xm = x0;
        xp[j] = 1e-6;
        xm[j] = -1e-6;
        J.col(j) = (sys.derivative(xp) - sys.derivative(xm)) / 2e-6;
    }
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(J, false).eigenvalues();
    const double Ttau = T * U / m.semiChord();
    std::vector<std::complex<double>> expected;
    for (int i = 0; i < N; ++i) expected.push_back(std::exp(lambda[i] * Ttau));
    const FloquetResult r = floquetMultipliers(sys, x0, T, 400);
    ASSERT_TRUE(r.status.converged);
    ASSERT_EQ(size_t(r.multipliers.size()), expected.size());
    std::vector<bool> used(expected.size(), false);
    double worst = 0, largest = 0;
    for (int i = 0; i < r.multipliers.size(); ++i) {
        size_t best = 0;
        double d = 1e300;
        for (size_t e = 0; e < expected.size(); ++e)
            if (!used[e] && std::abs(r.multipliers[i] - expected[e]) < d) {
                d = std::abs(r.multipliers[i] - expected[e]);
                best = e;
            }
        used[best] = true;
        worst = std::max(worst, d);
        largest = std::max(largest, std::abs(expected[best]));
    }
    EXPECT_LT(worst, 1e-6);
    // Below flutter every multiplier is inside the unit circle: the rest state is stable.
    EXPECT_LT(largest, 1.0);
    EXPECT_NEAR(std::abs(r.multipliers[0]), largest, 1e-6);  // sorted by modulus
}

TEST(FloquetStability, RejectsBadInput) {
    const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    const AeroelasticTimeSystem sys(m, 10, 0.0);
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(sys.size());
    EXPECT_THROW(floquetMultipliers(sys, x0, 0.0), InputError);
    EXPECT_THROW(floquetMultipliers(sys, x0, -0.1), InputError);
    EXPECT_THROW(floquetMultipliers(sys, x0, 0.05, 15), InputError);
}
