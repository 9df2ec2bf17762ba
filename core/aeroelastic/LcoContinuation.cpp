#include "core/aeroelastic/LcoContinuation.h"

#include "core/aeroelastic/LcoOnsetStart.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/common/Error.h"

#include <cmath>

namespace flutter::aeroelastic {

void FlutterBoundaryOptions::validate() const {
    requireFinite("amplitude", amplitude);
    if (amplitude == 0)
        throw InputError("amplitude", "0", "the limit-cycle amplitude must be non-zero");
    requirePositive("min_step", minStep);
    if (!(maxStep >= minStep))
        throw InputError("max_step", InputError::str(maxStep), "must be >= min_step");
    requirePositive("max_relative_velocity_change", maxRelativeVelocityChange);
    newton.validate();
    ug.validate();
}

namespace {
void checkAngles(const std::vector<double>& a) {
    for (double v : a) {
        requireFinite("root_angle", v);
        if (std::abs(v) >= M_PI / 2)
            throw InputError("root_angle_deg", InputError::str(v * 180 / M_PI),
                             "|root angle| must be < 90 deg");
    }
}

FlutterBoundaryPoint boundaryPoint(const LcoPoint& p) {
    return {p.state.rootAngle, p.state.velocity, p.frequencyHz, p.state.k, p};
}

// The physical steady branch at (U, θ_R): the one connected to the wing at rest, reached by
// continuation in velocity from 0.1 U at this root angle (20 steps). Where flutter lies above
// divergence and K22^C stiffens the torsion, the zero-root-angle state is past the pitchfork
// and a step in θ_R from it may land on either stiffened branch; only the one connected to
// rest is what a tunnel run at this root angle sees. Empty when the continuation fails.
Eigen::VectorXd steadyFromRest(const AeroelasticModel& m, double U, double theta) {
    std::vector<double> vs;
    for (int i = 1; i <= 20; ++i) vs.push_back(U * (0.1 + 0.9 * i / 20.0));
    const auto line = steadyOverVelocity(m, theta, vs);
    for (const auto& p : line)
        if (!p.status.converged) return {};
    // Past a pitchfork the continuation can jump to the other stiffened branch when θ_R is tiny:
    // the branch connected to rest keeps the sign of the tip twist it has at low speed.
    if (line.front().tipTwist * line.back().tipTwist < 0) return {};
    return line.back().q;
}

// Whether an HB state's mean is on the physical steady branch: its mean tip twist within 1° or
// 25 % of the branch's (the mean of a 0.05° cycle differs from the steady state by far less).
// The physical mean is continued from `phys` (updated) when given, else found from rest.
bool onPhysicalBranch(const AeroelasticModel& m, const HarmonicState& s, Eigen::VectorXd& phys) {
    SteadyPoint sp;
    if (phys.size() == m.size()) sp = solveSteady(m, s.velocity, s.rootAngle, phys);
    if (!sp.status.converged) {
        const Eigen::VectorXd q = steadyFromRest(m, s.velocity, s.rootAngle);
        if (q.size() != m.size()) return false;  // no steady branch connected to rest at this speed
        sp = solveSteady(m, s.velocity, s.rootAngle, q);
        if (!sp.status.converged) return false;
    }
    phys = sp.q;
    const double twist = m.tipTwistShape().dot(s.q.mean), branch = m.tipTwistShape().dot(sp.q);
    return std::abs(twist - branch) <= std::max(M_PI / 180, 0.25 * std::abs(branch));
}
}  // namespace

FlutterBoundaryResult flutterBoundary(const AeroelasticModel& m, const std::vector<double>& angles,
                                      const FlutterBoundaryOptions& o,
                                      const ProgressCallback& progress) {
    o.validate();
    checkAngles(angles);
    FlutterBoundaryResult res;
    res.ug = analyzeUg(m, o.ug);
    if (res.ug.flutter.empty()) {
        res.status.stop(SolverReason::NoSolution,
                        "no U-g flutter point at zero root angle to start from");
        return res;
    }
    const FlutterPoint& f0 = res.ug.flutter.front();
    HarmonicBalanceProblem pb(m, o.parameter, o.amplitude, LcoLine::ConstantRootAngle, 0.0,
                              f0.velocity);
    LcoPoint cur = solveLco(pb, guessFromUg(m, f0, o.parameter, o.amplitude, 0.0), o.newton);
    int iters = cur.status.iterations;
    if (!cur.status.converged) {
        res.status = cur.status;
        res.status.stop(cur.status.code, "zero root angle start: " + cur.status.reason);
        return res;
    }
    // A cold start at root angle th1 (pb's fixed value set to it): the U-g point with the mean of
    // the steady branch connected to rest, then (model.md §9) the onset where the system
    // linearised about the steady branch loses stability, with its speed, frequency and the
    // steady mean there, the U-g flutter vector and the onset's eigenvector as shapes.
    auto coldStart = [&](double th1) {
        HarmonicState guess = guessFromUg(m, f0, o.parameter, o.amplitude, th1);
        if (const Eigen::VectorXd q = steadyFromRest(m, f0.velocity, th1); q.size() == m.size())
            guess.q.mean = q;
        LcoPoint cold = solveLco(pb, guess, o.newton);
        iters += cold.status.iterations;
        if (cold.status.converged) return cold;
        std::vector<double> vs;
        for (double r = 0.3; r <= 1.5 + 1e-9; r += 0.02) vs.push_back(r * f0.velocity);
        const SteadyOnset on = steadyInstabilityOnset(m, th1, vs);
        if (on.found && on.frequencyHz > 0 && on.mode.size() == m.size()) {
            const double k1 = 2 * M_PI * on.frequencyHz * m.semiChord() / on.velocity;
            const HarmonicState u = guessFromUg(m, f0, o.parameter, o.amplitude, 0.0);
            const Eigen::VectorXcd ugShape =
                u.q.cos.cast<std::complex<double>>() -
                std::complex<double>(0, 1) * u.q.sin.cast<std::complex<double>>();
            for (const Eigen::VectorXcd* shape : {&ugShape, &on.mode}) {
                cold = solveLco(
                    pb, guessFromShape(m, *shape, k1, on.velocity, o.parameter, o.amplitude, th1),
                    o.newton);
                iters += cold.status.iterations;
                if (cold.status.converged) break;
            }
        }
        return cold;
    };
    double theta = 0;
    Eigen::VectorXd phys;  // the physical steady mean of the last accepted point (empty at 0°)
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
            Eigen::VectorXd physTrial = phys;
            if (trial.status.converged && !onPhysicalBranch(m, trial.state, physTrial)) {
                trial.status.converged = false;
                trial.status.reason =
                    physTrial.size() == m.size()
                        ? "the mean left the steady branch connected to rest (tip twist " +
                              InputError::str(m.tipTwistShape().dot(trial.state.q.mean) * 180 /
                                              M_PI) +
                              " deg against " +
                              InputError::str(m.tipTwistShape().dot(physTrial) * 180 / M_PI) +
                              " deg)"
                        : "no steady branch connected to rest at " +
                              InputError::str(trial.state.velocity) +
                              " m/s to check the mean against (the wing diverges statically on the "
                              "way there, or the "
                              "branch is ill-defined this close to zero root angle)";
            }
            if (trial.status.converged && (small || step <= o.minStep * (1 + 1e-9))) {
                phys = physTrial;
                theta += dir * step;
                cur = trial;
                h = std::min(o.maxStep, 2 * h);
            } else if (step > o.minStep * (1 + 1e-9)) {
                h = std::max(o.minStep, step / 2);
            } else {
                // Restart from the U-g point with the steady (stalled) deflection at this
                // root angle as the mean: where flutter lies above divergence ([0_2/90]s wing)
                // the mean jumps to the stalled static branch as soon as θ_R ≠ 0 and the path
                // from zero root angle is not continuous. Tried at the next root angle, then at
                // the target itself (near θ_R = 0 past divergence the branch connected to rest
                // is ill-defined: the imperfection is too small to choose it).
                bool restarted = false;
                for (const double th1 : {theta + dir * step, target}) {
                    pb.setFixedValue(th1);
                    LcoPoint cold = coldStart(th1);
                    Eigen::VectorXd physCold;
                    if (cold.status.converged && !onPhysicalBranch(m, cold.state, physCold))
                        cold.status.converged = false;
                    if (cold.status.converged) flagFarBranch(cold, res.ug);
                    if (cold.status.converged && !cold.farBranch) {
                        theta = th1;
                        phys = physCold;
                        cur = cold;
                        h = o.minStep;
                        restarted = true;
                        break;
                    }
                    if (std::abs(target - th1) < 1e-12) break;
                }
                if (restarted) continue;
                res.status.iterations = iters;
                res.status.residualNorm = trial.status.residualNorm;
                res.status.stop(SolverReason::Partial, "continuation stopped at root angle " +
                                                           InputError::str(theta * 180 / M_PI) +
                                                           " deg: " + trial.status.reason);
                return res;
            }
        }
        flagFarBranch(cur, res.ug);
        res.points.push_back(boundaryPoint(cur));
        if (progress && !progress(double(i + 1) / angles.size(), "flutter boundary"))
            throw Cancelled();
    }
    res.status.converged = true;
    res.status.iterations = iters;
    res.status.residualNorm = cur.status.residualNorm;
    res.status.stop(SolverReason::Converged, "converged");
    return res;
}

std::vector<LcoPoint> lcoOverAmplitude(const AeroelasticModel& m, AmplitudeParameter par,
                                       LcoLine line, double fixed, const std::vector<double>& amps,
                                       const HarmonicState& start,
                                       const numerics::NewtonOptions& newton,
                                       const ProgressCallback& progress) {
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
        if (progress && !progress(double(i + 1) / amps.size(), "limit-cycle continuation"))
            throw Cancelled();
    }
    return out;
}

LcoLineResult lcoLine(const AeroelasticModel& m, AmplitudeParameter par, LcoLine line, double fixed,
                      const std::vector<double>& amps, const FlutterBoundaryOptions& o0,
                      const ProgressCallback& progress) {
    if (amps.empty()) throw InputError("amplitudes", "(empty)", "need at least one amplitude");
    for (double a : amps)
        if (a == 0 || !std::isfinite(a))
            throw InputError("amplitude", InputError::str(a), "must be finite and non-zero");
    FlutterBoundaryOptions o = o0;
    o.parameter = par;
    o.amplitude = amps.front();
    LcoLineResult res;
    HarmonicState start;
    if (line == LcoLine::ConstantRootAngle && o.start == LcoStart::SteadyOnset) {
        checkAngles({fixed});
        const OnsetStart os =
            lcoAtSteadyOnset(m, par, fixed, amps.front(), analyzeUg(m, o.ug), o.newton);
        if (!os.point.status.converged) {
            res.status = os.point.status;
            res.status.stop(os.onset.found ? os.point.status.code : SolverReason::NoSolution,
                            os.onset.found
                                ? "start at the steady-branch onset: " + os.point.status.reason
                                : os.point.status.reason);
            return res;
        }
        res.start =
            "steady-branch onset at " + InputError::str(os.onset.velocity) + " m/s, " + os.route;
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
                start.rootAngle =
                    pts[i - 1].rootAngle + t * (pts[i].rootAngle - pts[i - 1].rootAngle);
                start.velocity = fixed;
                found = true;
                res.start = "flutter boundary crossing " + InputError::str(fixed) + " m/s";
            }
        }
        if (!found) {
            res.status.stop(SolverReason::NoSolution,
                            "the flutter boundary does not pass " + InputError::str(fixed) +
                                " m/s between 0 and the last continued root angle (" +
                                fb.status.reason + ")");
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
    res.status.stop(all ? SolverReason::Converged : SolverReason::Partial,
                    all ? "converged" : "some points did not converge (see each point)");
    return res;
}

}  // namespace flutter::aeroelastic
