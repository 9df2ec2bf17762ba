#include "core/aeroelastic/LcoOnsetStart.h"

#include "core/common/Error.h"

#include <cmath>
#include <complex>
#include <sstream>

namespace flutter::aeroelastic {

namespace {
std::string num(double v) {
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
}
}  // namespace

OnsetStart lcoAtSteadyOnset(const AeroelasticModel& m, AmplitudeParameter par, double th,
                            double amp, const UgResult& ug0,
                            const numerics::NewtonOptions& newton) {
    requireFinite("amplitude", amp);
    if (amp == 0) throw InputError("amplitude", "0", "the limit-cycle amplitude must be non-zero");
    OnsetStart res;
    const double ref = ug0.divergenceVelocity
                           ? *ug0.divergenceVelocity
                           : (ug0.flutter.empty() ? 20.0 : ug0.flutter.front().velocity);
    // Coarse sweep (0.05 ref) to the first unstable point, then the bracket again at 0.01 ref,
    // continued from the last stable coarse point's steady solution.
    std::vector<double> vs;
    for (double r = 0.3; r <= 1.8 + 1e-9; r += 0.05) vs.push_back(r * ref);
    res.onset = steadyInstabilityOnset(m, th, vs, true);
    if (res.onset.found && res.onset.points.size() >= 2) {
        const SteadyStabilityPoint& a = res.onset.points[res.onset.points.size() - 2];
        const double u1 = res.onset.points.back().velocity;
        std::vector<double> fine;
        for (double u = a.velocity; u <= u1 + 1e-9 * ref; u += 0.01 * ref) fine.push_back(u);
        const SteadyOnset f = steadyInstabilityOnset(m, th, fine, true, a.steady.q);
        if (f.found) res.onset = f;
    }
    if (!res.onset
             .found) {  // the coarse sweep can miss a narrow onset (steady solve failing near U_D)
        vs.clear();
        for (double r = 0.3; r <= 1.8 + 1e-9; r += 0.01) vs.push_back(r * ref);
        res.onset = steadyInstabilityOnset(m, th, vs, true);
    }
    const SteadyOnset& on = res.onset;
    if (!on.found || on.mode.size() != m.size()) {
        res.point.status.stop(SolverReason::NoSolution,
                              "the steady branch does not lose stability between 0.3 and 1.8 x " +
                                  num(ref) + " m/s");
        return res;
    }
    const double k1 = 2 * M_PI * on.frequencyHz * m.semiChord() / on.velocity;
    std::vector<Eigen::VectorXcd> shapes{on.mode};
    if (!ug0.flutter.empty()) {
        const HarmonicState u = guessFromUg(m, ug0.flutter.front(), par, amp, 0.0);
        shapes.push_back(u.q.cos.cast<std::complex<double>>() -
                         std::complex<double>(0, 1) * u.q.sin.cast<std::complex<double>>());
    }
    HarmonicBalanceProblem pb(m, par, amp, LcoLine::ConstantRootAngle, th, on.velocity);
    auto solveAt = [&](double a, const HarmonicState& g) {
        pb.setAmplitude(a);
        ++res.attempts;
        return solveLco(pb, g, newton);
    };
    LcoPoint first;
    // 1. direct
    for (const auto& s : shapes) {
        LcoPoint p = solveAt(amp, guessFromShape(m, s, k1, on.velocity, par, amp, th));
        if (p.status.converged) {
            res.point = p;
            res.route = "direct";
            return res;
        }
        if (first.status.reason.empty()) first = p;
    }
    // 2. amplitude homotopy from above
    const double cap =
        par == AmplitudeParameter::TipDeflection ? 0.25 * m.chord() : 5.0 * M_PI / 180;
    for (const auto& s : shapes) {
        for (double a = 2 * std::abs(amp); a <= cap * (1 + 1e-12); a *= 2) {
            const double big = std::copysign(a, amp);
            LcoPoint p = solveAt(big, guessFromShape(m, s, k1, on.velocity, par, big, th));
            if (!p.status.converged) continue;
            // continue down to the requested amplitude
            double cur = big, ratio = 2;
            while (p.status.converged && std::abs(cur) > std::abs(amp)) {
                const double next = std::abs(cur) / ratio > std::abs(amp) ? cur / ratio : amp;
                LcoPoint q = solveAt(next, p.state);
                if (q.status.converged) {
                    p = q;
                    cur = next;
                    ratio = std::min(2.0, ratio * ratio);
                } else if (ratio > 1.01) {
                    ratio = std::sqrt(ratio);
                } else {
                    p.status.converged = false;
                }
            }
            if (p.status.converged) {
                res.point = p;
                res.route = "amplitude homotopy from " + num(big) +
                            (par == AmplitudeParameter::TipDeflection ? " m" : " rad");
                return res;
            }
            break;  // the big start converged but the way down did not: try the next route
        }
    }
    // 3. the steady mean on both sides of the break
    for (double d : {0.01, 0.02, 0.04})
        for (double r : {1 + d, 1 - d}) {
            HarmonicState g = guessFromShape(m, shapes.front(), k1, on.velocity * r, par, amp, th);
            g.velocity = on.velocity;
            LcoPoint p = solveAt(amp, g);
            if (p.status.converged) {
                res.point = p;
                res.route = "steady mean at U x " + num(r);
                return res;
            }
        }
    res.point = first;
    return res;
}

}  // namespace flutter::aeroelastic
