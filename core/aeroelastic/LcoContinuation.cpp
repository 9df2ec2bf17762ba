#include "core/aeroelastic/LcoContinuation.h"

#include "core/aeroelastic/LcoOnsetStart.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/common/Error.h"

#include <cmath>

namespace flutter::aeroelastic {

void FlutterBoundaryOptions::validate() const {
    requireFinite("amplitude", amplitude);
    if (amplitude == 0) throw InputError("amplitude", "0", "the limit-cycle amplitude must be non-zero");
    requirePositive("min_step", minStep);
    if (!(maxStep >= minStep)) throw InputError("max_step", InputError::str(maxStep), "must be >= min_step");
    requirePositive("max_relative_velocity_change", maxRelativeVelocityChange);
    newton.validate();
    ug.validate();
}

namespace {
void checkAngles(const std::vector<double>& a) {
    for (double v : a) {
        requireFinite("root_angle", v);
        if (std::abs(v) >= M_PI / 2) throw InputError("root_angle_deg", InputError::str(v * 180 / M_PI), "|root angle| must be < 90 deg");
    }
}

FlutterBoundaryPoint boundaryPoint(const LcoPoint& p) {
    return {p.state.rootAngle, p.state.velocity, p.frequencyHz, p.state.k, p};
}
}  // namespace

FlutterBoundaryResult flutterBoundary(const AeroelasticModel& m, const std::vector<double>& angles,
                                      const FlutterBoundaryOptions& o, const ProgressCallback& progress) {
    o.validate();
    checkAngles(angles);
    FlutterBoundaryResult res;
    res.ug = analyzeUg(m, o.ug);
    if (res.ug.flutter.empty()) {
        res.status.reason = "no U-g flutter point at zero root angle to start from";
        return res;
    }
    const FlutterPoint& f0 = res.ug.flutter.front();
    HarmonicBalanceProblem pb(m, o.parameter, o.amplitude, LcoLine::ConstantRootAngle, 0.0, f0.velocity);
    LcoPoint cur = solveLco(pb, guessFromUg(m, f0, o.parameter, o.amplitude, 0.0), o.newton);
    int iters = cur.status.iterations;
    if (!cur.status.converged) {
        res.status = cur.status;
        res.status.reason = "zero root angle start: " + cur.status.reason;
        return res;
    }
    double theta = 0;
    for (size_t i = 0; i < angles.size(); ++i) {
        const double target = angles[i];
        double h = o.maxStep;
        while (std::abs(target - theta) > 1e-12) {
            const double dir = target > theta ? 1 : -1;
            const double step = std::min(h, std::abs(target - theta));
            pb.setFixedValue(theta + dir * step);
            HarmonicState g = cur.state;
            g.rootAngle = theta + dir * step;
            LcoPoint trial = solveLco(pb, g, o.newton);
            iters += trial.status.iterations;
            const bool small = std::abs(trial.state.velocity - cur.state.velocity) <=
                               o.maxRelativeVelocityChange * cur.state.velocity;
            if (trial.status.converged && (small || step <= o.minStep * (1 + 1e-9))) {
                theta += dir * step;
                cur = trial;
                h = std::min(o.maxStep, 2 * h);
            } else if (step > o.minStep * (1 + 1e-9)) {
                h = std::max(o.minStep, step / 2);
            } else {
                // Restart from the U-g point with the steady (stalled) deflection at this
                // root angle as the mean: where flutter lies above divergence ([0_2/90]s wing)
                // the mean jumps to the stalled static branch as soon as θ_R ≠ 0 and the path
                // from zero root angle is not continuous.
                const double th1 = theta + dir * step;
                LcoPoint cold = solveLco(pb, guessFromUg(m, f0, o.parameter, o.amplitude, th1), o.newton);
                iters += cold.status.iterations;
                if (!cold.status.converged) {
                    // Second try (model.md §9): start at the onset where the system linearised
                    // about the steady branch loses stability, with its speed, frequency and
                    // the steady mean there, the U-g flutter vector as the shape.
                    std::vector<double> vs;
                    for (double r = 0.3; r <= 1.5 + 1e-9; r += 0.02) vs.push_back(r * f0.velocity);
                    const SteadyOnset on = steadyInstabilityOnset(m, th1, vs);
                    if (on.found && on.frequencyHz > 0 && on.mode.size() == m.size()) {
                        const double k1 = 2 * M_PI * on.frequencyHz * m.semiChord() / on.velocity;
                        // Shape from the U-g flutter vector first, then the onset's own eigenvector.
                        const Eigen::VectorXcd ugShape = [&] {
                            const HarmonicState u = guessFromUg(m, f0, o.parameter, o.amplitude, 0.0);
                            return Eigen::VectorXcd(u.q.cos.cast<std::complex<double>>() -
                                                    std::complex<double>(0, 1) * u.q.sin.cast<std::complex<double>>());
                        }();
                        for (const Eigen::VectorXcd* shape : {&ugShape, &on.mode}) {
                            cold = solveLco(pb, guessFromShape(m, *shape, k1, on.velocity, o.parameter, o.amplitude, th1), o.newton);
                            iters += cold.status.iterations;
                            if (cold.status.converged) break;
                        }
                    }
                }
                if (cold.status.converged) {
                    flagFarBranch(cold, res.ug);
                    if (!cold.farBranch) {
                        theta = th1;
                        cur = cold;
                        h = o.minStep;
                        continue;
                    }
                }
                res.status.iterations = iters;
                res.status.residualNorm = trial.status.residualNorm;
                res.status.reason = "continuation stopped at root angle " + InputError::str(theta * 180 / M_PI) +
                                    " deg: " + trial.status.reason;
                return res;
            }
        }
        flagFarBranch(cur, res.ug);
        res.points.push_back(boundaryPoint(cur));
        if (progress && !progress(double(i + 1) / angles.size(), "flutter boundary")) throw Cancelled();
    }
    res.status.converged = true;
    res.status.iterations = iters;
    res.status.residualNorm = cur.status.residualNorm;
    res.status.reason = "converged";
    return res;
}

std::vector<LcoPoint> lcoOverAmplitude(const AeroelasticModel& m, AmplitudeParameter par, LcoLine line, double fixed,
                                       const std::vector<double>& amps, const HarmonicState& start,
                                       const NewtonOptions& newton, const ProgressCallback& progress) {
    if (amps.empty()) throw InputError("amplitudes", "(empty)", "need at least one amplitude");
    const double uRef = start.velocity > 0 ? start.velocity : 1.0;
    HarmonicBalanceProblem pb(m, par, amps.front(), line, fixed, uRef);
    std::vector<LcoPoint> out;
    HarmonicState guess = start;
    for (size_t i = 0; i < amps.size(); ++i) {
        pb.setAmplitude(amps[i]);
        LcoPoint p = solveLco(pb, guess, newton);
        if (p.status.converged) guess = p.state;
        out.push_back(p);
        if (progress && !progress(double(i + 1) / amps.size(), "limit-cycle continuation")) throw Cancelled();
    }
    return out;
}

LcoLineResult lcoLine(const AeroelasticModel& m, AmplitudeParameter par, LcoLine line, double fixed,
                      const std::vector<double>& amps, const FlutterBoundaryOptions& o0, const ProgressCallback& progress) {
    if (amps.empty()) throw InputError("amplitudes", "(empty)", "need at least one amplitude");
    for (double a : amps)
        if (a == 0 || !std::isfinite(a)) throw InputError("amplitude", InputError::str(a), "must be finite and non-zero");
    FlutterBoundaryOptions o = o0;
    o.parameter = par;
    o.amplitude = amps.front();
    LcoLineResult res;
    HarmonicState start;
    if (line == LcoLine::ConstantRootAngle && o.start == LcoStart::SteadyOnset) {
        checkAngles({fixed});
        const OnsetStart os = lcoAtSteadyOnset(m, par, fixed, amps.front(), analyzeUg(m, o.ug), o.newton);
        if (!os.point.status.converged) {
            res.status = os.point.status;
            res.status.reason = os.onset.found ? "start at the steady-branch onset: " + os.point.status.reason
                                               : os.point.status.reason;
            return res;
        }
        res.start = "steady-branch onset at " + InputError::str(os.onset.velocity) + " m/s, " + os.route;
        start = os.point.state;
    } else if (line == LcoLine::ConstantRootAngle) {
        checkAngles({fixed});
        const FlutterBoundaryResult fb = flutterBoundary(m, {fixed}, o);
        if (!fb.status.converged) {
            res.status = fb.status;
            return res;
        }
        start = fb.points.back().lco.state;
        res.start = "flutter boundary continued from the zero-root-angle U-g point";
    } else {
        requirePositive("velocity_mps", fixed);
        std::vector<double> angles;
        for (int i = 0; i <= 80; ++i) angles.push_back(i * 1.0 * M_PI / 180);
        const FlutterBoundaryResult fb = flutterBoundary(m, angles, o);
        const auto& pts = fb.points;
        bool found = false;
        for (size_t i = 1; i < pts.size() && !found; ++i) {
            const double a = pts[i - 1].velocity - fixed, b = pts[i].velocity - fixed;
            if (a * b <= 0) {
                const double t = a / (a - b);
                const auto& P = t < 0.5 ? pts[i - 1] : pts[i];
                start = P.lco.state;
                start.rootAngle = pts[i - 1].rootAngle + t * (pts[i].rootAngle - pts[i - 1].rootAngle);
                start.velocity = fixed;
                found = true;
                res.start = "flutter boundary crossing " + InputError::str(fixed) + " m/s";
            }
        }
        if (!found) {
            res.status.reason = "the flutter boundary does not pass " + InputError::str(fixed) +
                                " m/s between 0 and the last continued root angle (" + fb.status.reason + ")";
            return res;
        }
    }
    res.points = lcoOverAmplitude(m, par, line, fixed, amps, start, o.newton, progress);
    const UgResult ug = analyzeUg(m, o.ug);
    bool all = true;
    for (auto& p : res.points) {
        flagFarBranch(p, ug);
        all = all && p.status.converged;
    }
    res.status.converged = all;
    res.status.reason = all ? "converged" : "some points did not converge (see each point)";
    return res;
}

}  // namespace flutter::aeroelastic
