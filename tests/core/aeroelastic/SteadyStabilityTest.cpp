// Stability of the steady equilibrium from the eigenvalues of the linearised time-marching
// system (SteadyStability.h), against closed forms in the vacuum limit and against U-g flutter.
#include "core/aeroelastic/SteadyStability.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
// Distance from z to the nearest eigenvalue.
double nearest(const Eigen::VectorXcd& ev, std::complex<double> z) {
    double d = 1e300;
    for (int i = 0; i < ev.size(); ++i) d = std::min(d, std::abs(ev[i] - z));
    return d;
}
}  // namespace

// As ρ → 0 the air exerts no force, and the linearisation decouples: the structure keeps its
// in-vacuo eigenvalues ±iω_n (K q = ω² M q), and each station's ONERA states their own — the
// lift lag −λ_L U/b (Appendix D: λ_L = 0.15) and the stall oscillators of lift and moment,
// s² + a s + r = 0 per unit τ at ΔC_L = 0 with the low-Re law a = 0.25, √r = 0.2.
TEST(SteadyStability, VacuumLimitGivesNaturalFrequenciesAndOneraLags) {
    AeroelasticConfig c;
    c.airDensity = 1e-12;
    const AeroelasticModel m(structure::bundledSpecimen("P-0290"), c);
    const double U = 10, ub = U / m.semiChord();
    ASSERT_LT(m.reynolds(U), 340000);  // the low-Re law applies
    const SteadyStabilityPoint p = steadyStability(m, U, 0.0);
    ASSERT_TRUE(p.steady.status.converged);
    const Eigen::VectorXcd& ev = p.eigenvalues;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.structure().K, m.structure().M);
    for (int i = 0; i < m.size(); ++i) {
        const double w = std::sqrt(es.eigenvalues()[i]);
        EXPECT_LT(nearest(ev, {0, w}), 1e-6 * w) << "mode " << i;
        EXPECT_LT(nearest(ev, {0, -w}), 1e-6 * w) << "mode " << i;
        EXPECT_EQ(p.eigenvalues.size(), 2 * m.size() + 5 * int(m.stations().size()));
    }
    EXPECT_LT(nearest(ev, -0.15 * ub), 1e-9 * ub);
    const double a = 0.25, r = 0.2 * 0.2;
    const std::complex<double> osc = (-a + std::sqrt(std::complex<double>(a * a - 4 * r))) / 2.0;
    EXPECT_LT(nearest(ev, osc * ub), 1e-9 * ub);
    EXPECT_LT(nearest(ev, std::conj(osc) * ub), 1e-9 * ub);
    // Nothing else: every eigenvalue is one of these (the λ_M = 0 moment lag is algebraic and
    // adds none; there is no structural damping: the structural ones are on the axis).
    for (int i = 0; i < ev.size(); ++i) {
        double d = std::min({std::abs(ev[i] + 0.15 * ub), std::abs(ev[i] - osc * ub),
                             std::abs(ev[i] - std::conj(osc) * ub)});
        for (int j = 0; j < m.size(); ++j) {
            const double w = std::sqrt(es.eigenvalues()[j]);
            d = std::min({d, std::abs(ev[i] - std::complex<double>(0, w)),
                          std::abs(ev[i] + std::complex<double>(0, w))});
        }
        EXPECT_LT(d, 1e-6 * ub) << ev[i];
    }
}

// At θ_R = 0 the steady state is the wing at rest and the linearisation is the U-g operator's
// system: stable 1% below the U-g flutter speed, unstable 1% above it, and the onset
// interpolated on a 0.5% grid lies within 0.5% of U_F, at the flutter frequency within 1%
// ([+15_2/0]s: no divergence).
TEST(SteadyStability, ZeroRootAngleLosesStabilityAtTheUgFlutterPoint) {
    const AeroelasticModel m(structure::bundledSpecimen("P+1520"), {});
    const FlutterPoint f = analyzeUg(m).flutter.front();
    const SteadyStabilityPoint below = steadyStability(m, 0.99 * f.velocity, 0.0);
    const SteadyStabilityPoint above = steadyStability(m, 1.01 * f.velocity, 0.0);
    EXPECT_TRUE(below.stable);
    EXPECT_FALSE(above.stable);
    std::vector<double> vs;
    for (double r = 0.95; r <= 1.05 + 1e-9; r += 0.005) vs.push_back(r * f.velocity);
    const SteadyOnset o = steadyInstabilityOnset(m, 0.0, vs);
    ASSERT_TRUE(o.found);
    EXPECT_NEAR(o.velocity, f.velocity, 0.005 * f.velocity);
    EXPECT_NEAR(o.frequencyHz, f.frequencyHz, 0.01 * f.frequencyHz);
    ASSERT_EQ(o.mode.size(), m.size());
}
