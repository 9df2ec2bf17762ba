// Aeroelastic speed targets: U-g sweep, one harmonic-balance (HB) point from a neighbouring
// solution, the 41-point flutter boundary (θ_R = 0:0.5:20°), time marching (TM) of the same
// limit cycle, and the analytic Jacobian against central differences.
//
// The cycle: the [0_2/90]s plate P-0290 (2 modes, model.md §6 defaults) at θ_R = 6° with a
// 2° tip-twist amplitude — a stable LCO (tests/core/aeroelastic/TimeMarchingTest.cpp), so TM
// can reach it. HB: Newton on (2-73) to ‖R‖∞ ≤ 1e-10 from the 1.9° (or 1°) cycle on the same
// line. TM: RK4 at the default 256 steps per period of the highest mode in use, either
//  - 30 periods from the HB cycle (what verifyLco does; TM only confirms the cycle), or
//  - from the steady state with a small torsion disturbance until the tip-twist amplitude of
//    the last three periods is within 2% of the HB's (TM finds the cycle itself),
// and the counters say how close the TM cycle came to the HB one (amplitude, frequency).
#include "core/aeroelastic/HarmonicBalanceSolver.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/LcoVerification.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/NewtonSolver.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <stdexcept>
#include <utility>

using namespace flutter;
using namespace flutter::aeroelastic;
using namespace flutter::numerics;
using flutter::units::degToRad;

namespace {
const double kRoot = degToRad(6), kAmp = degToRad(2);

const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}

// The line θ_R = 6° at tip-twist amplitudes 0.05°, 1°, 1.9°, 2°.
const std::vector<LcoPoint>& line() {
    static const std::vector<LcoPoint> pts = [] {
        const std::vector<double> amps{degToRad(0.05), degToRad(1), degToRad(1.9), kAmp};
        const LcoLineResult r =
            lcoLine(plate(), AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, kRoot, amps);
        if (!r.status.converged)
            throw std::runtime_error("HB line did not converge: " + r.status.reason);
        return r.points;
    }();
    return pts;
}
const LcoPoint& cycle() { return line().back(); }

std::vector<double> boundaryAngles() {
    std::vector<double> a;
    for (int i = 0; i <= 40; ++i) a.push_back(degToRad(0.5 * i));
    return a;
}

// Time to reach the cycle from the steady state by TM (found once, then benchmarked).
struct MarchToCycle {
    double duration = 0;
    CycleMeasures tm;
    Eigen::VectorXd start;
};
const MarchToCycle& marchToCycle() {
    static const MarchToCycle r = [] {
        const LcoPoint& p = cycle();
        AeroelasticTimeSystem sys(plate(), p.state.velocity, p.state.rootAngle);
        const SteadyPoint st = solveSteady(plate(), p.state.velocity, p.state.rootAngle);
        MarchToCycle out;
        out.start = sys.steadyState(st.q);
        out.start[plate().torsionIndex()] +=
            0.01 * p.state.q.sin[plate().torsionIndex()];  // 1% of the cycle's torsion
        const double T = 1 / p.frequencyHz, hbAmp = p.tipTwist.amplitude();
        const TimeMarchResult h = timeMarch(sys, out.start, 400 * T);
        if (!h.status.converged)
            throw std::runtime_error("TM from the steady state failed: " + h.status.reason);
        // First time the last three periods' amplitude is within 2% of the HB's.
        const std::size_t perT = std::size_t(T / (h.time[1] - h.time[0]));
        for (std::size_t end = 4 * perT; end < h.time.size(); end += perT / 2) {
            const std::vector<double> t(h.time.begin(), h.time.begin() + long(end)),
                y(h.tipTwist.begin(), h.tipTwist.begin() + long(end));
            const CycleMeasures c = measureTail(t, y, 3 * T);
            if (std::abs(c.amplitude / hbAmp - 1) < 0.02) {
                out.duration = t.back();
                out.tm = c;
                return out;
            }
        }
        throw std::runtime_error(
            "TM from the steady state did not reach the HB cycle in 400 periods");
    }();
    return r;
}
}  // namespace

static void BM_UgSweep160k(benchmark::State& s) {
    for (auto _ : s) {
        const UgResult r = analyzeUg(plate());
        benchmark::DoNotOptimize(r.flutter.size());
    }
    s.counters["flutter_speed_mps"] = analyzeUg(plate()).lowestFlutter()->velocity;
}
BENCHMARK(BM_UgSweep160k)->Unit(benchmark::kMillisecond);

// One HB point at 2° from the converged cycle at 1.9° (arg 19) or 1° (arg 10) on the same line.
static void BM_HbPointFromNeighbour(benchmark::State& s) {
    const LcoPoint& from = s.range(0) == 19 ? line()[2] : line()[1];
    HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, kAmp,
                              LcoLine::ConstantRootAngle, kRoot, from.state.velocity);
    LcoPoint p;
    for (auto _ : s) {
        p = solveLco(pb, from.state);
        benchmark::DoNotOptimize(std::as_const(p.state.velocity));  // see BenchMain.cpp
    }
    if (!p.status.converged) s.SkipWithError(("HB did not converge: " + p.status.reason).c_str());
    s.counters["newton_iterations"] = p.status.iterations;
    s.counters["velocity_mps"] = p.state.velocity;
    s.counters["line_velocity_mps"] = cycle().state.velocity;
}
BENCHMARK(BM_HbPointFromNeighbour)->Arg(19)->Arg(10)->Unit(benchmark::kMicrosecond);

// The same HB point (from the 1.9° cycle) with the central-difference Jacobian in Newton.
static void BM_HbPointFromNeighbourFdJacobian(benchmark::State& s) {
    const LcoPoint& from = line()[2];
    HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, kAmp,
                              LcoLine::ConstantRootAngle, kRoot, from.state.velocity);
    NewtonOptions o;
    o.jacobian = JacobianMethod::CentralDifference;
    LcoPoint p;
    for (auto _ : s) {
        p = solveLco(pb, from.state, o);
        benchmark::DoNotOptimize(std::as_const(p.state.velocity));
    }
    if (!p.status.converged) s.SkipWithError(("HB did not converge: " + p.status.reason).c_str());
    s.counters["newton_iterations"] = p.status.iterations;
    s.counters["velocity_mps"] = p.state.velocity;
}
BENCHMARK(BM_HbPointFromNeighbourFdJacobian)->Unit(benchmark::kMicrosecond);

static void BM_FlutterBoundary41(benchmark::State& s) {
    const auto angles = boundaryAngles();
    FlutterBoundaryResult r;
    for (auto _ : s) {
        r = flutterBoundary(plate(), angles);
        benchmark::DoNotOptimize(r.points.size());  // an rvalue: the const& overload
    }
    if (!r.status.converged) s.SkipWithError(("boundary incomplete: " + r.status.reason).c_str());
    s.counters["points"] = double(r.points.size());
}
BENCHMARK(BM_FlutterBoundary41)->Unit(benchmark::kMillisecond);

// TM started on the HB cycle, 30 periods, then the tail measured (verifyLco without Floquet).
static void BM_TimeMarchFromHbCycle30Periods(benchmark::State& s) {
    LcoVerificationOptions o;
    o.floquet = false;
    LcoVerification v;
    for (auto _ : s) {
        v = verifyLco(plate(), cycle(), o);
        benchmark::DoNotOptimize(std::as_const(v.tm.amplitude));
    }
    if (!v.stayed) s.SkipWithError(("TM left the cycle: " + v.note).c_str());
    s.counters["amplitude_rel_diff"] = v.amplitudeDifference;
    s.counters["frequency_rel_diff"] = v.frequencyDifference;
}
BENCHMARK(BM_TimeMarchFromHbCycle30Periods)->Unit(benchmark::kMillisecond);

// TM from the disturbed steady state until the amplitude is within 2% of the HB's.
static void BM_TimeMarchToLcoFromSteady(benchmark::State& s) {
    const MarchToCycle& mc = marchToCycle();
    const LcoPoint& p = cycle();
    AeroelasticTimeSystem sys(plate(), p.state.velocity, p.state.rootAngle);
    for (auto _ : s) benchmark::DoNotOptimize(timeMarch(sys, mc.start, mc.duration).finalState[0]);
    s.counters["periods"] = mc.duration * p.frequencyHz;
    s.counters["amplitude_rel_diff"] = mc.tm.amplitude / p.tipTwist.amplitude() - 1;
    s.counters["frequency_rel_diff"] = mc.tm.frequencyHz / p.frequencyHz - 1;
}
BENCHMARK(BM_TimeMarchToLcoFromSteady)->Unit(benchmark::kMillisecond);

// Jacobians. The steady mean rows have an analytic Jacobian (SteadyDeflection.h); the state and
// steps are those of tests/core/aeroelastic/SteadyDeflectionTest.cpp (W-0290, θ_R = 12°, U =
// 18 m/s, most of the span stalled). The HB residual's Jacobian is by forward-mode AD (the
// default) or central differences; both are measured, with the residual's cost for comparison.
namespace {
const AeroelasticModel& wing() {
    static const AeroelasticModel m(structure::bundledSpecimen("W-0290"), {});
    return m;
}
Eigen::VectorXd wingState() {
    Eigen::VectorXd q(2);
    q << 0.004, 0.0035;
    return q;
}
}  // namespace

static void BM_JacobianSteadyAnalytic(benchmark::State& s) {
    const Eigen::VectorXd q = wingState();
    for (auto _ : s) benchmark::DoNotOptimize(steadyJacobian(wing(), q, 18, degToRad(12))(0, 0));
    const Eigen::MatrixXd J = steadyJacobian(wing(), q, 18, degToRad(12));
    const Eigen::MatrixXd Jfd = centralDifferenceJacobian(
        [&](const Eigen::VectorXd& x) { return steadyResidual(wing(), x, 18, degToRad(12)); }, q,
        Eigen::VectorXd::Constant(2, 1e-7));
    s.counters["rel_diff_vs_fd"] = (J - Jfd).norm() / J.norm();
}
BENCHMARK(BM_JacobianSteadyAnalytic)->Unit(benchmark::kMicrosecond);

static void BM_JacobianSteadyCentralDifference(benchmark::State& s) {
    const Eigen::VectorXd q = wingState(), h = Eigen::VectorXd::Constant(2, 1e-7);
    const ResidualFunction R = [&](const Eigen::VectorXd& x) {
        return steadyResidual(wing(), x, 18, degToRad(12));
    };
    for (auto _ : s) benchmark::DoNotOptimize(centralDifferenceJacobian(R, q, h)(0, 0));
}
BENCHMARK(BM_JacobianSteadyCentralDifference)->Unit(benchmark::kMicrosecond);

static void BM_HbResidual(benchmark::State& s) {
    const LcoPoint& p = cycle();
    HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, kAmp,
                              LcoLine::ConstantRootAngle, kRoot, p.state.velocity);
    const Eigen::VectorXd x = pb.pack(p.state);
    for (auto _ : s) benchmark::DoNotOptimize(pb.residual(x)[0]);
}
BENCHMARK(BM_HbResidual)->Unit(benchmark::kMicrosecond);

// The HB Jacobian ∂R/∂x by forward-mode AD (the solver's default) and by central differences,
// at the same converged cycle; rel_diff_vs_fd = ‖J_AD − J_FD‖_F / ‖J_AD‖_F.
static void BM_HbJacobianAutoDiff(benchmark::State& s) {
    const LcoPoint& p = cycle();
    HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, kAmp,
                              LcoLine::ConstantRootAngle, kRoot, p.state.velocity);
    const Eigen::VectorXd x = pb.pack(p.state);
    for (auto _ : s) benchmark::DoNotOptimize(pb.jacobian(x, JacobianMethod::AutoDiff)(0, 0));
    const Eigen::MatrixXd J = pb.jacobian(x, JacobianMethod::AutoDiff);
    s.counters["rel_diff_vs_fd"] =
        (J - pb.jacobian(x, JacobianMethod::CentralDifference)).norm() / J.norm();
    s.counters["unknowns"] = pb.unknowns();
}
BENCHMARK(BM_HbJacobianAutoDiff)->Unit(benchmark::kMicrosecond);

static void BM_HbJacobianCentralDifference(benchmark::State& s) {
    const LcoPoint& p = cycle();
    HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, kAmp,
                              LcoLine::ConstantRootAngle, kRoot, p.state.velocity);
    const Eigen::VectorXd x = pb.pack(p.state);
    for (auto _ : s)
        benchmark::DoNotOptimize(pb.jacobian(x, JacobianMethod::CentralDifference)(0, 0));
    s.counters["unknowns"] = pb.unknowns();
}
BENCHMARK(BM_HbJacobianCentralDifference)->Unit(benchmark::kMicrosecond);
