#include "core/aeroelastic/FlutterBoundary.h"

#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/LcoOnsetStart.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <optional>
#include <string>

namespace flutter::aeroelastic {

void FlutterBoundaryOptions::validate() const {
    hb.validate();
    requireFinite("amplitude", amplitude);
    if (amplitude == 0)
        throw InputError("amplitude", "0", "the limit-cycle amplitude must be non-zero");
    requirePositive("min_step", minStep);
    if (!(maxStep >= minStep))
        throw InputError("max_step", InputError::str(maxStep), "must be >= min_step");
    requirePositive("max_relative_velocity_change", maxRelativeVelocityChange);
    requirePositive("max_restart_velocity_change", maxRestartVelocityChange);
    newton.validate();
    ug.validate();
}

void requireRootAngles(const std::vector<double>& a) {
    for (double v : a) {
        requireFinite("root_angle", v);
        if (std::abs(v) >= units::kPi / 2)
            throw InputError("root_angle_deg", InputError::str(units::radToDeg(v)),
                             "|root angle| must be < 90 deg");
    }
}

namespace {
FlutterBoundaryPoint boundaryPoint(const LcoPoint& p) {
    return {p.state.rootAngle, p.state.velocity, p.frequencyHz, p.state.k, p};
}

// The physical steady branch at (U, θ_R): the one connected to the wing at rest, reached by
// continuation in velocity from 0.1 U at this root angle (steps of U/20, halved to U/2560 where
// Newton fails, the tip twist moves by more than 1° in a step or changes sign). Where flutter
// lies above divergence and K22^C stiffens the torsion, the zero-root-angle state is past the
// pitchfork and a step in θ_R from it may land on either stiffened branch; only the one
// connected to rest is what a tunnel run at this root angle sees. Close to θ_R = 0 past
// divergence the branch bends sharply (the small root angle is all that chooses its sign), hence
// the step control. Empty q, with `why` saying where and how the branch was lost, when it fails.
struct RestBranch {
    Eigen::VectorXd q;
    std::string why;
};
RestBranch steadyFromRest(const AeroelasticModel& m, double U, double theta) {
    const double maxStep = 0.045 * U, minStep = U / 2560;
    double u = 0.1 * U, h = maxStep;
    SteadyPoint p = solveSteady(m, u, theta);
    if (!p.status.converged)
        return {{}, "no steady state at " + InputError::str(u) + " m/s: " + p.status.reason};
    const double lowSpeedTwist = p.tipTwist;
    while (u < U) {
        const double next = std::min(U, u + h);
        const SteadyPoint t = solveSteady(m, next, theta, p.q);
        // The branch connected to rest keeps the sign its root angle gives it: a step that
        // changes it (or moves the twist by more than 1°) has jumped to another steady state.
        const bool sameSign = t.tipTwist * lowSpeedTwist >= 0;
        const bool smooth = std::abs(t.tipTwist - p.tipTwist) <= units::degToRad(1.0);
        if (t.status.converged && sameSign && (smooth || h <= minStep)) {
            p = t;
            u = next;
            h = std::min(maxStep, 2 * h);
        } else if (h > minStep) {
            h = std::max(minStep, h / 2);
        } else {
            return {{},
                    "the steady branch connected to rest ends at " + InputError::str(u) +
                        " m/s (tip twist " + InputError::str(units::radToDeg(p.tipTwist)) +
                        " deg; the next " + InputError::str(minStep) + " m/s step: " +
                        (t.status.converged ? "lands on the opposite-sign steady state"
                                            : t.status.reason) +
                        ")"};
        }
    }
    // Past a pitchfork the continuation can jump to the other stiffened branch when θ_R is tiny:
    // the branch connected to rest keeps the sign of the tip twist it has at low speed.
    if (lowSpeedTwist * p.tipTwist < 0)
        return {{},
                "the continuation from rest crossed to the opposite-sign branch (tip twist " +
                    InputError::str(units::radToDeg(lowSpeedTwist)) + " deg at " +
                    InputError::str(0.1 * U) + " m/s, " +
                    InputError::str(units::radToDeg(p.tipTwist)) + " deg at " + InputError::str(U) +
                    " m/s)"};
    return {p.q, ""};
}

// Whether an HB state's mean is on the physical steady branch: its mean tip twist within 1° or
// 25 % of the branch's (the mean of a 0.05° cycle differs from the steady state by far less).
// The physical mean is continued from `phys` (updated) when given, else found from rest; `why`
// (when given) says why no branch connected to rest was found.
bool onPhysicalBranch(const AeroelasticModel& m, const HarmonicState& s, Eigen::VectorXd& phys,
                      std::string* why = nullptr) {
    SteadyPoint sp;
    if (phys.size() == m.size()) sp = solveSteady(m, s.velocity, s.rootAngle, phys);
    if (!sp.status.converged) {
        const RestBranch rest = steadyFromRest(m, s.velocity, s.rootAngle);
        if (rest.q.size() != m.size()) {  // no steady branch connected to rest at this speed
            phys.resize(0);
            if (why) *why = rest.why;
            return false;
        }
        sp = solveSteady(m, s.velocity, s.rootAngle, rest.q);
        if (!sp.status.converged) {
            phys.resize(0);
            if (why) *why = "the steady solve from the continued state: " + sp.status.reason;
            return false;
        }
    }
    phys = sp.q;
    const double twist = m.tipTwistShape().dot(s.q.mean), branch = m.tipTwistShape().dot(sp.q);
    return std::abs(twist - branch) <= std::max(units::degToRad(1.0), 0.25 * std::abs(branch));
}

// The continuation in root angle, one object per call of flutterBoundary: the current cycle,
// the physical steady mean under it and the Newton iterations spent so far.
class BoundaryContinuation {
public:
    BoundaryContinuation(const AeroelasticModel& m, const FlutterBoundaryOptions& o,
                         FlutterBoundaryResult& res)
        : m_(m), o_(o), res_(res) {}

    // The small cycle at zero root angle from the U-g flutter point; false (with res.status
    // saying why) when there is none or it does not converge.
    bool start();
    // Continues from the current root angle to `target`; false (res.status says why) when the
    // continuation stops on the way.
    bool advanceTo(double target);
    const LcoPoint& current() const { return cur_; }
    int iterations() const { return iters_; }

private:
    LcoPoint solve(const HarmonicState& guess) {
        LcoPoint p = solveLco(*pb_, guess, o_.newton);
        iters_ += p.status.iterations;
        return p;
    }
    std::string rejection(LcoPoint& p, Eigen::VectorXd& phys) const;
    bool acceptable(LcoPoint& p, Eigen::VectorXd& phys) {
        const std::string why = rejection(p, phys);
        if (!why.empty() && tried_.find(why) == std::string::npos)
            tried_ += (tried_.empty() ? "" : "; ") + why;
        return why.empty();
    }
    LcoPoint coldStart(double th1, Eigen::VectorXd& phys);
    LcoPoint onsetStart(double th1, LcoPoint cold, Eigen::VectorXd& phys);
    LcoPoint trialStep(double next, bool minimal, Eigen::VectorXd& physTrial);
    LcoPoint robustStep(double next, const Eigen::VectorXd& mean);
    bool restart(double next, double target);
    void stopAt(const LcoPoint& trial);

    const AeroelasticModel& m_;
    const FlutterBoundaryOptions& o_;
    FlutterBoundaryResult& res_;
    std::optional<HarmonicBalanceProblem> pb_;
    FlutterPoint f0_;
    LcoPoint cur_;
    int iters_ = 0;
    double theta_ = 0, h_ = 0;
    Eigen::VectorXd phys_;  // the physical steady mean of the last accepted point (empty at 0°)
    std::string tried_;     // why each start of the last restart was rejected
};

bool BoundaryContinuation::start() {
    res_.ug = analyzeUg(m_, o_.ug);
    if (res_.ug.flutter.empty()) {
        res_.status.stop(SolverReason::NoSolution,
                         "no U-g flutter point at zero root angle to start from");
        return false;
    }
    f0_ = res_.ug.flutter.front();
    pb_.emplace(m_, o_.parameter, o_.amplitude, LcoLine::ConstantRootAngle, 0.0, f0_.velocity,
                o_.hb);
    cur_ = solve(guessFromUg(m_, f0_, o_.parameter, o_.amplitude, 0.0));
    if (!cur_.status.converged) {
        res_.status = cur_.status;
        res_.status.stop(cur_.status.code, "zero root angle start: " + cur_.status.reason);
        return false;
    }
    return true;
}

// A cold start is taken when it converged, its cycle is torsion-like (the continued branch is
// the torsional one: a bending-like cycle found from an onset is that onset's own branch), its
// mean is on the steady branch connected to rest (its physical mean returned in `phys`) and it
// is not on the far low-frequency branch. Empty when it is taken, else why not (in words, with
// the start's root angle and speed).
std::string BoundaryContinuation::rejection(LcoPoint& p, Eigen::VectorXd& phys) const {
    const std::string at = "at " + InputError::str(units::radToDeg(p.state.rootAngle)) +
                           " deg and " + InputError::str(p.state.velocity) + " m/s ";
    if (!p.status.converged) return "Newton stopped " + at + "(" + p.status.reason + ")";
    if (const double share = torsionShare(m_, firstHarmonicPhasor(p.state)); share < 0.5)
        return "a bending-like cycle " + at + "(torsion share " + InputError::str(share) + ")";
    if (!onPhysicalBranch(m_, p.state, phys))
        return "a cycle " + at + "whose mean is off the steady branch connected to rest";
    flagFarBranch(p, res_.ug);
    return p.farBranch ? "a cycle " + at + "on the far low-frequency branch" : "";
}

// A cold start at root angle th1 (the problem's fixed value set to it): the U-g point with the
// mean of the steady branch connected to rest, then the onset start. Not converged unless it
// is acceptable.
LcoPoint BoundaryContinuation::coldStart(double th1, Eigen::VectorXd& phys) {
    HarmonicState guess = guessFromUg(m_, f0_, o_.parameter, o_.amplitude, th1);
    if (const RestBranch rest = steadyFromRest(m_, f0_.velocity, th1); rest.q.size() == m_.size())
        guess.q.mean = rest.q;
    LcoPoint cold = solve(guess);
    if (acceptable(cold, phys)) return cold;
    cold.status.converged = false;
    return onsetStart(th1, cold, phys);
}

// model.md §9: the onset where the system linearised about the steady branch loses stability,
// with its speed, frequency and the steady mean there, the U-g flutter vector and the onset's
// eigenvector as shapes, each kept only when acceptable (from the U-g shape the solve may find
// a cycle about another steady state: past divergence the onset's eigenvector is the one of the
// stiffened branch). When neither direct solve converges to an acceptable cycle and the
// onset is torsion-like, the robust routes of LcoOnsetStart.h from the same onset and mean
// (amplitude homotopy from above, the steady mean either side of a stall break): past divergence
// the mean tip twist of the branch connected to rest sits at the 10° stall break near the onset
// (W-0290 with K22^C: 9.9° at 1°, 10.4° at 0.05°), where the HB residual is kinked in the mean and
// a direct Newton start stops with "no descent" or not depending on digits of the model (K22^C
// = 1.4630e5–1.4642e5 N/m³). Returns `cold` (the failed start) when no onset or shape is
// acceptable.
LcoPoint BoundaryContinuation::onsetStart(double th1, LcoPoint cold, Eigen::VectorXd& phys) {
    std::vector<double> vs;
    for (double r = 0.3; r <= 1.5 + 1e-9; r += 0.02) vs.push_back(r * f0_.velocity);
    const SteadyOnset on = steadyInstabilityOnset(m_, th1, vs);
    if (!(on.found && on.frequencyHz > 0 && on.mode.size() == m_.size())) {
        tried_ += "; no Hopf onset of the steady branch at " +
                  InputError::str(units::radToDeg(th1)) + " deg between 0.3 and 1.5 x " +
                  InputError::str(f0_.velocity) + " m/s";
        return cold;
    }
    const double k1 = units::hzToRadPerS(on.frequencyHz) * m_.semiChord() / on.velocity;
    const HarmonicState u = guessFromUg(m_, f0_, o_.parameter, o_.amplitude, 0.0);
    const Eigen::VectorXcd ugShape = firstHarmonicPhasor(u);
    // The mean: the steady state connected to rest at the onset (guessFromShape's cold steady
    // solve may land on another steady state past divergence).
    const RestBranch rest = steadyFromRest(m_, on.velocity, th1);
    for (const Eigen::VectorXcd* shape : {&ugShape, &on.mode}) {
        HarmonicState g =
            guessFromShape(m_, *shape, k1, on.velocity, o_.parameter, o_.amplitude, th1);
        if (rest.q.size() == m_.size()) g.q.mean = rest.q;
        LcoPoint p = solve(g);
        if (acceptable(p, phys)) return p;
    }
    // A bending-like onset starts its own branch (the stability boundary reports it), not the
    // torsional one continued here.
    if (torsionShare(m_, on.mode) < 0.5) return cold;
    OnsetStart robust =
        lcoFromOnset(m_, o_.parameter, th1, o_.amplitude, on, res_.ug, o_.newton,
                     rest.q.size() == m_.size() ? rest.q : Eigen::VectorXd(), o_.hb);
    iters_ += robust.point.status.iterations;
    if (acceptable(robust.point, phys)) return robust.point;
    return cold;
}

// The routes of LcoOnsetStart.h (direct, amplitude homotopy from above, the steady mean either
// side of a stall break) at root angle `next`, from the current cycle as the "onset" (its speed,
// frequency and first harmonic) with `mean` (the steady state connected to rest there): where the
// mean tip twist sits at the 10° stall break the HB residual is kinked in the mean, and a step
// whose plain Newton stops there ("no descent") converges from a larger swing. Taken only as a
// torsion-like cycle (the continued branch is the torsional one); not converged otherwise.
LcoPoint BoundaryContinuation::robustStep(double next, const Eigen::VectorXd& mean) {
    SteadyOnset from;
    from.found = true;
    from.velocity = cur_.state.velocity;
    from.frequencyHz = cur_.frequencyHz;
    from.mode = firstHarmonicPhasor(cur_.state);
    OnsetStart r =
        lcoFromOnset(m_, o_.parameter, next, o_.amplitude, from, res_.ug, o_.newton, mean, o_.hb);
    iters_ += r.point.status.iterations;
    LcoPoint& p = r.point;
    if (p.status.converged && torsionShare(m_, firstHarmonicPhasor(p.state)) < 0.5)
        p.status.converged = false;
    return p;
}

// One step to root angle `next` from the current cycle; when Newton fails from it, once more
// with the steady state connected to rest at the new angle as the mean (near divergence a small
// step in θ_R moves the steady mean far: the static amplification), and at a minimal step (the
// next thing would be a cold restart) by the robust routes from the current cycle (robustStep).
// A converged trial whose mean left the steady branch connected to rest is marked not converged
// (WrongBranch) with the reason.
LcoPoint BoundaryContinuation::trialStep(double next, bool minimal, Eigen::VectorXd& physTrial) {
    pb_->setFixedValue(next);
    HarmonicState g = cur_.state;
    g.rootAngle = next;
    LcoPoint trial = solve(g);
    if (!trial.status.converged) {
        if (const RestBranch rest = steadyFromRest(m_, g.velocity, next);
            rest.q.size() == m_.size()) {
            g.q.mean = rest.q;
            if (LcoPoint retry = solve(g); retry.status.converged) trial = retry;
            if (!trial.status.converged && minimal)
                if (LcoPoint robust = robustStep(next, rest.q); robust.status.converged)
                    trial = robust;
        }
    }
    physTrial = phys_;
    std::string why;
    if (trial.status.converged && !onPhysicalBranch(m_, trial.state, physTrial, &why)) {
        trial.status.converged = false;
        trial.status.code = SolverReason::WrongBranch;
        trial.status.reason =
            physTrial.size() == m_.size()
                ? "at " + InputError::str(units::radToDeg(next)) + " deg and " +
                      InputError::str(trial.state.velocity) +
                      " m/s the mean left the steady branch connected to rest (tip twist " +
                      InputError::str(units::radToDeg(m_.tipTwistShape().dot(trial.state.q.mean))) +
                      " deg against " +
                      InputError::str(units::radToDeg(m_.tipTwistShape().dot(physTrial))) + " deg)"
                : "no steady branch connected to rest at " + InputError::str(trial.state.velocity) +
                      " m/s to check the mean against: " + why;
    }
    return trial;
}

// Restart from the U-g point with the steady (stalled) deflection at this root angle as the
// mean: where flutter lies above divergence ([0_2/90]s wing) the mean jumps to the stalled
// static branch as soon as θ_R ≠ 0 and the path from zero root angle is not continuous. Tried
// at the next root angle, then at the target itself (near θ_R = 0 past divergence the branch
// connected to rest is ill-defined: the imperfection is too small to choose it).
bool BoundaryContinuation::restart(double next, double target) {
    tried_.clear();
    for (const double th1 : {next, target}) {
        pb_->setFixedValue(th1);
        Eigen::VectorXd physCold;
        const LcoPoint cold = coldStart(th1, physCold);
        const bool near = std::abs(cold.state.velocity - cur_.state.velocity) <=
                          o_.maxRestartVelocityChange * cur_.state.velocity;
        if (cold.status.converged && !near)
            tried_ += (tried_.empty() ? "" : "; ") + std::string("a cycle at ") +
                      InputError::str(cold.state.velocity) + " m/s, farther than " +
                      InputError::str(o_.maxRestartVelocityChange) + " x " +
                      InputError::str(cur_.state.velocity) + " m/s from the last point";
        if (cold.status.converged && near) {
            theta_ = th1;
            phys_ = physCold;
            cur_ = cold;
            h_ = o_.minStep;
            return true;
        }
        if (std::abs(target - th1) < 1e-12) break;
    }
    return false;
}

void BoundaryContinuation::stopAt(const LcoPoint& trial) {
    res_.status.iterations = iters_;
    res_.status.residualNorm = trial.status.residualNorm;
    const SolverReason code = trial.status.code == SolverReason::WrongBranch
                                  ? SolverReason::WrongBranch
                                  : SolverReason::Partial;
    std::string why = trial.status.reason;
    if (!tried_.empty()) why += "; the restarts found " + tried_;
    // Where the zero-root-angle start lies far past divergence (the wash-in layups: U_D at
    // 24-40% of the U-g flutter speed), the steady branch connected to rest at the U-g speed is
    // the diverged one, tens of degrees from the undeflected state, and the cycles the restarts
    // find about it are another instability's: that is why no step connects. Just past
    // divergence (W-0290: U_D 1.5% below) the restarts' own failures listed above are the reason.
    if (res_.ug.divergenceVelocity && *res_.ug.divergenceVelocity < 0.5 * f0_.velocity)
        why += "; at zero root angle the U-g flutter speed (" + InputError::str(f0_.velocity) +
               " m/s) lies above the divergence speed (" +
               InputError::str(*res_.ug.divergenceVelocity) +
               " m/s): the cycle started there is about the undeflected state, statically "
               "unstable past divergence, while a run at a non-zero root angle sits on the "
               "deflected steady branch connected to rest, about which no torsion-like cycle "
               "was found at this angle (the first instability is the boundary there)";
    res_.status.stop(code, "continuation stopped at root angle " +
                               InputError::str(units::radToDeg(theta_)) + " deg: " + why);
}

bool BoundaryContinuation::advanceTo(double target) {
    h_ = o_.maxStep;
    while (std::abs(target - theta_) > 1e-12) {
        const double dir = target > theta_ ? 1 : -1;
        const double step = std::min(h_, std::abs(target - theta_));
        Eigen::VectorXd physTrial;
        const bool minimal = step <= o_.minStep * (1 + 1e-9);
        const LcoPoint trial = trialStep(theta_ + dir * step, minimal, physTrial);
        const bool small = std::abs(trial.state.velocity - cur_.state.velocity) <=
                           o_.maxRelativeVelocityChange * cur_.state.velocity;
        if (trial.status.converged && (small || minimal)) {
            phys_ = physTrial;
            theta_ += dir * step;
            cur_ = trial;
            h_ = std::min(o_.maxStep, 2 * h_);
        } else if (!minimal) {
            h_ = std::max(o_.minStep, step / 2);
        } else if (!restart(theta_ + dir * step, target)) {
            stopAt(trial);
            return false;
        }
    }
    return true;
}
}  // namespace

FlutterBoundaryResult flutterBoundary(const AeroelasticModel& m, const std::vector<double>& angles,
                                      const FlutterBoundaryOptions& o,
                                      const ProgressCallback& progress) {
    o.validate();
    requireRootAngles(angles);
    FlutterBoundaryResult res;
    BoundaryContinuation path(m, o, res);
    if (!path.start()) return res;
    for (size_t i = 0; i < angles.size(); ++i) {
        if (!path.advanceTo(angles[i])) return res;
        LcoPoint cur = path.current();
        flagFarBranch(cur, res.ug);
        res.points.push_back(boundaryPoint(cur));
        if (progress && !progress(double(i + 1) / angles.size(), "flutter boundary"))
            throw Cancelled();
    }
    res.status.converged = true;
    res.status.iterations = path.iterations();
    res.status.residualNorm = path.current().status.residualNorm;
    res.status.stop(SolverReason::Converged, "converged");
    return res;
}

}  // namespace flutter::aeroelastic
