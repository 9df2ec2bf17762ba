// The linearisation in transfer-function form (SteadyLinearisation.h) against the
// finite-difference Jacobian of the time-marching right-hand side, the steady Jacobian and the
// U-g operator.
#include "core/aeroelastic/SteadyLinearisation.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/aeroelastic/StripAerodynamics.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace flutter;
using namespace flutter::aeroelastic;
using cd = std::complex<double>;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}

// σ_min/σ_max of T(s): zero at an eigenvalue of the linearised system.
double singularity(const SteadyLinearisation& lin, cd s) {
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(lin.matrix(s));
    return svd.singularValues().tail(1)[0] / svd.singularValues()[0];
}
}  // namespace

// A stalled steady state of P-0290 (θ_R = 10°, 14 m/s: the outer span past the 10° break, drag
// on): every eigenvalue λ of the finite-difference Jacobian of the time-marching system is a zero
// of det T (T(λ) singular to 1e-6) or an ONERA pole that several stations share, whose other
// combinations the n modes do not see: the lift lag −λ_L U/b (λ_L = 0.15) and the stall
// oscillator of the attached stations (D = 0: σ² + aσ + r = 0 with a = 0.25, √r = 0.2); and the
// roots the first-instability search tracks, found by Newton from the in-vacuo frequencies, are
// among the Jacobian's eigenvalues (relative 1e-6).
TEST(SteadyLinearisation, ZerosAreTheEigenvaluesOfTheFiniteDifferenceJacobian) {
    const AeroelasticModel& m = plate();
    const double U = 14, th = units::degToRad(10), ub = U / m.semiChord();
    const SteadyPoint s = solveSteady(m, U, th);
    ASSERT_TRUE(s.status.converged);
    ASSERT_GT(s.stalledFraction, 0);
    const SteadyLinearisation lin(m, U, th, s.q);
    const AeroelasticTimeSystem sys(m, U, th);
    const Eigen::VectorXcd ev =
        Eigen::EigenSolver<Eigen::MatrixXd>(linearisedJacobian(sys, sys.steadyState(s.q)), false)
            .eigenvalues() *
        ub;
    const cd pole = ub * (-0.25 + std::sqrt(cd(0.25 * 0.25 - 4 * 0.04))) / 2.0;
    int zeros = 0;
    for (int i = 0; i < ev.size(); ++i) {
        const bool sharedPole = std::abs(ev[i] - pole) < 1e-6 * ub ||
                                std::abs(ev[i] - std::conj(pole)) < 1e-6 * ub ||
                                std::abs(ev[i] + 0.15 * ub) < 1e-6 * ub;
        if (sharedPole) continue;
        EXPECT_LT(singularity(lin, ev[i]), 1e-6) << ev[i];
        ++zeros;
    }
    EXPECT_GT(zeros, 2 * m.size());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.structure().K, m.structure().M);
    for (int k = 0; k < m.size(); ++k) {
        const SteadyLinearisation::Root r = lin.root(cd(0, std::sqrt(es.eigenvalues()[k])));
        ASSERT_TRUE(r.converged) << k;
        double d = 1e300;
        for (int i = 0; i < ev.size(); ++i) d = std::min(d, std::abs(ev[i] - r.s));
        EXPECT_LT(d, 1e-6 * std::abs(r.s)) << r.s;
        EXPECT_LT(singularity(lin, r.s), 1e-9);
    }
}

// T(0) is the steady Jacobian (its residual is divided by ½ρU²cl): static divergence of the
// branch is where det T(0) changes sign.
TEST(SteadyLinearisation, StaticMatrixIsTheSteadyJacobian) {
    const AeroelasticModel& m = plate();
    const double U = 16, th = units::degToRad(12);
    const SteadyPoint s = solveSteady(m, U, th);
    ASSERT_TRUE(s.status.converged);
    const SteadyLinearisation lin(m, U, th, s.q);
    const Eigen::MatrixXd J =
        steadyJacobian(m, s.q, U, th) * (0.5 * m.rho() * U * U * m.chord() * m.length());
    const Eigen::MatrixXcd T0 = lin.matrix(0.0);
    EXPECT_LT((T0.real() - J).norm(), 1e-9 * J.norm());
    EXPECT_LT(T0.imag().norm(), 1e-15 * J.norm());
    EXPECT_NEAR(lin.staticDeterminant(), J.determinant(), 1e-9 * std::abs(J.determinant()));
}

// At rest and θ_R = 0 (no drag, no stall) T(iω) = K − ω²M − ½ρU²A(k), k = ωb/U, with A the
// strip operator of the U-g method (model.md §8): the same system in the frequency domain; at the
// U-g flutter point it is singular.
TEST(SteadyLinearisation, AtRestItIsTheUgOperator) {
    const AeroelasticModel& m = plate();
    const FlutterPoint f = analyzeUg(m).flutter.front();
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.size());
    for (double r : {0.6, 1.0}) {
        const double U = r * f.velocity, w = units::hzToRadPerS(f.frequencyHz);
        const double k = w * m.semiChord() / U;
        const SteadyLinearisation lin(m, U, 0.0, q);
        const Eigen::MatrixXcd ref = m.structure().K.cast<cd>() -
                                     w * w * m.structure().M.cast<cd>() -
                                     0.5 * m.rho() * U * U * linearOperator(m, k);
        EXPECT_LT((lin.matrix(cd(0, w)) - ref).norm(), 1e-10 * ref.norm()) << r;
        if (r == 1.0) {
            EXPECT_LT(singularity(lin, cd(0, w)), 1e-8);
        }
    }
}
