// The multi-harmonic balance by the alternating frequency–time method (MultiHarmonicResidual.h):
// with frozen stall coefficients and one harmonic it is the thesis' closed-form residual to the
// sampling's own accuracy; its Newton Jacobian agrees with central differences; and as H grows
// its limit cycle converges to the time-marched one (the model's own truth, model.md §11) on
// P-0290 at θ_R = 6°, within 1% in tip-twist amplitude, 0.05° in mean twist and 0.1% in
// frequency at H = 3. The thesis mode is today's solver.
#include "core/aeroelastic/HarmonicBalanceSolver.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/MultiHarmonicResidual.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}
const double kRoot = units::degToRad(6);

// The thesis' cycle on P-0290 at θ_R = 6° and the given tip-twist amplitude (degrees), from the
// flutter boundary by amplitude continuation (cached: several tests start from it).
const LcoPoint& thesisCycle(int ampDeg) {
    static std::map<int, LcoPoint> cache;
    auto it = cache.find(ampDeg);
    if (it != cache.end()) return it->second;
    std::vector<double> amps{units::degToRad(0.05)};
    for (int a = 1; a <= 4; ++a) amps.push_back(units::degToRad(a));
    const LcoLineResult r =
        lcoLine(plate(), AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, kRoot, amps);
    EXPECT_TRUE(r.status.converged) << r.status.reason;
    for (int a = 1; a <= 4; ++a) cache[a] = r.points[size_t(a)];
    return cache.at(ampDeg);
}

HbSettings aft(int H, int samples = 0,
               aero::StallCoefficients stall = aero::StallCoefficients::Instantaneous) {
    HbSettings s;
    s.harmonics = H;
    s.method = HbMethod::Aft;
    s.samples = samples;
    s.stall = stall;
    return s;
}

HarmonicBalanceProblem problem(int ampDeg, const HbSettings& hb) {
    return HarmonicBalanceProblem(plate(), AmplitudeParameter::TipTwist, units::degToRad(ampDeg),
                                  LcoLine::ConstantRootAngle, kRoot,
                                  thesisCycle(ampDeg).state.velocity, hb);
}

// The AFT cycle with H harmonics, continued in H from the thesis' cycle (1, 2, …, H).
LcoPoint aftCycle(int ampDeg, int H) {
    HarmonicState g = thesisCycle(ampDeg).state;
    LcoPoint p;
    for (int h = 1; h <= H; ++h) {
        p = solveLco(problem(ampDeg, aft(h)), g);
        EXPECT_TRUE(p.status.converged) << "H = " << h << ": " << p.status.reason;
        g = p.state;
    }
    return p;
}

// The time-marched cycle at the HB's speed and root angle, started on the HB cycle and marched
// `periods` periods; drift = relative change of the amplitude measured over the last 3 periods
// against the 3 periods ending 10 periods earlier (settled when it is far below the 1% target).
struct Marched {
    CycleMeasures tail;
    double drift = 0;
};
Marched march(const LcoPoint& p, int periods = 60) {
    AeroelasticTimeSystem sys(plate(), p.state.velocity, p.state.rootAngle);
    const double T = 1 / p.frequencyHz;
    const TimeMarchResult r = timeMarch(sys, sys.stateOnCycle(p.state), periods * T);
    EXPECT_TRUE(r.status.converged) << r.status.reason;
    Marched m;
    m.tail = measureTail(r.time, r.tipTwist, 3 * T);
    size_t end = r.time.size();
    while (end > 0 && r.time[end - 1] > r.time.back() - 10 * T) --end;
    const std::vector<double> t(r.time.begin(), r.time.begin() + long(end)),
        y(r.tipTwist.begin(), r.tipTwist.begin() + long(end));
    m.drift = m.tail.amplitude / measureTail(t, y, 3 * T).amplitude - 1;
    return m;
}

struct Difference {
    double amplitude, meanDeg, frequency;  // relative, degrees, relative (TM − HB)
};
Difference difference(const LcoPoint& p, const Marched& m) {
    return {m.tail.amplitude / p.tipTwistPeakAmplitude - 1,
            units::radToDeg(m.tail.mean - p.tipTwistPeakMean),
            m.tail.frequencyHz / p.frequencyHz - 1};
}
}  // namespace

// Thesis mode with one harmonic is the default problem: the same residual and the same solve,
// bit for bit (the existing HB tests pin today's numbers on it).
TEST(MultiHarmonicBalance, ThesisModeIsTodaysSolver) {
    const LcoPoint& c = thesisCycle(2);
    HbSettings thesis;
    thesis.harmonics = 1;
    thesis.method = HbMethod::Thesis;
    const HarmonicBalanceProblem a(plate(), AmplitudeParameter::TipTwist, units::degToRad(2.1),
                                   LcoLine::ConstantRootAngle, kRoot, c.state.velocity);
    const HarmonicBalanceProblem b(plate(), AmplitudeParameter::TipTwist, units::degToRad(2.1),
                                   LcoLine::ConstantRootAngle, kRoot, c.state.velocity, thesis);
    EXPECT_EQ(a.unknowns(), 6);
    const Eigen::VectorXd x = a.pack(c.state);
    EXPECT_EQ(a.residual(x), b.residual(x));
    const LcoPoint pa = solveLco(a, c.state), pb = solveLco(b, c.state);
    ASSERT_TRUE(pa.status.converged);
    EXPECT_EQ(pa.state.velocity, pb.state.velocity);
    EXPECT_EQ(pa.state.k, pb.state.k);
    EXPECT_EQ(pa.state.q.sin, pb.state.q.sin);
    EXPECT_EQ(pa.tipTwistHarmonics.size(), 1u);
    EXPECT_EQ(pa.tipTwistPeakAmplitude, pa.tipTwist.amplitude());
}

// Bad settings name the field, the value and the rule.
TEST(MultiHarmonicBalance, RejectsBadSettings) {
    HbSettings s = aft(8);
    EXPECT_THROW(s.validate(), InputError);
    s = aft(0);
    EXPECT_THROW(s.validate(), InputError);
    s.harmonics = 3;
    s.method = HbMethod::Thesis;
    try {
        s.validate();
        FAIL() << "thesis with 3 harmonics accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("harmonics"), std::string::npos);
    }
    s = aft(3, 12);  // fewer than 4H + 1 = 13 samples
    EXPECT_THROW(s.validate(), InputError);
    EXPECT_NO_THROW(aft(3, 13).validate());
    EXPECT_EQ(aft(3).sampleCount(), 32);
    EXPECT_EQ(aft(1).sampleCount(), 8);
    EXPECT_EQ(hbMethodFromName("aft"), HbMethod::Aft);
    EXPECT_THROW(hbMethodFromName("fft"), InputError);
}

// AFT with the stall coefficients frozen at the mean ΔC_L and one harmonic evaluates the same
// model as the thesis' closed-form Fourier sums (2-50)–(2-55): on a cycle with stalled
// stations (P-0290, 6°, 4° of tip twist, off the root so that the residual is not zero) its
// residual tends to the closed-form one as the samples grow. The kinks of ΔC and the jump of
// dΔC/dα limit the rectangle rule to O(N⁻¹)–O(N⁻²), with a sign that depends on where the
// samples fall against the break phases (model.md §7: "an FFT of the sampled curve agrees only
// to its own accuracy"): measured 3.8e-6 at N = 64, 3.1e-8 at 16384 against a residual of
// order 1e-2. The test asks for a fall of 50× over 256× more samples and 1e-7 at the end.
TEST(MultiHarmonicBalance, FrozenAftAtOneHarmonicMatchesTheClosedForms) {
    const LcoPoint& c = thesisCycle(4);
    HarmonicState s = c.state;
    s.velocity *= 1.01;
    s.k *= 0.99;
    const HarmonicBalanceProblem thesis(plate(), AmplitudeParameter::TipTwist, units::degToRad(4),
                                        LcoLine::ConstantRootAngle, kRoot, c.state.velocity);
    const Eigen::VectorXd ref = thesis.stateResidual(s);
    ASSERT_GT(ref.lpNorm<Eigen::Infinity>(), 1e-3);
    auto error = [&](int N) {
        const AftEvaluator e(plate(), aft(1, N, aero::StallCoefficients::Frozen));
        return (e.residual(s) - ref).lpNorm<Eigen::Infinity>();
    };
    const double coarse = error(64), fine = error(16384);
    EXPECT_LT(coarse, 1e-4 * ref.lpNorm<Eigen::Infinity>() / 1e-2);
    EXPECT_LT(fine, coarse / 50);
    EXPECT_LT(fine, 1e-7);
    // Instantaneous coefficients are a different model: the difference stays finite.
    const AftEvaluator inst(plate(), aft(1, 16384));
    EXPECT_GT((inst.residual(s) - ref).lpNorm<Eigen::Infinity>(), 100 * fine);
}

// The Newton Jacobian (forward differences of the AFT residual) against central differences,
// column by column, at converged cycles with H = 1, 3, 5 (stalled stations over part of the
// cycle). Forward differences at h = 1e-7 (1 + |x|) carry an O(h) truncation: 1e-5 relative to
// each column's size is far below what Newton needs and far above rounding.
TEST(MultiHarmonicBalance, JacobianAgreesWithCentralDifferences) {
    for (int H : {1, 3, 5}) {
        const LcoPoint p = aftCycle(2, H);
        const HarmonicBalanceProblem pb = problem(2, aft(H));
        const Eigen::VectorXd x = pb.pack(p.state);
        ASSERT_EQ(x.size(), 2 * (2 * H + 1));
        const Eigen::MatrixXd J = pb.jacobian(x), C = pb.centralDifferenceJacobian(x);
        for (int j = 0; j < J.cols(); ++j)
            EXPECT_LT((J.col(j) - C.col(j)).norm(), 1e-5 * C.col(j).norm() + 1e-12)
                << "H = " << H << ", column " << j;
    }
}

// As H grows the HB cycle converges to the time-marched cycle at the same speed (the marched
// cycle is the model's truth): on P-0290 at θ_R = 6° and 4° of tip twist the amplitude
// difference at H = 3 is below a tenth of the thesis' one-harmonic frozen balance's and below
// the AFT's at one harmonic; the march is settled (drift far below the targets).
TEST(MultiHarmonicBalance, DifferenceToTimeMarchingFallsAsHarmonicsGrow) {
    const LcoPoint& t = thesisCycle(4);
    const Difference d0 = difference(t, march(t));
    const LcoPoint p1 = aftCycle(4, 1);
    const Marched m1 = march(p1);
    const LcoPoint p3 = solveLco(problem(4, aft(3)), p1.state);
    ASSERT_TRUE(p3.status.converged) << p3.status.reason;
    const Marched m3 = march(p3);
    EXPECT_LT(std::abs(m3.drift), 1e-3);
    const Difference d1 = difference(p1, m1), d3 = difference(p3, m3);
    EXPECT_GT(std::abs(d0.amplitude), 0.08);  // the thesis' cost, docs/validation-aeroelastic.md
    EXPECT_LT(std::abs(d3.amplitude), std::abs(d1.amplitude));
    EXPECT_LT(std::abs(d3.amplitude), 0.1 * std::abs(d0.amplitude));
    EXPECT_LT(std::abs(d3.meanDeg), std::abs(d1.meanDeg));
}

// The accuracy targets at 2° and 4° of tip twist: amplitude within 1%, mean twist within 0.05°,
// frequency within 0.1% of the settled marched cycle (measured by its own measureTail), met from
// H = 2 (the smallest H that does; AFT at H = 1 misses the amplitude at 4° by 3.3%) and at H = 3.
TEST(MultiHarmonicBalance, TwoAndThreeHarmonicsMeetTheTimeMarchingTargets) {
    for (int H : {2, 3})
        for (int amp : {2, 4}) {
            const LcoPoint p = aftCycle(amp, H);
            const Marched m = march(p);
            EXPECT_LT(std::abs(m.drift), 1e-3) << "H " << H << ", " << amp << " deg";
            const Difference d = difference(p, m);
            EXPECT_LT(std::abs(d.amplitude), 0.01) << "H " << H << ", " << amp << " deg";
            EXPECT_LT(std::abs(d.meanDeg), 0.05) << "H " << H << ", " << amp << " deg";
            EXPECT_LT(std::abs(d.frequency), 0.001) << "H " << H << ", " << amp << " deg";
            EXPECT_EQ(p.tipTwistHarmonics.size(), size_t(H));
            EXPECT_NEAR(p.tipTwistHarmonics[0].sin, units::degToRad(amp), 1e-12);
        }
    // H = 1 with instantaneous coefficients is not enough at 4° (the amplitude is 3.3% off).
    const LcoPoint p1 = aftCycle(4, 1);
    EXPECT_GT(std::abs(difference(p1, march(p1)).amplitude), 0.01);
}

// The boundary and the lines accept the AFT settings: a constant-root-angle line with H = 2
// from the flutter boundary converges and its points carry two harmonics.
TEST(MultiHarmonicBalance, LinesAndBoundaryAcceptTheSettings) {
    FlutterBoundaryOptions o;
    o.hb = aft(2);
    const LcoLineResult r =
        lcoLine(plate(), AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, kRoot,
                {units::degToRad(0.05), units::degToRad(1), units::degToRad(2)}, o);
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    for (const LcoPoint& p : r.points) EXPECT_EQ(p.tipTwistHarmonics.size(), 2u);
    // Same line as the 3-harmonic AFT cycle continued from the thesis' (within 0.1% in U).
    const LcoPoint p2 = aftCycle(2, 2);
    EXPECT_NEAR(r.points.back().state.velocity, p2.state.velocity, 1e-3 * p2.state.velocity);
}
