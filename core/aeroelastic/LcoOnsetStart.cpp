#include "core/aeroelastic/LcoOnsetStart.h"

#include "core/aeroelastic/SteadyDeflection.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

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

// The onset search of LcoOnsetStart.h: a coarse sweep (0.05 ref) to the first unstable point,
// then the bracket again at 0.01 ref continued from the last stable coarse point's steady
// solution; when the coarse sweep finds none (it can miss a narrow onset, the steady solve
// failing near U_D), the whole range at 0.01 ref.
SteadyOnset locateOnset(const AeroelasticModel& m, double th, double ref) {
    std::vector<double> vs;
    for (double r = 0.3; r <= 1.8 + 1e-9; r += 0.05) vs.push_back(r * ref);
    SteadyOnset onset = steadyInstabilityOnset(m, th, vs, true);
    if (onset.found && onset.points.size() >= 2) {
        const SteadyStabilityPoint& a = onset.points[onset.points.size() - 2];
        const double u1 = onset.points.back().velocity;
        std::vector<double> fine;
        for (double u = a.velocity; u <= u1 + 1e-9 * ref; u += 0.01 * ref) fine.push_back(u);
        const SteadyOnset f = steadyInstabilityOnset(m, th, fine, true, a.steady.q);
        if (f.found) onset = f;
    }
    if (!onset.found) {
        vs.clear();
        for (double r = 0.3; r <= 1.8 + 1e-9; r += 0.01) vs.push_back(r * ref);
        onset = steadyInstabilityOnset(m, th, vs, true);
    }
    return onset;
}

// The routes of LcoOnsetStart.h from one onset, over the shapes (onset eigenvector, then the
// U-g flutter vector); each records its result in res and says whether it converged.
class OnsetRoutes {
public:
    OnsetRoutes(const AeroelasticModel& m, AmplitudeParameter par, double th, double amp,
                const std::vector<Eigen::VectorXcd>& shapes, const numerics::NewtonOptions& newton,
                OnsetStart& res, const Eigen::VectorXd& mean, const HbSettings& hb)
        : m_(m), par_(par), th_(th), amp_(amp), shapes_(shapes), newton_(newton), res_(res),
          mean_(mean),
          k1_(units::hzToRadPerS(res.onset.frequencyHz) * m.semiChord() / res.onset.velocity),
          pb_(m, par, amp, LcoLine::ConstantRootAngle, th, res.onset.velocity, hb) {}

    bool direct();
    bool homotopyFromAbove();
    bool steadyMeanBothSides();
    const LcoPoint& firstFailure() const { return first_; }

private:
    LcoPoint solveAt(double a, const HarmonicState& g) {
        pb_.setAmplitude(a);
        ++res_.attempts;
        return solveLco(pb_, g, newton_);
    }
    HarmonicState guess(const Eigen::VectorXcd& shape, double velocity, double a) const {
        if (mean_.size() != m_.size())
            return guessFromShape(m_, shape, k1_, velocity, par_, a, th_);
        // The given mean: the shape scaled at θ_R = 0 (no steady solve), then the mean set.
        HarmonicState g = guessFromShape(m_, shape, k1_, velocity, par_, a, 0.0);
        g.rootAngle = th_;
        g.q.mean = mean_;
        if (velocity != res_.onset.velocity) {
            const SteadyPoint sp = solveSteady(m_, velocity, th_, mean_);
            if (sp.status.converged) g.q.mean = sp.q;
        }
        return g;
    }
    bool downTo(LcoPoint& p, double big);
    bool accept(const LcoPoint& p, std::string route) {
        res_.point = p;
        res_.route = std::move(route);
        return true;
    }

    const AeroelasticModel& m_;
    AmplitudeParameter par_;
    double th_, amp_;
    const std::vector<Eigen::VectorXcd>& shapes_;
    const numerics::NewtonOptions& newton_;
    OnsetStart& res_;
    const Eigen::VectorXd& mean_;
    double k1_;
    HarmonicBalanceProblem pb_;
    LcoPoint first_;
};

// 1. direct: the onset guess at the requested amplitude.
bool OnsetRoutes::direct() {
    const double U = res_.onset.velocity;
    for (const auto& s : shapes_) {
        LcoPoint p = solveAt(amp_, guess(s, U, amp_));
        if (p.status.converged) return accept(p, "direct");
        if (first_.status.reason.empty()) first_ = p;
    }
    return false;
}

// Continuation down the amplitude from the converged cycle p at `big` to the requested one
// (ratio 2, reduced to √ratio on a failed step, down to 1.01).
bool OnsetRoutes::downTo(LcoPoint& p, double big) {
    double cur = big, ratio = 2;
    while (p.status.converged && std::abs(cur) > std::abs(amp_)) {
        const double next = std::abs(cur) / ratio > std::abs(amp_) ? cur / ratio : amp_;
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
    return p.status.converged;
}

// 2. amplitude homotopy from above: the guess at A·2^j up to the cap (0.25 c of tip deflection
// or 5° of tip twist) until one converges, then down to A.
bool OnsetRoutes::homotopyFromAbove() {
    const double cap =
        par_ == AmplitudeParameter::TipDeflection ? 0.25 * m_.chord() : units::degToRad(5.0);
    const double U = res_.onset.velocity;
    for (const auto& s : shapes_) {
        for (double a = 2 * std::abs(amp_); a <= cap * (1 + 1e-12); a *= 2) {
            const double big = std::copysign(a, amp_);
            LcoPoint p = solveAt(big, guess(s, U, big));
            if (!p.status.converged) continue;
            if (downTo(p, big))
                return accept(p, "amplitude homotopy from " + num(big) +
                                     (par_ == AmplitudeParameter::TipDeflection ? " m" : " rad"));
            break;  // the big start converged but the way down did not: try the next route
        }
    }
    return false;
}

// 3. the steady mean on both sides of the break: the steady solution at U·(1 ± δ) as the mean.
bool OnsetRoutes::steadyMeanBothSides() {
    const double U = res_.onset.velocity;
    for (double d : {0.01, 0.02, 0.04})
        for (double r : {1 + d, 1 - d}) {
            HarmonicState g = guess(shapes_.front(), U * r, amp_);
            g.velocity = U;
            LcoPoint p = solveAt(amp_, g);
            if (p.status.converged) return accept(p, "steady mean at U x " + num(r));
        }
    return false;
}
}  // namespace

OnsetStart lcoAtSteadyOnset(const AeroelasticModel& m, AmplitudeParameter par, double th,
                            double amp, const UgResult& ug0, const numerics::NewtonOptions& newton,
                            const HbSettings& hb) {
    requireFinite("amplitude", amp);
    if (amp == 0) throw InputError("amplitude", "0", "the limit-cycle amplitude must be non-zero");
    OnsetStart res;
    const double ref = ug0.divergenceVelocity
                           ? *ug0.divergenceVelocity
                           : (ug0.flutter.empty() ? 20.0 : ug0.flutter.front().velocity);
    const SteadyOnset onset = locateOnset(m, th, ref);
    if (!onset.found || onset.mode.size() != m.size()) {
        res.onset = onset;
        res.point.status.stop(SolverReason::NoSolution,
                              "the steady branch does not lose stability between 0.3 and 1.8 x " +
                                  num(ref) + " m/s");
        return res;
    }
    return lcoFromOnset(m, par, th, amp, onset, ug0, newton, {}, hb);
}

OnsetStart lcoFromOnset(const AeroelasticModel& m, AmplitudeParameter par, double th, double amp,
                        const SteadyOnset& onset, const UgResult& ug0,
                        const numerics::NewtonOptions& newton, const Eigen::VectorXd& mean,
                        const HbSettings& hb) {
    requireFinite("amplitude", amp);
    if (amp == 0) throw InputError("amplitude", "0", "the limit-cycle amplitude must be non-zero");
    if (!onset.found || onset.mode.size() != m.size() || !(onset.velocity > 0))
        throw InputError("onset", InputError::str(onset.velocity),
                         "needs a found onset with a speed and a modal eigenvector");
    OnsetStart res;
    res.onset = onset;
    const SteadyOnset& on = res.onset;
    std::vector<Eigen::VectorXcd> shapes{on.mode};
    if (!ug0.flutter.empty()) {
        const HarmonicState u = guessFromUg(m, ug0.flutter.front(), par, amp, 0.0);
        shapes.push_back(firstHarmonicPhasor(u));
    }
    OnsetRoutes routes(m, par, th, amp, shapes, newton, res, mean, hb);
    if (routes.direct() || routes.homotopyFromAbove() || routes.steadyMeanBothSides()) return res;
    res.point = routes.firstFailure();
    return res;
}

}  // namespace flutter::aeroelastic
