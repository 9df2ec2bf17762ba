// The model's modes against velocity (LinearisedModes.h): in-vacuo at low speed, the roots of
// the dense Jacobian at any speed, and the torsion-like damping through zero at the first
// instability.
#include "core/aeroelastic/LinearisedModes.h"

#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), AeroelasticConfig{});
    return m;
}
double firstOnset() {
    static const double u = [] {
        const auto r = firstInstability(plate(), 0.0, analyzeUg(plate()));
        return r.first() ? r.first()->velocity : 0.0;
    }();
    return u;
}
}  // namespace

// The low-speed limit: the aerodynamic damping vanishes like ρU (halving the speed from 0.5 to
// 0.25 m/s halves every damping ratio, within 2%: the O(U²) part) while the air's apparent mass
// stays: the frequencies at 0.25 m/s are those of K against M plus the apparent mass of the
// ONERA s and k_v terms, ½ρ b² Σ w [−c F heave a_Lᵀ − c² pitch a_Mᵀ] with
// a_z = f (k_vz pitch − s_z heave/b) (model.md §11; a few % below the in-vacuo ones on this
// light plate), within 0.1%.
TEST(LinearisedModes, AtLowSpeedDampingVanishesLikeTheSpeedAndTheApparentMassStays) {
    const auto r = linearisedModes(plate(), 0.0, {0.25, 0.5});
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    const AeroelasticModel& m = plate();
    const double b = m.semiChord(), c = m.chord(), f = m.angleFactor();
    const auto& on = m.onera();
    Eigen::MatrixXd M = m.structure().M;
    for (const StripStation& st : m.stations()) {
        const Eigen::VectorXd aL = f * (on.lift.kv * st.pitch - on.lift.s * st.heave / b);
        const Eigen::VectorXd aM = f * (on.moment.kv * st.pitch - on.moment.s * st.heave / b);
        M -= 0.5 * m.rho() * b * b * st.weight *
             (c * st.liftFactor * st.heave * aL.transpose() + c * c * st.pitch * aM.transpose());
    }
    Eigen::EigenSolver<Eigen::MatrixXd> es(M.inverse() * m.structure().K);
    std::vector<double> apparent;
    for (int i = 0; i < es.eigenvalues().size(); ++i)
        apparent.push_back(std::sqrt(es.eigenvalues()[i].real()) / (2 * units::kPi));
    std::sort(apparent.begin(), apparent.end());
    ASSERT_EQ(r.points.size(), 2u);
    for (int i = 0; i < m.size(); ++i) {
        const auto &a = r.points[0].modes[size_t(i)], &b2 = r.points[1].modes[size_t(i)];
        EXPECT_NEAR(a.frequencyHz, apparent[size_t(i)], 1e-3 * apparent[size_t(i)]) << i;
        EXPECT_GT(a.dampingRatio, 0);
        EXPECT_NEAR(a.dampingRatio / b2.dampingRatio, 0.5, 0.01) << "mode " << i;
    }
}

// Second method: every followed root is an eigenvalue of the finite-difference Jacobian of the
// time-marching right-hand side (SteadyStability.h) at 0.8 of the onset, to the difference
// quotient's accuracy (1e-5 relative).
TEST(LinearisedModes, FollowedRootsAreEigenvaluesOfTheTimeMarchingJacobian) {
    ASSERT_GT(firstOnset(), 0);
    const double U = 0.8 * firstOnset();
    const auto r = linearisedModes(plate(), 0.0, {U});
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    const auto dense = steadyStability(plate(), U, 0.0);
    for (const auto& md : r.points[0].modes) {
        double best = 1e300;
        for (int j = 0; j < dense.eigenvalues.size(); ++j)
            best = std::min(best, std::abs(dense.eigenvalues[j] - md.eigenvalue));
        EXPECT_LT(best, 1e-5 * std::abs(md.eigenvalue)) << md.frequencyHz << " Hz";
        EXPECT_GT(md.dampingRatio, 0);  // stable below the onset
    }
}

// The torsion-like root's damping changes sign at the first instability (its bracket is 0.01
// m/s wide): positive 0.05 m/s below, negative 0.05 m/s above; the bending-like one stays
// damped.
TEST(LinearisedModes, TorsionDampingCrossesZeroAtTheFirstInstability) {
    const double uf = firstOnset();
    ASSERT_GT(uf, 0);
    const auto r = linearisedModes(plate(), 0.0, {uf - 0.05, uf + 0.05});
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    const auto &below = r.points[0].modes, &above = r.points[1].modes;
    EXPECT_GT(below[1].dampingRatio, 0);
    EXPECT_LT(above[1].dampingRatio, 0);
    EXPECT_GT(above[0].dampingRatio, 0.05);
}

TEST(LinearisedModes, VelocitiesMustIncrease) {
    try {
        linearisedModes(plate(), 0.0, {10, 9});
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "velocity 2");
    }
}
