// Strip aerodynamics: the operators against independent quadratures of the strip integrals.
#include "core/aeroelastic/StripAerodynamics.h"
#include "core/aero/StaticCurve.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
// Composite Simpson on [0, 1] with 4000 intervals (error ~1e-12 for these smooth integrands,
// except the torsion mode's tip layer e^{−f(1−ξ)}, f ≈ 10–30: still < 1e-9).
double simpson(const std::function<double(double)>& f) {
    const int n = 4000;
    double s = f(0) + f(1);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(double(i) / n);
    return s / (3.0 * n);
}

AeroelasticModel model(const char* code, int modes = 2) {
    AeroelasticConfig c;
    c.modes = modes;
    return AeroelasticModel(structure::bundledSpecimen(code), c);
}
}  // namespace

// A(0): α = θ at k = 0, C_L = F a0L θ, C_M = 0 (a0M = 0): A_ij(0) = l ∫ F a0L heave_i pitch_j c dξ.
TEST(StripAerodynamics, SteadyOperatorMatchesSimpsonQuadrature) {
    for (const char* code : {"P-0290", "W+1520"}) {
        const AeroelasticModel m = model(code, 3);
        const auto& md = m.structure().modes;
        const double c = m.chord(), l = m.length(), a0 = m.curves().lift.a0();
        const Eigen::MatrixXcd A = linearOperator(m, 0.0);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const double ref = l * simpson([&](double xi) {
                                       return aero::spanwiseLiftFactor(xi) * a0 * c *
                                              md.phi(i, xi) * md.psi(i, 0.25) * md.phi(j, xi) *
                                              md.psi(j, 0.25, 1) / c;
                                   });
                EXPECT_NEAR(A(i, j).real(), ref, 1e-8 * (std::abs(ref) + A.cwiseAbs().maxCoeff()))
                    << code << i << j;
                EXPECT_EQ(A(i, j).imag(), 0.0);
            }
    }
}

// The operator built column by column reproduces modalForces for a general phasor motion
// (superposition in the stall-free aerodynamics): Q_c − i Q_s = ½ρU² A(k) (q_c − i q_s).
TEST(StripAerodynamics, OperatorReproducesModalForcesOfGeneralMotion) {
    const AeroelasticModel m = model("W-0290", 3);
    const double k = 0.37, U = 17.0;
    ModalHarmonics q = ModalHarmonics::zero(3);
    q.sin << 1e-3, -2e-4, 5e-4;
    q.cos << -3e-4, 4e-4, 1e-4;
    StripOptions off;
    off.stall = false;
    const ModalHarmonics Q = modalForces(m, q, k, U, 0.0, off);
    const Eigen::VectorXcd X =
        q.cos.cast<std::complex<double>>() - std::complex<double>(0, 1) * q.sin;
    const Eigen::VectorXcd QX = 0.5 * m.rho() * U * U * linearOperator(m, k) * X;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(QX[i].real(), Q.cos[i], 1e-12 * Q.cos.norm());
        EXPECT_NEAR(-QX[i].imag(), Q.sin[i], 1e-12 * Q.sin.norm());
    }
}

// Below the stall break the stall term is identically zero: stall on and off agree.
TEST(StripAerodynamics, StallTermVanishesBelowTheBreak) {
    const AeroelasticModel m = model("P-0290");
    ModalHarmonics q = ModalHarmonics::zero(2);
    q.sin << 2e-3, 1e-3;  // tip twist 1e-3·(1/c)·… ≈ 0.8° at most
    q.mean << 1e-3, 2e-3;
    const double thetaR = units::degToRad(3);
    const ModalHarmonics on = modalForces(m, q, 0.2, 15, thetaR);
    StripOptions off;
    off.stall = false;
    const ModalHarmonics of = modalForces(m, q, 0.2, 15, thetaR, off);
    EXPECT_LT((on.mean - of.mean).norm(), 1e-12 * of.mean.norm());
    EXPECT_LT((on.sin - of.sin).norm(), 1e-12 * of.sin.norm());
    // ... and above it (θ_R = 15°) the stall term lowers the lift on the bending row.
    const ModalHarmonics st = modalForces(m, ModalHarmonics::zero(2), 0.0, 15, units::degToRad(15));
    const ModalHarmonics lin =
        modalForces(m, ModalHarmonics::zero(2), 0.0, 15, units::degToRad(15), off);
    EXPECT_LT(st.mean[0], 0.8 * lin.mean[0]);
}

// Root angle alone, q = 0, below stall: Q_i = ½ρU² l ∫ c [F a0 θ_R cos θ_R + (C_D0(θ_R) +
// (a0 θ_R)²/(π AR)) sin θ_R] heave_i dξ (moment zero: a0M = 0). The drag is the static polar
// (C-1), (C-4) of the 2-D static lift, before the spanwise drop F (model.md §11).
TEST(StripAerodynamics, RootAngleForceWithDragMatchesQuadrature) {
    const AeroelasticModel m = model("W-9002");
    const double th = units::degToRad(6), U = 12, c = m.chord(), l = m.length(),
                 a0 = m.curves().lift.a0();
    const double ar = 2 * l / c;
    const auto& md = m.structure().modes;
    const ModalHarmonics Q = modalForces(m, ModalHarmonics::zero(2), 0.0, U, th);
    const double cd0 =
        4.923 * th * th * th + 0.1473 * th * th + 0.042 * th + 0.014;  // Appendix C (C-1)
    const double cd = cd0 + (a0 * th) * (a0 * th) / (units::kPi * ar);
    for (int i = 0; i < 2; ++i) {
        const double ref = 0.5 * m.rho() * U * U * l * simpson([&](double xi) {
                               const double cl = aero::spanwiseLiftFactor(xi) * a0 * th;
                               return c * (cl * std::cos(th) + cd * std::sin(th)) * md.phi(i, xi) *
                                      md.psi(i, 0.25);
                           });
        EXPECT_NEAR(Q.mean[i], ref, 1e-8 * std::abs(Q.mean[0]));
    }
}

// The drag harmonics of an oscillation that swings through the stall breaks are the Fourier
// coefficients of the static polar C_D(α(τ)) = C_D0(α) + C_Ls(α)²/(π AR) at the effective angle
// α(τ) = α0 + α_s sin kτ + α_c cos kτ, by a 20000-point rectangle rule over one period (the
// kinks limit it to ~1e-8) — not the induced drag of the unsteady lift.
TEST(StripAerodynamics, DragHarmonicsAreThoseOfTheStaticPolar) {
    const AeroelasticModel m = model("P-0290");
    ModalHarmonics q = ModalHarmonics::zero(2);
    q.mean << 2e-3, 4e-3;
    q.sin << 1e-3, 3e-3;
    q.cos << -5e-4, 1e-3;
    std::vector<StationLoads> detail;
    modalForces(m, q, 0.25, 18, units::degToRad(8), {}, &detail);
    const auto& cs = m.curves();
    int stalledSwings = 0;
    for (const StationLoads& L : detail) {
        const int N = 20000;
        double mean = 0, sn = 0, cn = 0;
        for (int i = 0; i < N; ++i) {
            const double p = 2 * units::kPi * (i + 0.5) / N;
            const double a = L.alpha0 + L.alphaS * std::sin(p) + L.alphaC * std::cos(p);
            const double cd = cs.drag.profile(a) +
                              std::pow(cs.lift.value(a), 2) / (units::kPi * cs.drag.aspectRatio);
            mean += cd / N;
            sn += 2 * cd * std::sin(p) / N;
            cn += 2 * cd * std::cos(p) / N;
        }
        EXPECT_NEAR(L.cdMean, mean, 1e-7) << L.xi;
        EXPECT_NEAR(L.cdS, sn, 1e-7) << L.xi;
        EXPECT_NEAR(L.cdC, cn, 1e-7) << L.xi;
        stalledSwings += L.stalled;
    }
    EXPECT_GT(stalledSwings, 0);  // some swings cross the 10° break
    EXPECT_GT(cs.drag.aspectRatio, 0);
}

// Quasi-static limit (k → 0) of the nonlinear modal forces: a small oscillation about a
// stalled mean has the first harmonic J·q_s, J the steady Jacobian built from the static
// curves' slopes — an independent check of the Fourier stall harmonics inside the strip sum
// (the ONERA transfers tend to C(0) = 1, H(0) = −1). Errors: O(k) from the lags, O(a) from the
// curvature of ΔC (here zero: the Appendix C pieces are linear between breaks).
TEST(StripAerodynamics, QuasiStaticFirstHarmonicEqualsSteadySlope) {
    AeroelasticConfig c;
    c.drag = false;
    const AeroelasticModel m(structure::bundledSpecimen("W-0290"), c);
    const double U = 16, th = units::degToRad(13);
    ModalHarmonics q = ModalHarmonics::zero(2);
    q.mean << 0.002, 0.0015;
    q.sin << 1e-7, 2e-7;
    const ModalHarmonics Q = modalForces(m, q, 1e-7, U, th);
    const double s = 0.5 * m.rho() * U * U * m.chord() * m.length();
    const Eigen::VectorXd lin = -(steadyJacobian(m, q.mean, U, th) * s - m.structure().K) * q.sin;
    EXPECT_LT((Q.sin - lin).norm(), 1e-4 * lin.norm())
        << Q.sin.transpose() << " vs " << lin.transpose();
    EXPECT_LT(Q.cos.norm(), 1e-4 * lin.norm());
}

TEST(StripAerodynamics, RejectsANegativeReducedFrequency) {
    EXPECT_THROW(linearOperator(model("P-0290"), -0.1), InputError);
    EXPECT_THROW(linearOperator(model("P-0290"), NAN), InputError);
}
