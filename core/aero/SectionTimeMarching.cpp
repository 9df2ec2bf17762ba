#include "core/aero/SectionTimeMarching.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace flutter::aero {

using units::kPi;
namespace {
void check(const OneraStationModel& m) {
    if (!m.curves || !m.onera)
        throw InputError("model", "null", "curves and ONERA coefficients are required");
}
double sigmaOf(const OneraStationModel& m, Coefficient z) {
    return z == Coefficient::Lift ? m.onera->sigmaLift(m.curves->lift.a0()) : m.onera->moment.sigma;
}
}  // namespace

OneraState oneraStateDerivative(const OneraState& x, const StationKinematics& q,
                                const OneraStationModel& m) {
    OneraState dx;
    const StaticCurve* curve[2] = {&m.curves->lift, &m.curves->moment};
    const double dCL = m.stall ? m.curves->lift.stallDeviation(q.alpha) : 0.0;
    const double dclForState = m.mode == StallCoefficients::Frozen ? m.frozenDCL : dCL;
    for (int zi = 0; zi < 2; ++zi) {
        const Coefficient z = zi == 0 ? Coefficient::Lift : Coefficient::Moment;
        const OneraLinear& L = m.onera->linear(z);
        const double a0 = curve[zi]->a0(), sigma = sigmaOf(m, z);
        const int g = zi == 0 ? kClGamma : kCmGamma, c2 = zi == 0 ? kCl2 : kCm2;
        dx[g] = -L.lambda * x[g] + L.lambda * (a0 * q.alpha + sigma * q.thetaDot) +
                L.alpha * (a0 * q.alphaDot + sigma * q.thetaDDot);
        dx[c2] = x[c2 + 1];
        if (m.stall) {
            const StallState st = m.onera->stallState(dclForState, m.reynolds, z);
            const double d = zi == 0 ? dCL : curve[zi]->stallDeviation(q.alpha);
            const double dd = curve[zi]->stallDeviationDerivative(q.alpha) * q.alphaDot;
            dx[c2 + 1] = -st.a * x[c2 + 1] - st.r * x[c2] - st.r * (d + st.e * dd);
        } else {
            dx[c2 + 1] = 0.0;
        }
    }
    return dx;
}

StationForces oneraForces(const OneraState& x, const StationKinematics& q,
                          const OneraStationModel& m) {
    StationForces f;
    const auto& L = m.onera->lift;
    const auto& M = m.onera->moment;
    f.clApparent = L.s * q.alphaDot + L.kv * q.thetaDDot;
    f.cmApparent = M.s * q.alphaDot + M.kv * q.thetaDDot;
    f.cl = f.clApparent + x[kClGamma] + (m.stall ? x[kCl2] : 0.0);
    f.cm = f.cmApparent + x[kCmGamma] + (m.stall ? x[kCm2] : 0.0);
    return f;
}

OneraState oneraSteadyState(double alpha, const OneraStationModel& m) {
    check(m);
    OneraState x = OneraState::Zero();
    const auto& L = m.onera->lift;
    const auto& M = m.onera->moment;
    x[kClGamma] = (L.lambda == 0 ? L.alpha : 1.0) * m.curves->lift.a0() * alpha;
    x[kCmGamma] = (M.lambda == 0 ? M.alpha : 1.0) * m.curves->moment.a0() * alpha;
    if (m.stall) {
        x[kCl2] = -m.curves->lift.stallDeviation(alpha);
        x[kCm2] = -m.curves->moment.stallDeviation(alpha);
    }
    return x;
}

MotionFunction harmonicMotion(const SectionMotion& m, double k) {
    return [m, k](double t) {
        const double s = std::sin(k * t), c = std::cos(k * t);
        MotionSample x;
        x.theta = m.theta0 + m.thetaS * s + m.thetaC * c;
        x.thetaDot = k * (m.thetaS * c - m.thetaC * s);
        x.thetaDDot = -k * k * (m.thetaS * s + m.thetaC * c);
        x.h = m.h0 + m.hS * s + m.hC * c;
        x.hDot = k * (m.hS * c - m.hC * s);
        x.hDDot = -k * k * (m.hS * s + m.hC * c);
        return x;
    };
}

TimeHistory marchSection(const MotionFunction& motion, double tauEnd, double h,
                         const OneraStationModel& m, const OneraState* initial) {
    check(m);
    requirePositive("step", h);
    if (!(tauEnd >= 0) || !std::isfinite(tauEnd))
        throw InputError("tau_end", InputError::str(tauEnd), "must be finite and >= 0");
    std::vector<double> breaks;
    if (m.stall)
        for (const StaticCurve* c : {&m.curves->lift, &m.curves->moment})
            for (const auto& r : c->regions()) {
                breaks.push_back(r.start);
                breaks.push_back(-r.start);
            }
    auto alphaAt = [&](double t) { return motion(t).kinematics().alpha; };
    auto f = [&](double t, const OneraState& x) {
        return oneraStateDerivative(x, motion(t).kinematics(), m);
    };
    // Stage times are clamped to [tmin, tmax]: at a break the forcing is discontinuous and
    // each sub-step must see the one-sided values of its own side (the bisection bracket).
    auto rk4 = [&](double t, double dt, OneraState& x, double tmin, double tmax) {
        auto g = [&](double tt, const OneraState& y) { return f(std::clamp(tt, tmin, tmax), y); };
        const OneraState k1 = g(t, x);
        const OneraState k2 = g(t + dt / 2, x + dt / 2 * k1);
        const OneraState k3 = g(t + dt / 2, x + dt / 2 * k2);
        const OneraState k4 = g(t + dt, x + dt * k3);
        x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    };
    TimeHistory out;
    OneraState x = initial ? *initial : oneraSteadyState(alphaAt(0), m);
    if (!initial) {
        // With λ = 0 the lag equation integrates α_z(a0 α' + σ θ''): start it on
        // α_z(a0 α + σ θ') so that no constant offset remains (λ > 0 transients decay).
        const auto q0 = motion(0).kinematics();
        if (m.onera->lift.lambda == 0)
            x[kClGamma] += m.onera->lift.alpha * sigmaOf(m, Coefficient::Lift) * q0.thetaDot;
        if (m.onera->moment.lambda == 0)
            x[kCmGamma] += m.onera->moment.alpha * m.onera->moment.sigma * q0.thetaDot;
    }
    auto record = [&](double t) {
        const auto q = motion(t).kinematics();
        const auto F = oneraForces(x, q, m);
        out.tau.push_back(t);
        out.alpha.push_back(q.alpha);
        out.cl.push_back(F.cl);
        out.cm.push_back(F.cm);
    };
    record(0);
    const long n = long(std::ceil(tauEnd / h - 1e-9));
    std::vector<std::array<double, 3>> cuts;  // {lo, mid, hi} bracket of each crossing
    for (long i = 0; i < n; ++i) {
        const double t0 = i * h, t1 = std::min(tauEnd, (i + 1) * h);
        const double a0 = alphaAt(t0), a1 = alphaAt(t1);
        cuts.clear();
        for (double b : breaks) {
            if ((a0 - b) * (a1 - b) >= 0) continue;
            double lo = t0, hi = t1;
            const bool rising = a1 > a0;
            for (int it = 0; it < 60 && hi - lo > 1e-15 * (1 + std::abs(t1)); ++it) {
                const double mid = 0.5 * (lo + hi);
                ((alphaAt(mid) < b) == rising ? lo : hi) = mid;
            }
            cuts.push_back({lo, 0.5 * (lo + hi), hi});
        }
        std::sort(cuts.begin(), cuts.end());
        double t = t0, tmin = t0;
        for (const auto& c : cuts) {
            if (c[1] > t) rk4(t, c[1] - t, x, tmin, c[0]);
            t = std::max(t, c[1]);
            tmin = c[2];
        }
        rk4(t, t1 - t, x, tmin, t1);
        record(t1);
    }
    out.finalState = x;
    return out;
}

Harmonics harmonicsOfCycle(const std::vector<double>& y) {
    Harmonics hm;
    const double n = double(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double p = 2 * kPi * double(i) / n;
        hm.mean += y[i] / n;
        hm.s += 2 * y[i] * std::sin(p) / n;
        hm.c += 2 * y[i] * std::cos(p) / n;
        hm.s2 += 2 * y[i] * std::sin(2 * p) / n;
        hm.c2 += 2 * y[i] * std::cos(2 * p) / n;
    }
    return hm;
}

LoopMarchResult marchHarmonicLoop(const SectionMotion& motion, double k, const OneraStationModel& m,
                                  const LoopMarchOptions& opt) {
    requirePositive("k", k);
    if (opt.stepsPerCycle < 8)
        throw InputError("steps_per_cycle", std::to_string(opt.stepsPerCycle), "must be >= 8");
    if (opt.cycles < 1) throw InputError("cycles", std::to_string(opt.cycles), "must be >= 1");
    const double period = 2 * kPi / k;
    const int N = opt.stepsPerCycle;
    const auto th = marchSection(harmonicMotion(motion, k), period * opt.cycles, period / N, m);
    LoopMarchResult r;
    const std::size_t start = th.tau.size() - 1 - std::size_t(N);
    for (std::size_t i = start; i < start + std::size_t(N); ++i) {
        r.loop.alpha.push_back(th.alpha[i]);
        r.loop.cl.push_back(th.cl[i]);
        r.loop.cm.push_back(th.cm[i]);
    }
    r.lift = harmonicsOfCycle(r.loop.cl);
    r.moment = harmonicsOfCycle(r.loop.cm);
    return r;
}

}  // namespace flutter::aero
