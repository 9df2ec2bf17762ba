// Multi-harmonic balance (AFT, MultiHarmonicResidual.h) against time marching (TM) to the same
// cycle, side by side, on the [0_2/90]s plate P-0290 (2 modes, model.md §6 defaults) at θ_R = 6°
// and 2° of tip twist (a stable cycle).
//  - BM_AftPointFromNeighbour/H: one AFT point at 2° from the converged 1.9° cycle of the same
//    H on the same line (Newton: one forward-difference Jacobian, then Broyden updates; ‖R‖∞
//    ≤ 1e-10); /H = 1, 2, 3, 5. The thesis' H = 1 point is AeroelasticBench's
//    BM_HbPointFromNeighbour (unchanged code).
//  - BM_AftPointFromNeighbourCentralDifference/H: the same with a central-difference Jacobian at
//    every iteration (the Jacobian choice measured).
//  - BM_AftResidual/H, BM_AftJacobianForwardDifference/H: their parts.
//  - BM_TimeMarchToAftCycle: TM from the disturbed steady state at the H = 3 cycle's speed until
//    the tip-twist amplitude of the last three periods is within 1% of the HB's (TM finds the
//    cycle itself; found once, then that march benchmarked); the counter `ratio_to_hb3` is its
//    time over BM_AftPointFromNeighbour/3's, measured in the same run.
#include "core/aeroelastic/HarmonicBalanceSolver.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/MultiHarmonicResidual.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/common/Units.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

using namespace flutter;
using namespace flutter::aeroelastic;
using flutter::units::degToRad;

namespace {
const double kRoot = degToRad(6), kAmp = degToRad(2), kFrom = degToRad(1.9);

const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}

HbSettings aft(int H) {
    HbSettings s;
    s.harmonics = H;
    s.method = HbMethod::Aft;
    return s;
}

// The thesis line at 0.05°, 1°, 1.9°, 2°, then the 1.9° and 2° cycles continued in H.
struct AftCycles {
    LcoPoint from, to;
};
const AftCycles& cycles(int H) {
    static std::map<int, AftCycles> cache;
    auto it = cache.find(H);
    if (it != cache.end()) return it->second;
    const LcoLineResult r =
        lcoLine(plate(), AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, kRoot,
                {degToRad(0.05), degToRad(1), kFrom, kAmp});
    if (!r.status.converged) throw std::runtime_error("HB line: " + r.status.reason);
    AftCycles c{r.points[2], r.points[3]};
    for (int h = 1; h <= H; ++h)
        for (LcoPoint* p : {&c.from, &c.to}) {
            const double a = p == &c.from ? kFrom : kAmp;
            HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, a,
                                      LcoLine::ConstantRootAngle, kRoot, p->state.velocity, aft(h));
            *p = solveLco(pb, p->state);
            if (!p->status.converged) throw std::runtime_error("AFT: " + p->status.reason);
        }
    return cache.emplace(H, c).first->second;
}

double gAft3Seconds = 0;  // BM_AftPointFromNeighbour/3's time per point, for the ratio

void pointFromNeighbour(benchmark::State& s, numerics::JacobianMethod method) {
    const int H = int(s.range(0));
    const AftCycles& c = cycles(H);
    HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, kAmp,
                              LcoLine::ConstantRootAngle, kRoot, c.from.state.velocity, aft(H));
    numerics::NewtonOptions o;
    o.jacobian = method;
    LcoPoint p;
    const auto t0 = std::chrono::steady_clock::now();
    for (auto _ : s) {
        p = solveLco(pb, c.from.state, o);
        benchmark::DoNotOptimize(std::as_const(p.state.velocity));  // see BenchMain.cpp
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!p.status.converged) s.SkipWithError(("AFT did not converge: " + p.status.reason).c_str());
    if (H == 3 && method == numerics::JacobianMethod::AutoDiff && s.iterations() > 0)
        gAft3Seconds = wall / double(s.iterations());
    s.counters["newton_iterations"] = p.status.iterations;
    s.counters["unknowns"] = pb.unknowns();
    s.counters["samples"] = aft(H).sampleCount();
    s.counters["velocity_mps"] = p.state.velocity;
}
}  // namespace

static void BM_AftPointFromNeighbour(benchmark::State& s) {
    pointFromNeighbour(s, numerics::JacobianMethod::AutoDiff);  // = the AFT's fastest: Broyden
}
BENCHMARK(BM_AftPointFromNeighbour)->Arg(1)->Arg(2)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

static void BM_AftPointFromNeighbourCentralDifference(benchmark::State& s) {
    pointFromNeighbour(s, numerics::JacobianMethod::CentralDifference);
}
BENCHMARK(BM_AftPointFromNeighbourCentralDifference)->Arg(1)->Arg(3)->Unit(benchmark::kMicrosecond);

static void BM_AftResidual(benchmark::State& s) {
    const int H = int(s.range(0));
    const LcoPoint& p = cycles(H).to;
    HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, kAmp,
                              LcoLine::ConstantRootAngle, kRoot, p.state.velocity, aft(H));
    const Eigen::VectorXd x = pb.pack(p.state);
    for (auto _ : s) benchmark::DoNotOptimize(pb.residual(x)[0]);
}
BENCHMARK(BM_AftResidual)->Arg(1)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

static void BM_AftJacobianForwardDifference(benchmark::State& s) {
    const int H = int(s.range(0));
    const LcoPoint& p = cycles(H).to;
    HarmonicBalanceProblem pb(plate(), AmplitudeParameter::TipTwist, kAmp,
                              LcoLine::ConstantRootAngle, kRoot, p.state.velocity, aft(H));
    const Eigen::VectorXd x = pb.pack(p.state);
    for (auto _ : s) benchmark::DoNotOptimize(pb.forwardDifferenceJacobian(x)(0, 0));
    s.counters["unknowns"] = pb.unknowns();
}
BENCHMARK(BM_AftJacobianForwardDifference)->Arg(1)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

namespace {
// TM from the disturbed steady state until within 1% of the H = 3 cycle (found once).
struct MarchToCycle {
    double duration = 0;
    CycleMeasures tm;
    Eigen::VectorXd start;
};
const MarchToCycle& marchToAftCycle() {
    static const MarchToCycle r = [] {
        const LcoPoint& p = cycles(3).to;
        AeroelasticTimeSystem sys(plate(), p.state.velocity, p.state.rootAngle);
        const SteadyPoint st = solveSteady(plate(), p.state.velocity, p.state.rootAngle);
        MarchToCycle out;
        out.start = sys.steadyState(st.q);
        out.start[plate().torsionIndex()] += 0.01 * p.state.q.sin[plate().torsionIndex()];
        const double T = 1 / p.frequencyHz, hbAmp = p.tipTwistPeakAmplitude;
        const TimeMarchResult h = timeMarch(sys, out.start, 400 * T);
        if (!h.status.converged) throw std::runtime_error("TM: " + h.status.reason);
        const std::size_t perT = std::size_t(T / (h.time[1] - h.time[0]));
        for (std::size_t end = 4 * perT; end < h.time.size(); end += perT / 2) {
            const std::vector<double> t(h.time.begin(), h.time.begin() + long(end)),
                y(h.tipTwist.begin(), h.tipTwist.begin() + long(end));
            const CycleMeasures c = measureTail(t, y, 3 * T);
            if (std::abs(c.amplitude / hbAmp - 1) < 0.01) {
                out.duration = t.back();
                out.tm = c;
                return out;
            }
        }
        throw std::runtime_error("TM did not reach the AFT cycle within 1% in 400 periods");
    }();
    return r;
}
}  // namespace

static void BM_TimeMarchToAftCycle(benchmark::State& s) {
    const MarchToCycle& mc = marchToAftCycle();
    const LcoPoint& p = cycles(3).to;
    AeroelasticTimeSystem sys(plate(), p.state.velocity, p.state.rootAngle);
    const auto t0 = std::chrono::steady_clock::now();
    for (auto _ : s) benchmark::DoNotOptimize(timeMarch(sys, mc.start, mc.duration).finalState[0]);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    s.counters["periods"] = mc.duration * p.frequencyHz;
    s.counters["amplitude_rel_diff"] = mc.tm.amplitude / p.tipTwistPeakAmplitude - 1;
    s.counters["frequency_rel_diff"] = mc.tm.frequencyHz / p.frequencyHz - 1;
    if (gAft3Seconds > 0 && s.iterations() > 0)
        s.counters["ratio_to_hb3"] = wall / double(s.iterations()) / gAft3Seconds;
}
BENCHMARK(BM_TimeMarchToAftCycle)->Unit(benchmark::kMillisecond);
