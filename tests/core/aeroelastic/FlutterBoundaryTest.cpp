// The harmonic-balance flutter boundary continued in root angle (FlutterBoundary.h): it is
// where the steady branch loses stability (a second method, no harmonic balance), and it stays
// on the steady branch connected to the wing at rest.
#include "core/aeroelastic/FlutterBoundary.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace flutter;
using namespace flutter::aeroelastic;

// The boundary stays on the steady branch connected to the wing at rest. W-0290's U-g flutter
// speed at zero root angle (36.95 m/s) lies above its divergence speed (36.39 m/s): with cubic
// torsional stiffening the zero-root-angle state is past a pitchfork, and a step in root angle
// from it can land on the stiffened branch of the wrong sign (43–58 m/s at 1–4° with a mean tip
// twist of −7° to −14° before the branch check). The independent reference here is the steady
// deflection continued in velocity from rest at each root angle (steadyOverVelocity). Where
// the continuation stops instead, it says so with the WrongBranch code.
TEST(FlutterBoundary, CubicStiffenedWingNeverReportsAMeanOnTheWrongBranch) {
    AeroelasticConfig c;
    c.gaussPoints = 6;
    const AeroelasticModel lin(structure::bundledSpecimen("W-0290"),
                               laminate::MaterialLibrary::bundled(), c);
    const int t = lin.torsionIndex();
    const double qt =
        units::degToRad(20) / lin.tipTwistShape()[t];  // K22^C doubles K22 at 20° tip twist
    c.cubicStiffening = true;
    c.cubicTorsion = lin.structure().K(t, t) / (qt * qt);
    const AeroelasticModel m(structure::bundledSpecimen("W-0290"),
                             laminate::MaterialLibrary::bundled(), c);
    const std::vector<double> angles = {0.0, units::degToRad(1), units::degToRad(2)};
    const auto r = flutterBoundary(m, angles);
    if (!r.status.converged) {
        EXPECT_EQ(r.status.code, SolverReason::WrongBranch) << r.status.reason;
    }
    for (const auto& p : r.points) {
        if (p.rootAngle == 0) continue;
        // The steady branch from rest at this root angle, continued to the boundary speed.
        std::vector<double> vs;
        for (int i = 1; i <= 40; ++i) vs.push_back(p.velocity * i / 40.0);
        const auto line = steadyOverVelocity(m, p.rootAngle, vs);
        const double mean = m.tipTwistShape().dot(p.lco.state.q.mean);
        EXPECT_GT(line.front().tipTwist, 0);  // nose-up at low speed for a positive root angle
        EXPECT_GT(mean, 0) << "boundary at " << units::radToDeg(p.rootAngle) << " deg, U "
                           << p.velocity << " m/s: mean tip twist " << units::radToDeg(mean)
                           << " deg";
        if (line.back().status.converged) {
            EXPECT_NEAR(mean, line.back().tipTwist,
                        std::max(units::degToRad(1), 0.25 * line.back().tipTwist));
        }
    }
}

// W-0290 with cubic stiffening near the demo rig's K22^C (1.4639e5 N/m³): the zero-root-angle
// U-g point (36.95 m/s) lies 1.5% above divergence, so every root-angle step from it lands on the
// middle steady state of the imperfect pitchfork (mean tip twist −1.6° at 0.05°, against +5.1° on
// the branch connected to rest) and the boundary is reached through the onset restart on the
// branch connected to rest, whose mean tip twist sits at the 10° stall break (10.4° at 0.05°,
// 9.9° at 1°). There the HB residual is kinked in the mean and the direct Newton start used to stop
// for K22^C = 1.4630e5–1.4642e5 only ("stopped at root angle 0 deg"). Over a sweep across that
// window every boundary reaches 10°, and at each degree the speed is continuous in K22^C: two
// neighbours (ΔK = 100 N/m³) differ by at most twice the largest |dU/dK22^C| measured by finite
// difference just outside either end of the sweep, times ΔK, plus 1e-5 U for the Newton
// tolerances; a jump to another branch moves U by metres per second.
TEST(FlutterBoundary, CubicW0290ContinuesToTenDegreesAcrossTheRigsK22cWindow) {
    std::vector<double> angles;
    for (int d = 0; d <= 10; ++d) angles.push_back(units::degToRad(d));
    const auto speeds = [&](double k22c) {
        AeroelasticConfig c;
        c.cubicStiffening = true;
        c.cubicTorsion = k22c;
        const AeroelasticModel m(structure::bundledSpecimen("W-0290"),
                                 laminate::MaterialLibrary::bundled(), c);
        const auto r = flutterBoundary(m, angles);
        EXPECT_TRUE(r.status.converged) << "K22^C " << k22c << ": " << r.status.reason;
        EXPECT_EQ(r.points.size(), angles.size()) << "K22^C " << k22c;
        std::vector<double> u(angles.size(), NAN);
        for (size_t i = 0; i < r.points.size() && i < u.size(); ++i) u[i] = r.points[i].velocity;
        return u;
    };
    const double k0 = 1.460e5, dk = 100;
    std::vector<std::vector<double>> u;
    for (int i = 0; i < 6; ++i) u.push_back(speeds(k0 + i * dk));
    const auto below = speeds(k0 - dk), above = speeds(k0 + 6 * dk);
    for (size_t j = 0; j < angles.size(); ++j) {
        SCOPED_TRACE(std::to_string(j) + " deg");
        const double slope =
            std::max(std::abs(u.front()[j] - below[j]), std::abs(above[j] - u.back()[j])) / dk;
        ASSERT_TRUE(std::isfinite(slope));
        const double bound = 2 * slope * dk + 1e-5 * u.front()[j];
        for (size_t i = 1; i < u.size(); ++i) {
            EXPECT_LE(std::abs(u[i][j] - u[i - 1][j]), bound) << "K22^C " << k0 + i * dk;
        }
    }
}

// When the continuation really stops, the reason names what failed. W-0290 with the rig's K22^C
// and the restarts allowed only 2% from the last point's speed: every step from 0° lands on the
// middle steady state (WrongBranch) and the restarts' cycles lie 4–12% faster (38.4 m/s at 1°,
// 41.2 m/s at 0.05°, against 36.95 m/s), so the reason says so; U_D lies only 1.5% below the
// U-g flutter speed, so the wash-in explanation (the cycles about a diverged branch far below
// it) is not given.
TEST(FlutterBoundary, StopReasonNamesWhatTheRestartsFoundNotTheWashInCase) {
    AeroelasticConfig c;
    c.cubicStiffening = true;
    c.cubicTorsion = 1.4639e5;
    const AeroelasticModel m(structure::bundledSpecimen("W-0290"),
                             laminate::MaterialLibrary::bundled(), c);
    FlutterBoundaryOptions o;
    o.maxRestartVelocityChange = 0.02;
    const auto r = flutterBoundary(m, {0.0, units::degToRad(1)}, o);
    ASSERT_FALSE(r.status.converged);
    ASSERT_TRUE(r.ug.divergenceVelocity);
    EXPECT_GT(*r.ug.divergenceVelocity, 0.95 * r.ug.flutter.front().velocity);
    EXPECT_EQ(r.status.code, SolverReason::WrongBranch) << r.status.reason;
    EXPECT_EQ(r.points.size(), 1u);
    const std::string& why = r.status.reason;
    EXPECT_NE(why.find("continuation stopped at root angle 0 deg"), std::string::npos) << why;
    EXPECT_NE(why.find("the mean left the steady branch connected to rest"), std::string::npos)
        << why;
    EXPECT_NE(why.find("farther than 0.02 x"), std::string::npos) << why;
    EXPECT_EQ(why.find("lies above the divergence speed"), std::string::npos) << why;
}

TEST(FlutterBoundary, LinearStiffnessWingBoundaryIsUnchangedAndOnTheBranchFromRest) {
    // Without K22^C the same wing's boundary at 1° and 2° (33.85 and 31.56 m/s, mean tip twist
    // 9.3° and 8.6°) is on the branch connected to rest: the check must not reject it.
    AeroelasticConfig c;
    c.gaussPoints = 6;
    const AeroelasticModel m(structure::bundledSpecimen("W-0290"),
                             laminate::MaterialLibrary::bundled(), c);
    const auto r = flutterBoundary(m, {0.0, units::degToRad(1), units::degToRad(2)});
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    ASSERT_EQ(r.points.size(), 3u);
    for (size_t i = 1; i < 3; ++i) {
        const auto& p = r.points[i];
        std::vector<double> vs;
        for (int j = 1; j <= 40; ++j) vs.push_back(p.velocity * j / 40.0);
        const auto line = steadyOverVelocity(m, p.rootAngle, vs);
        ASSERT_TRUE(line.back().status.converged);
        EXPECT_NEAR(m.tipTwistShape().dot(p.lco.state.q.mean), line.back().tipTwist,
                    units::degToRad(1));
    }
    EXPECT_LT(r.points[2].velocity, r.points[1].velocity);  // falls with root angle
}

// Second method for the flutter boundary: the HB at small amplitude and root angle θ_R must sit
// where the time-marching system linearised about the steady deflection loses stability
// (eigenvalues of its Jacobian — no harmonic balance involved). [0_2/90]s plate, 2° and 5°.
TEST(FlutterBoundary, EqualsOnsetOfSteadyInstability) {
    const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    const auto fb = flutterBoundary(m, {units::degToRad(2), units::degToRad(5)});
    ASSERT_TRUE(fb.status.converged) << fb.status.reason;
    EXPECT_EQ(fb.status.code, SolverReason::Converged);
    for (const auto& b : fb.points) {
        std::vector<double> vs;
        for (double r = 0.9; r <= 1.1 + 1e-9; r += 0.005) vs.push_back(r * b.velocity);
        const SteadyOnset o = steadyInstabilityOnset(m, b.rootAngle, vs);
        ASSERT_TRUE(o.found);
        EXPECT_NEAR(o.velocity, b.velocity, 0.005 * b.velocity) << units::radToDeg(b.rootAngle);
        EXPECT_NEAR(o.frequencyHz, b.frequencyHz, 0.015 * b.frequencyHz)
            << units::radToDeg(b.rootAngle);
    }
}

TEST(FlutterBoundary, RejectsBadInput) {
    const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    EXPECT_THROW(flutterBoundary(m, {units::degToRad(91)}), InputError);
    EXPECT_THROW(flutterBoundary(m, {NAN}), InputError);
    FlutterBoundaryOptions o;
    o.amplitude = 0;
    EXPECT_THROW(flutterBoundary(m, {0.0}, o), InputError);
    o = {};
    o.minStep = 0;
    EXPECT_THROW(flutterBoundary(m, {0.0}, o), InputError);
    o = {};
    o.maxStep = o.minStep / 2;
    EXPECT_THROW(flutterBoundary(m, {0.0}, o), InputError);
    bool called = false;
    EXPECT_THROW(flutterBoundary(m, {0.0, units::degToRad(1)}, {},
                                 [&](double, const std::string&) { return called = true, false; }),
                 Cancelled);
    EXPECT_TRUE(called);
}
