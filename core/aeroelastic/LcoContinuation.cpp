#include "core/aeroelastic/LcoContinuation.h"

#include "core/aeroelastic/LcoOnsetStart.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>

namespace flutter::aeroelastic {

std::vector<LcoPoint> lcoOverAmplitude(const AeroelasticModel& m, AmplitudeParameter par,
                                       LcoLine line, double fixed, const std::vector<double>& amps,
                                       const HarmonicState& start,
                                       const numerics::NewtonOptions& newton,
                                       const ProgressCallback& progress, const HbSettings& hb) {
    if (amps.empty()) throw InputError("amplitudes", "(empty)", "need at least one amplitude");
    const double uRef = start.velocity > 0 ? start.velocity : 1.0;
    HarmonicBalanceProblem pb(m, par, amps.front(), line, fixed, uRef, hb);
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

namespace {
// The first point of a constant-root-angle line at the steady-branch onset (LcoOnsetStart.h).
bool startAtOnset(const AeroelasticModel& m, AmplitudeParameter par, double theta,
                  const FlutterBoundaryOptions& o, LcoLineResult& res, HarmonicState& start) {
    requireRootAngles({theta});
    const OnsetStart os =
        lcoAtSteadyOnset(m, par, theta, o.amplitude, analyzeUg(m, o.ug), o.newton, o.hb);
    if (!os.point.status.converged) {
        res.status = os.point.status;
        res.status.stop(os.onset.found ? os.point.status.code : SolverReason::NoSolution,
                        os.onset.found
                            ? "start at the steady-branch onset: " + os.point.status.reason
                            : os.point.status.reason);
        return false;
    }
    res.start =
        "steady-branch onset at " + InputError::str(os.onset.velocity) + " m/s, " + os.route;
    start = os.point.state;
    return true;
}

// The first point of a constant-root-angle line on the flutter boundary continued to θ_R.
bool startOnBoundary(const AeroelasticModel& m, double theta, const FlutterBoundaryOptions& o,
                     LcoLineResult& res, HarmonicState& start) {
    requireRootAngles({theta});
    const FlutterBoundaryResult fb = flutterBoundary(m, {theta}, o);
    if (!fb.status.converged) {
        res.status = fb.status;
        return false;
    }
    start = fb.points.back().lco.state;
    res.start = "flutter boundary continued from the zero-root-angle U-g point";
    return true;
}

// The first point of a constant-velocity line where the boundary (continued over 0–80° in 1°
// steps) passes U, the root angle interpolated linearly between boundary points.
bool startOnBoundaryCrossing(const AeroelasticModel& m, double U, const FlutterBoundaryOptions& o,
                             LcoLineResult& res, HarmonicState& start) {
    requirePositive("velocity_mps", U);
    std::vector<double> angles;
    for (int i = 0; i <= 80; ++i) angles.push_back(units::degToRad(i * 1.0));
    const FlutterBoundaryResult fb = flutterBoundary(m, angles, o);
    const auto& pts = fb.points;
    for (size_t i = 1; i < pts.size(); ++i) {
        const double a = pts[i - 1].velocity - U, b = pts[i].velocity - U;
        if (a * b <= 0) {
            const double t = a / (a - b);
            const auto& P = t < 0.5 ? pts[i - 1] : pts[i];
            start = P.lco.state;
            start.rootAngle = pts[i - 1].rootAngle + t * (pts[i].rootAngle - pts[i - 1].rootAngle);
            start.velocity = U;
            res.start = "flutter boundary crossing " + InputError::str(U) + " m/s";
            return true;
        }
    }
    res.status.stop(SolverReason::NoSolution,
                    "the flutter boundary does not pass " + InputError::str(U) +
                        " m/s between 0 and the last continued root angle (" + fb.status.reason +
                        ")");
    return false;
}
}  // namespace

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
    const bool started =
        line == LcoLine::ConstantVelocity  ? startOnBoundaryCrossing(m, fixed, o, res, start)
        : o.start == LcoStart::SteadyOnset ? startAtOnset(m, par, fixed, o, res, start)
                                           : startOnBoundary(m, fixed, o, res, start);
    if (!started) return res;
    res.points = lcoOverAmplitude(m, par, line, fixed, amps, start, o.newton, progress, o.hb);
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
