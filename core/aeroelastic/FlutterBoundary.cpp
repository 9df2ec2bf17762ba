#include "core/aeroelastic/FlutterBoundary.h"

#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <optional>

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
    LcoPoint coldStart(double th1);
    LcoPoint onsetStart(double th1, LcoPoint cold);
    LcoPoint trialStep(double next, Eigen::VectorXd& physTrial);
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

// A cold start at root angle th1 (the problem's fixed value set to it): the U-g point with the
// mean of the steady branch connected to rest, then the onset start.
LcoPoint BoundaryContinuation::coldStart(double th1) {
    HarmonicState guess = guessFromUg(m_, f0_, o_.parameter, o_.amplitude, th1);
    if (const Eigen::VectorXd q = steadyFromRest(m_, f0_.velocity, th1); q.size() == m_.size())
        guess.q.mean = q;
    LcoPoint cold = solve(guess);
    if (cold.status.converged) return cold;
    return onsetStart(th1, cold);
}

// model.md §9: the onset where the system linearised about the steady branch loses stability,
// with its speed, frequency and the steady mean there, the U-g flutter vector and the onset's
// eigenvector as shapes. Returns `cold` (the failed start) when no onset or shape converges.
LcoPoint BoundaryContinuation::onsetStart(double th1, LcoPoint cold) {
    std::vector<double> vs;
    for (double r = 0.3; r <= 1.5 + 1e-9; r += 0.02) vs.push_back(r * f0_.velocity);
    const SteadyOnset on = steadyInstabilityOnset(m_, th1, vs);
    if (!(on.found && on.frequencyHz > 0 && on.mode.size() == m_.size())) return cold;
    const double k1 = units::hzToRadPerS(on.frequencyHz) * m_.semiChord() / on.velocity;
    const HarmonicState u = guessFromUg(m_, f0_, o_.parameter, o_.amplitude, 0.0);
    const Eigen::VectorXcd ugShape =
        u.q.cos.cast<std::complex<double>>() -
        std::complex<double>(0, 1) * u.q.sin.cast<std::complex<double>>();
    for (const Eigen::VectorXcd* shape : {&ugShape, &on.mode}) {
        cold = solve(guessFromShape(m_, *shape, k1, on.velocity, o_.parameter, o_.amplitude, th1));
        if (cold.status.converged) break;
    }
    return cold;
}

// One step to root angle `next` from the current cycle; a converged trial whose mean left the
// steady branch connected to rest is marked not converged (WrongBranch) with the reason.
LcoPoint BoundaryContinuation::trialStep(double next, Eigen::VectorXd& physTrial) {
    pb_->setFixedValue(next);
    HarmonicState g = cur_.state;
    g.rootAngle = next;
    LcoPoint trial = solve(g);
    physTrial = phys_;
    if (trial.status.converged && !onPhysicalBranch(m_, trial.state, physTrial)) {
        trial.status.converged = false;
        trial.status.code = SolverReason::WrongBranch;
        trial.status.reason =
            physTrial.size() == m_.size()
                ? "the mean left the steady branch connected to rest (tip twist " +
                      InputError::str(units::radToDeg(m_.tipTwistShape().dot(trial.state.q.mean))) +
                      " deg against " +
                      InputError::str(units::radToDeg(m_.tipTwistShape().dot(physTrial))) + " deg)"
                : "no steady branch connected to rest at " + InputError::str(trial.state.velocity) +
                      " m/s to check the mean against (the wing diverges statically on the "
                      "way there, or the "
                      "branch is ill-defined this close to zero root angle)";
    }
    return trial;
}

// Restart from the U-g point with the steady (stalled) deflection at this root angle as the
// mean: where flutter lies above divergence ([0_2/90]s wing) the mean jumps to the stalled
// static branch as soon as θ_R ≠ 0 and the path from zero root angle is not continuous. Tried
// at the next root angle, then at the target itself (near θ_R = 0 past divergence the branch
// connected to rest is ill-defined: the imperfection is too small to choose it).
bool BoundaryContinuation::restart(double next, double target) {
    for (const double th1 : {next, target}) {
        pb_->setFixedValue(th1);
        LcoPoint cold = coldStart(th1);
        Eigen::VectorXd physCold;
        if (cold.status.converged && !onPhysicalBranch(m_, cold.state, physCold))
            cold.status.converged = false;
        if (cold.status.converged) flagFarBranch(cold, res_.ug);
        if (cold.status.converged && !cold.farBranch) {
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
    res_.status.stop(code, "continuation stopped at root angle " +
                               InputError::str(units::radToDeg(theta_)) +
                               " deg: " + trial.status.reason);
}

bool BoundaryContinuation::advanceTo(double target) {
    h_ = o_.maxStep;
    while (std::abs(target - theta_) > 1e-12) {
        const double dir = target > theta_ ? 1 : -1;
        const double step = std::min(h_, std::abs(target - theta_));
        Eigen::VectorXd physTrial;
        const LcoPoint trial = trialStep(theta_ + dir * step, physTrial);
        const bool small = std::abs(trial.state.velocity - cur_.state.velocity) <=
                           o_.maxRelativeVelocityChange * cur_.state.velocity;
        const bool minimal = step <= o_.minStep * (1 + 1e-9);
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
