// The model's first instability (FirstInstability.h) against the U-g method at zero root angle,
// the harmonic-balance boundary where both describe the same flutter, the dense eigenvalues of
// the finite-difference Jacobian (the second method), and time marching on either side of each
// onset.
#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/FlutterBoundary.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;
using units::degToRad;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}
const UgResult& plateUg() {
    static const UgResult u = analyzeUg(plate());
    return u;
}
FirstInstabilityResult plateAt(double deg, FirstInstabilityOptions o = {}) {
    return firstInstability(plate(), degToRad(deg), plateUg(), o);
}
}  // namespace

// At θ_R = 0 the branch connected to rest is the wing at rest and the linearisation is the U-g
// method's system (model.md §8): the first instability is the U-g flutter point or the divergence
// speed det(K − ½ρU²A(0)) = 0, whichever is lower — a Hopf point at the U-g flutter frequency or
// a divergence. All ten bundled specimens, within 0.5% (the bracket is 0.01 m/s; U-g locates its
// crossing by bisection in k).
TEST(FirstInstability, ZeroRootAngleIsTheLowerOfUgFlutterAndDivergence) {
    for (const structure::Specimen& sp : structure::bundledSpecimens()) {
        const AeroelasticModel m(sp, {});
        const UgResult ug = analyzeUg(m);
        ASSERT_FALSE(ug.flutter.empty()) << sp.code;
        const FlutterPoint& f = ug.flutter.front();
        const bool diverges = ug.divergenceVelocity && *ug.divergenceVelocity < f.velocity;
        const FirstInstabilityResult r = firstInstability(m, 0.0, ug);
        ASSERT_TRUE(r.status.converged) << sp.code << ": " << r.status.reason;
        EXPECT_EQ(r.status.code, SolverReason::Converged);
        const InstabilityOnset& o = *r.first();
        EXPECT_TRUE(o.smooth) << sp.code;
        if (diverges) {
            EXPECT_EQ(o.kind, InstabilityKind::Divergence) << sp.code;
            EXPECT_FALSE(o.hopf);
            EXPECT_NEAR(o.velocity, *ug.divergenceVelocity, 0.005 * *ug.divergenceVelocity)
                << sp.code;
        } else {
            EXPECT_TRUE(o.hopf) << sp.code;
            EXPECT_NEAR(o.velocity, f.velocity, 0.005 * f.velocity) << sp.code;
            EXPECT_NEAR(o.frequencyHz, f.frequencyHz, 0.005 * f.frequencyHz) << sp.code;
        }
    }
}

// [0_2/90]s plate at 2° and 5°: the first instability is the torsional flutter the HB boundary
// continued from zero root angle describes (within 0.5% in speed, as the boundary/onset test
// allows, and 1.5% in frequency).
TEST(FirstInstability, PlateAtTwoAndFiveDegreesIsTheHarmonicBalanceBoundary) {
    const FlutterBoundaryResult fb = flutterBoundary(plate(), {degToRad(2), degToRad(5)});
    ASSERT_TRUE(fb.status.converged) << fb.status.reason;
    for (const FlutterBoundaryPoint& b : fb.points) {
        const FirstInstabilityResult r = plateAt(units::radToDeg(b.rootAngle));
        ASSERT_TRUE(r.status.converged) << r.status.reason;
        const InstabilityOnset& o = *r.first();
        EXPECT_EQ(o.kind, InstabilityKind::TorsionLike);
        EXPECT_NEAR(o.velocity, b.velocity, 0.005 * b.velocity) << units::radToDeg(b.rootAngle);
        EXPECT_NEAR(o.frequencyHz, b.frequencyHz, 0.015 * b.frequencyHz);
    }
}

// At 10° and 15° it is the low-frequency bending-like onset below the HB boundary (model.md
// §11: ≈ 14.1 m/s / 9.3 Hz at 10°, heave/(b·twist) ≈ 25, below the torsion-like crossing at
// ≈ 16.4 m/s / 32 Hz — quoted from an independent implementation, to their rounding), and the
// torsion-like crossing is the next onset.
TEST(FirstInstability, PlateAtTenAndFifteenDegreesIsTheLowFrequencyBendingOnset) {
    FirstInstabilityOptions all;
    all.allOnsets = true;
    const FirstInstabilityResult r10 = plateAt(10, all);
    ASSERT_TRUE(r10.status.converged) << r10.status.reason;
    ASSERT_GE(r10.onsets.size(), 2u);
    const InstabilityOnset& b = r10.onsets[0];
    EXPECT_EQ(b.kind, InstabilityKind::BendingLike);
    EXPECT_NEAR(b.velocity, 14.1, 0.05);
    EXPECT_NEAR(b.frequencyHz, 9.3, 0.05);
    EXPECT_NEAR(b.heaveToTwist, 25, 2.5);
    const InstabilityOnset& t = r10.onsets[1];
    EXPECT_EQ(t.kind, InstabilityKind::TorsionLike);
    EXPECT_NEAR(t.velocity, 16.4, 0.05);
    EXPECT_NEAR(t.frequencyHz, 32, 0.5);
    const FlutterBoundaryResult fb = flutterBoundary(plate(), {degToRad(10), degToRad(15)});
    ASSERT_TRUE(fb.status.converged) << fb.status.reason;
    EXPECT_NEAR(t.velocity, fb.points[0].velocity, 0.005 * t.velocity);  // the HB boundary
    const FirstInstabilityResult r15 = plateAt(15);
    ASSERT_TRUE(r15.status.converged);
    EXPECT_EQ(r15.first()->kind, InstabilityKind::BendingLike);
    EXPECT_LT(r15.first()->frequencyHz, 0.5 * fb.points[1].frequencyHz);
    EXPECT_LT(r15.first()->velocity, 0.95 * fb.points[1].velocity);
}

// Second method: the dense eigenvalues of the finite-difference Jacobian at every point give the
// same onsets (within two brackets, 0.02 m/s, and 0.1% in frequency), smooth and non-smooth
// (P-0290 at 2°: a station crosses the 10° break and the torsion pair jumps across the axis).
TEST(FirstInstability, TrackedRootsAgreeWithTheDenseEigenvalues) {
    FirstInstabilityOptions dense;
    dense.method = EigenvalueMethod::Dense;
    for (double deg : {2.0, 10.0}) {
        const FirstInstabilityResult t = plateAt(deg), d = plateAt(deg, dense);
        ASSERT_TRUE(t.status.converged && d.status.converged) << deg;
        EXPECT_NEAR(t.first()->velocity, d.first()->velocity, 0.02) << deg;
        EXPECT_NEAR(t.first()->frequencyHz, d.first()->frequencyHz, 1e-3 * d.first()->frequencyHz);
        EXPECT_EQ(t.first()->kind, d.first()->kind) << deg;
        EXPECT_EQ(t.first()->smooth, d.first()->smooth) << deg;
    }
    EXPECT_FALSE(plateAt(2).first()->smooth);
    EXPECT_TRUE(plateAt(10).first()->smooth);
}

// A time march just above each onset grows and just below decays, at the growth rate of the
// linearisation's most unstable eigenvalue: from the steady state at U_onset (1 ± 1%) plus
// 1e-6 of that eigenvector (all states), the envelope of the tip motion over the last of six
// periods against the first gives the rate within 5% (the march's RK4 has 256 steps per period of
// the torsion mode). P-0290 at 0, 2, 5, 10, 15° and W-0290 at 0° (divergence: one 0.2 s span).
TEST(FirstInstability, TimeMarchGrowsJustAboveAndDecaysJustBelowEachOnset) {
    const AeroelasticModel wing(structure::bundledSpecimen("W-0290"), {});
    struct Case {
        const AeroelasticModel* m;
        double deg;
    };
    for (const Case& c : {Case{&plate(), 0}, Case{&plate(), 2}, Case{&plate(), 5},
                          Case{&plate(), 10}, Case{&plate(), 15}, Case{&wing, 0}}) {
        const AeroelasticModel& m = *c.m;
        const double th = degToRad(c.deg);
        const FirstInstabilityResult r = firstInstability(m, th, analyzeUg(m));
        ASSERT_TRUE(r.status.converged) << c.deg;
        const InstabilityOnset& o = *r.first();
        for (double side : {-1.0, 1.0}) {
            const double U = o.velocity * (1 + 0.01 * side);
            const SteadyPoint sp = solveSteady(m, U, th, o.steady.q);
            ASSERT_TRUE(sp.status.converged);
            const AeroelasticTimeSystem sys(m, U, th);
            const Eigen::VectorXd xs = sys.steadyState(sp.q);
            const Eigen::EigenSolver<Eigen::MatrixXd> es(linearisedJacobian(sys, xs), true);
            Eigen::Index k = 0;
            es.eigenvalues().real().maxCoeff(&k);
            const double rate = es.eigenvalues()[k].real() * U / m.semiChord();  // [1/s]
            Eigen::VectorXd v = es.eigenvectors().col(k).real();
            const auto tip = [&](const Eigen::VectorXd& q) {
                return std::abs(m.tipTwistShape().dot(q)) +
                       std::abs(m.tipDeflectionShape().dot(q)) / m.semiChord();
            };
            v *= 1e-6 / tip(v.head(m.size()));
            const double T = o.hopf ? 1 / o.frequencyHz : 0.2;
            const int periods = o.hopf ? 6 : 1;
            const TimeMarchResult tm = timeMarch(sys, xs + v, periods * T);
            ASSERT_TRUE(tm.status.converged);
            const double tw = sys.tipTwist(xs), de = sys.tipDeflection(xs);
            auto envelope = [&](double a, double b) {
                double e = 0;
                for (size_t i = 0; i < tm.time.size(); ++i)
                    if (tm.time[i] >= a - 1e-12 && tm.time[i] <= b + 1e-12)
                        e = std::max(e, std::abs(tm.tipTwist[i] - tw) +
                                            std::abs(tm.tipDeflection[i] - de) / m.semiChord());
                return e;
            };
            const double first = o.hopf ? envelope(0, T) : envelope(0, 0);
            const double last = o.hopf ? envelope((periods - 1) * T, periods * T) : envelope(T, T);
            const double measured = std::log(last / first) / ((o.hopf ? periods - 1 : 1) * T);
            EXPECT_EQ(last > first, side > 0) << c.deg << "° " << side;
            EXPECT_NEAR(measured, rate, 0.05 * std::abs(rate)) << c.deg << "° " << side;
        }
    }
}

// K22^C on (W-0290 with the demo rig's K22^C = 1.41e5 N/m³, doubling K22 at ≈ 20° of tip twist):
// the first instability converges at 0–10°; at 0° it is the linear model's (the wing at rest does
// not feel K22^C); above 0° the onsets are checked by the dense eigenvalues (the search's own
// check) and the steady branch is the one from rest (the mean tip twist has the sign of θ_R).
TEST(FirstInstability, ConvergesWithCubicStiffeningOnTheWing) {
    AeroelasticConfig c;
    c.cubicStiffening = true;
    c.cubicTorsion = 1.41e5;
    const AeroelasticModel cubic(structure::bundledSpecimen("W-0290"), c);
    const AeroelasticModel linear(structure::bundledSpecimen("W-0290"), {});
    std::vector<double> angles;
    for (double d : {0.0, 1.0, 2.0, 5.0, 10.0}) angles.push_back(degToRad(d));
    const FirstInstabilityBoundary b = firstInstabilityBoundary(cubic, angles);
    ASSERT_TRUE(b.status.converged) << b.status.reason;
    const FirstInstabilityResult l0 = firstInstability(linear, 0.0, analyzeUg(linear));
    EXPECT_NEAR(b.points[0].first()->velocity, l0.first()->velocity, 1e-6);
    for (size_t i = 1; i < b.points.size(); ++i) {
        const InstabilityOnset& o = *b.points[i].first();
        EXPECT_GT(cubic.tipTwist(o.steady.q), 0) << i;
        EXPECT_EQ(o.method, EigenvalueMethod::Tracked) << o.note;
    }
}

TEST(FirstInstability, RejectsBadInput) {
    EXPECT_THROW(plateAt(91), InputError);
    FirstInstabilityOptions o;
    o.velocityTolerance = 0;
    EXPECT_THROW(plateAt(2, o), InputError);
    o = {};
    o.minVelocity = 20;
    o.maxVelocity = 10;
    EXPECT_THROW(plateAt(2, o), InputError);
    o = {};
    o.velocityStep = -1;
    EXPECT_THROW(plateAt(2, o), InputError);
    o = {};
    o.maxVelocity = 10;  // P-0290 is stable below 10 m/s at 2°
    const FirstInstabilityResult r = plateAt(2, o);
    EXPECT_FALSE(r.status.converged);
    EXPECT_EQ(r.status.code, SolverReason::NoSolution);
    EXPECT_TRUE(r.onsets.empty());
    // A sweep whose steady solves fail short of the range is not an answer: Partial, and the
    // reason says where it stopped.
    o = {};
    o.newton.maxIterations = 1;
    const FirstInstabilityResult shortSweep = plateAt(2, o);
    EXPECT_FALSE(shortSweep.status.converged);
    EXPECT_EQ(shortSweep.status.code, SolverReason::Partial) << shortSweep.status.reason;
    EXPECT_NE(shortSweep.status.reason.find("could not be continued past"), std::string::npos)
        << shortSweep.status.reason;
    bool called = false;
    EXPECT_THROW(firstInstability(plate(), degToRad(2), plateUg(), {},
                                  [&](double, const std::string&) { return called = true, false; }),
                 Cancelled);
    EXPECT_TRUE(called);
}
