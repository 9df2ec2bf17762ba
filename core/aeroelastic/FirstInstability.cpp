#include "core/aeroelastic/FirstInstability.h"

#include "core/aeroelastic/FlutterBoundary.h"
#include "core/aeroelastic/SteadyLinearisation.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace flutter::aeroelastic {

using cd = std::complex<double>;

std::string toString(InstabilityKind k) {
    switch (k) {
    case InstabilityKind::BendingLike: return "bending-like";
    case InstabilityKind::TorsionLike: return "torsion-like";
    case InstabilityKind::Divergence: return "divergence";
    }
    return "divergence";
}

double torsionShare(const AeroelasticModel& m, const Eigen::VectorXcd& X) {
    double tors = 0, all = 0;
    for (int i = 0; i < m.size(); ++i) {
        const double e = m.structure().K(i, i) * std::norm(X[i]);
        all += e;
        const auto k = m.structure().modes.kind(i);
        if (k == structure::RitzModeSet::Kind::FirstTorsion ||
            k == structure::RitzModeSet::Kind::SecondTorsion)
            tors += e;
    }
    return all > 0 ? tors / all : 0.0;
}

void FirstInstabilityOptions::validate() const {
    requirePositive("velocity_tolerance", velocityTolerance);
    for (const auto& [name, v] : {std::pair<const char*, double>{"min_velocity", minVelocity},
                                  {"max_velocity", maxVelocity},
                                  {"velocity_step", velocityStep}})
        if (!(v >= 0) || !std::isfinite(v))
            throw InputError(name, InputError::str(v), "must be >= 0 (0 = automatic)");
    if (minVelocity > 0 && maxVelocity > 0 && !(maxVelocity > minVelocity))
        throw InputError("max_velocity", InputError::str(maxVelocity), "must be > min_velocity");
    newton.validate();
    ug.validate();
}

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// One linearised point of the steady branch.
struct Evaluation {
    double U = 0;
    SteadyPoint steady;
    std::vector<cd> roots;  // Tracked: the structural roots; Dense: the largest-Re eigenvalue
    double staticDet = 0;   // Tracked: det T(0)
    std::vector<int> pieces;
    Eigen::VectorXcd denseMode;  // Dense: the modal part of that eigenvalue's eigenvector
    std::optional<SteadyLinearisation> lin;
    bool ok = false;
};

// Classifies an eigenvector's modal part (FirstInstability.h).
void classify(const AeroelasticModel& m, const Eigen::VectorXcd& X, InstabilityOnset& o) {
    o.mode = X;
    o.torsionShare = torsionShare(m, X);
    const double twist = std::abs(m.tipTwistShape().cast<cd>().dot(X));
    const double heave = std::abs(m.tipDeflectionShape().cast<cd>().dot(X));
    o.heaveToTwist = twist > 0 ? heave / (m.semiChord() * twist) : INFINITY;
    if (o.hopf)
        o.kind =
            o.torsionShare >= 0.5 ? InstabilityKind::TorsionLike : InstabilityKind::BendingLike;
    else
        o.kind = InstabilityKind::Divergence;
}

// The search at one root angle (FirstInstability.h).
class OnsetSearch {
public:
    OnsetSearch(const AeroelasticModel& m, double theta, const UgResult& ug,
                const FirstInstabilityOptions& o, std::vector<cd> seeds)
        : m_(m), th_(theta), o_(o), seeds_(std::move(seeds)) {
        double lo = 0, hi = 0;
        if (!ug.flutter.empty()) lo = hi = ug.flutter.front().velocity;
        if (ug.divergenceVelocity) {
            lo = lo > 0 ? std::min(lo, *ug.divergenceVelocity) : *ug.divergenceVelocity;
            hi = std::max(hi, *ug.divergenceVelocity);
        }
        if (lo == 0) lo = hi = 20;  // neither: a nominal scale
        u0_ = o.minVelocity > 0 ? o.minVelocity : 0.15 * lo;
        uMax_ = o.maxVelocity > 0 ? o.maxVelocity : 1.5 * hi;
        step_ = o.velocityStep > 0 ? o.velocityStep : 0.04 * lo;
    }

    FirstInstabilityResult run(const ProgressCallback& progress);
    const std::vector<cd>& startRoots() const { return startRoots_; }
    const SteadyPoint& lastSteady() const { return last_; }

private:
    bool evaluate(double U, const Eigen::VectorXd& guess, const std::vector<cd>& predict,
                  Evaluation& e);
    bool seed(Evaluation& e);
    // Indicator j of an evaluation: < 0 stable, >= 0 crossed; NaN where it does not apply (a
    // real tracked root: its crossing is the determinant's). Tracked: j < n the roots, j = n
    // det T(0); Dense: j = 0 the largest real part.
    double indicator(const Evaluation& e, size_t j) const;
    size_t indicators() const { return o_.method == EigenvalueMethod::Dense ? 1 : nRoots_ + 1; }
    InstabilityOnset refine(size_t j, Evaluation a, Evaluation b);
    Evaluation between(const Evaluation& a, const Evaluation& b, double U);
    InstabilityOnset onsetFrom(size_t j, const Evaluation& a, const Evaluation& b);

    const AeroelasticModel& m_;
    double th_;
    const FirstInstabilityOptions& o_;
    std::vector<cd> seeds_, startRoots_;
    SteadyPoint last_;
    size_t nRoots_ = 0;
    double u0_ = 0, uMax_ = 0, step_ = 0, det0_ = 1;
    int evaluations_ = 0;
};

bool OnsetSearch::evaluate(double U, const Eigen::VectorXd& guess, const std::vector<cd>& predict,
                           Evaluation& e) {
    ++evaluations_;
    e = Evaluation{};
    e.U = U;
    SteadyOptions so;
    so.newton = o_.newton;
    if (o_.method == EigenvalueMethod::Dense) {
        const SteadyStabilityPoint p = steadyStability(m_, U, th_, guess);
        e.steady = p.steady;
        if (!p.steady.status.converged) return false;
        e.roots = {cd(p.growthRate, units::hzToRadPerS(p.frequencyHz))};
        e.denseMode = p.mode;
    } else {
        e.steady = solveSteady(m_, U, th_, guess, so);
        if (!e.steady.status.converged) return false;
        e.lin.emplace(m_, U, th_, e.steady.q);
        e.staticDet = e.lin->staticDeterminant();
        for (const cd& s0 : predict) {
            const SteadyLinearisation::Root r = e.lin->root(s0);
            if (!r.converged) return false;
            e.roots.push_back(r.s);
        }
        // Two tracked roots merging means one jumped to the other's branch: not a valid step.
        for (size_t i = 0; i < e.roots.size(); ++i)
            for (size_t j = i + 1; j < e.roots.size(); ++j)
                if (std::abs(e.roots[i] - e.roots[j]) < 1e-6 * std::abs(e.roots[i])) return false;
    }
    if (!e.lin) e.lin.emplace(m_, U, th_, e.steady.q);
    e.pieces = e.lin->curvePieces();
    e.ok = true;
    return true;
}

// The tracked roots at the first speed: Newton from the seeds (the previous root angle's) or
// from the in-vacuo ±iω_n; the dense eigenvalues nearest iω_n when those do not converge to n
// distinct roots in the upper half-plane.
bool OnsetSearch::seed(Evaluation& e) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m_.structure().K,
                                                                 m_.structure().M);
    std::vector<cd> start = seeds_;
    if (start.size() != size_t(m_.size())) {
        start.clear();
        for (int i = 0; i < m_.size(); ++i) start.push_back(cd(0, std::sqrt(es.eigenvalues()[i])));
    }
    nRoots_ = start.size();
    if (o_.method == EigenvalueMethod::Dense) return evaluate(u0_, {}, {}, e);
    if (evaluate(u0_, {}, start, e)) return true;
    const SteadyStabilityPoint p = steadyStability(m_, u0_, th_);
    if (!p.steady.status.converged) return false;
    std::vector<cd> pick;
    std::vector<bool> used(p.eigenvalues.size(), false);
    for (int i = 0; i < m_.size(); ++i) {
        const cd w(0, std::sqrt(es.eigenvalues()[i]));
        int best = -1;
        for (int j = 0; j < p.eigenvalues.size(); ++j)
            if (!used[j] && p.eigenvalues[j].imag() > 0 &&
                (best < 0 || std::abs(p.eigenvalues[j] - w) < std::abs(p.eigenvalues[best] - w)))
                best = j;
        if (best < 0) return false;
        used[best] = true;
        pick.push_back(p.eigenvalues[best]);
    }
    return evaluate(u0_, p.steady.q, pick, e);
}

double OnsetSearch::indicator(const Evaluation& e, size_t j) const {
    if (o_.method == EigenvalueMethod::Dense) return e.roots.front().real();
    if (j == nRoots_) return -e.staticDet / det0_;
    const cd s = e.roots[j];
    return std::abs(s.imag()) > 1e-3 * std::abs(s) ? s.real() : kNaN;
}

// A point between two evaluations: the steady guess and the root predictors interpolated.
Evaluation OnsetSearch::between(const Evaluation& a, const Evaluation& b, double U) {
    const double t = (U - a.U) / (b.U - a.U);
    const Eigen::VectorXd guess = (1 - t) * a.steady.q + t * b.steady.q;
    std::vector<cd> predict;
    for (size_t i = 0; i < a.roots.size() && o_.method == EigenvalueMethod::Tracked; ++i)
        predict.push_back((1 - t) * a.roots[i] + t * b.roots[i]);
    Evaluation e;
    if (!evaluate(U, guess, predict, e))
        evaluate(U, t < 0.5 ? a.steady.q : b.steady.q, t < 0.5 ? a.roots : b.roots, e);
    return e;
}

// Refines a crossing of indicator j between a (stable) and b (crossed) to o.velocityTolerance.
InstabilityOnset OnsetSearch::refine(size_t j, Evaluation a, Evaluation b) {
    const double tol = o_.velocityTolerance;
    while (b.U - a.U > tol) {
        const double w = b.U - a.U, ga = indicator(a, j), gb = indicator(b, j);
        std::vector<double> trial;
        if (a.pieces != b.pieces || !(ga < 0 && gb >= 0) || w <= 4 * tol) {
            trial = {0.5 * (a.U + b.U)};
        } else {  // false position, then a check on either side of its estimate
            const double u =
                std::clamp(a.U + w * ga / (ga - gb), a.U + 0.45 * tol, b.U - 0.45 * tol);
            trial = {u - 0.45 * tol, u + 0.45 * tol};
        }
        bool moved = false;
        for (double u : trial) {
            Evaluation e = between(a, b, u);
            const double g = e.ok ? indicator(e, j) : kNaN;
            if (!e.ok || std::isnan(g)) break;
            (g < 0 ? a : b) = std::move(e);
            moved = true;
            if (g >= 0) break;  // the next trial lies above the new upper end
        }
        if (!moved) {
            InstabilityOnset o = onsetFrom(j, a, b);
            o.note += "; the refinement stopped at a " + InputError::str(w) +
                      " m/s bracket (no steady solution or root inside it)";
            return o;
        }
    }
    return onsetFrom(j, a, b);
}

InstabilityOnset OnsetSearch::onsetFrom(size_t j, const Evaluation& a, const Evaluation& b) {
    InstabilityOnset o;
    o.smooth = a.pieces == b.pieces;
    const double ga = indicator(a, j), gb = indicator(b, j);
    const double t = o.smooth && ga < 0 && gb >= 0 ? ga / (ga - gb) : 0.5;
    o.velocity = a.U + t * (b.U - a.U);
    o.steady = a.steady;
    const bool dense = o_.method == EigenvalueMethod::Dense;
    if (dense || j < nRoots_) {
        const size_t k = dense ? 0 : j;
        o.eigenvalue = o.smooth ? (1 - t) * a.roots[k] + t * b.roots[k] : b.roots[k];
        o.hopf = std::abs(o.eigenvalue.imag()) > 1e-3 * std::abs(o.eigenvalue);
    } else {
        o.eigenvalue = 0.0;
        o.hopf = false;
    }
    o.frequencyHz = o.hopf ? units::radPerSToHz(std::abs(o.eigenvalue.imag())) : 0.0;
    const Eigen::VectorXcd X = dense ? b.denseMode : b.lin->mode(o.hopf ? b.roots[j] : cd(0.0));
    classify(m_, X, o);
    o.method = o_.method;
    o.note = dense ? "dense eigenvalues" : (o.hopf ? "tracked root" : "det T(0) changes sign");
    if (!o.smooth)
        o.note += "; non-smooth: a station crosses a stall break between " + InputError::str(a.U) +
                  " and " + InputError::str(b.U) +
                  " m/s and the eigenvalues jump across the imaginary axis";
    return o;
}

FirstInstabilityResult OnsetSearch::run(const ProgressCallback& progress) {
    FirstInstabilityResult res;
    res.rootAngle = th_;
    Evaluation prev;
    if (!seed(prev)) {
        res.status.stop(SolverReason::NoSolution,
                        "no steady solution or tracked roots at the first speed " +
                            InputError::str(u0_) + " m/s");
        return res;
    }
    startRoots_ = prev.roots;
    det0_ = prev.staticDet > 0 ? prev.staticDet : 1.0;
    std::vector<bool> crossed(indicators(), false);
    std::optional<Evaluation> older;
    double h = step_;
    std::string end;
    while (prev.U < uMax_ * (1 - 1e-12)) {
        const double U = std::min(prev.U + h, uMax_);
        Eigen::VectorXd guess = prev.steady.q;
        std::vector<cd> predict = prev.roots;
        if (older) {
            const double r = (U - prev.U) / (prev.U - older->U);
            guess += r * (prev.steady.q - older->steady.q);
            for (size_t i = 0; i < predict.size() && o_.method == EigenvalueMethod::Tracked; ++i)
                predict[i] += r * (prev.roots[i] - older->roots[i]);
        }
        Evaluation cur;
        if (!evaluate(U, guess, predict, cur) && !evaluate(U, prev.steady.q, prev.roots, cur)) {
            if (h > o_.velocityTolerance) {
                h /= 2;
                continue;
            }
            end = "the steady branch connected to rest could not be continued past " +
                  InputError::str(prev.U) + " m/s";
            break;
        }
        bool found = false;
        for (size_t j = 0; j < crossed.size(); ++j) {
            const double g0 = indicator(prev, j), g1 = indicator(cur, j);
            if (crossed[j] || !(g0 < 0 && g1 >= 0)) continue;
            crossed[j] = found = true;
            res.onsets.push_back(refine(j, prev, cur));
        }
        older = std::move(prev);
        prev = std::move(cur);
        h = std::min(step_, 2 * h);
        if (progress &&
            !progress(std::min(1.0, (prev.U - u0_) / (uMax_ - u0_)), "first instability"))
            throw Cancelled();
        if (found && !o_.allOnsets) break;
        if (std::all_of(crossed.begin(), crossed.end(), [](bool c) { return c; })) break;
    }
    res.sweptTo = prev.U;
    last_ = prev.steady;
    res.evaluations = evaluations_;
    // Ascending in speed; onsets of one bracket (a station's break destabilising two roots at
    // once) by their real part at its upper end, the most unstable first.
    auto& ons = res.onsets;
    std::stable_sort(ons.begin(), ons.end(),
                     [](const auto& a, const auto& b) { return a.velocity < b.velocity; });
    for (size_t i = 0; i + 1 < ons.size(); ++i)
        if (ons[i + 1].velocity - ons[i].velocity <= 0.5 * o_.velocityTolerance &&
            ons[i + 1].eigenvalue.real() > ons[i].eigenvalue.real())
            std::swap(ons[i], ons[i + 1]);
    if (res.onsets.empty()) {
        // Stable over the whole range is an answer; a sweep that stopped short is not.
        if (end.empty())
            res.status.stop(SolverReason::NoSolution, "the steady branch stays stable up to " +
                                                          InputError::str(prev.U) + " m/s");
        else
            res.status.stop(SolverReason::Partial,
                            end + ", stable up to there (the sweep did not reach " +
                                InputError::str(uMax_) + " m/s)");
        return res;
    }
    res.status.converged = true;
    res.status.iterations = evaluations_;
    res.status.stop(SolverReason::Converged, end.empty() ? "converged" : "converged; " + end);
    return res;
}

// The dense check of the tracked result: just below the first onset (or at the end of the
// sweep when there is none) no eigenvalue of the finite-difference Jacobian may be unstable
// beyond the tracked root itself.
bool trackedResultHolds(const AeroelasticModel& m, double theta, const FirstInstabilityResult& r,
                        const SteadyPoint& last) {
    const InstabilityOnset* f = r.first();
    const SteadyPoint& at = f ? f->steady : last;
    if (!at.status.converged) return true;  // nothing to check against
    const AeroelasticTimeSystem sys(m, at.velocity, theta);
    const Eigen::VectorXcd ev =
        Eigen::EigenSolver<Eigen::MatrixXd>(linearisedJacobian(sys, sys.steadyState(at.q)), false)
            .eigenvalues();
    // Per unit τ: the stable side of a smooth onset is within the bracket of the axis.
    const double allowed = f && f->smooth ? 1e-6 * std::abs(f->eigenvalue) : 0.0;
    const double tau = m.semiChord() / at.velocity;
    return ev.real().maxCoeff() <= (allowed + 1e-9 / tau) * tau;
}

// The tracked search with its dense check, repeated with the dense eigenvalues when the check
// fails; the start roots for the next root angle in `roots`.
FirstInstabilityResult searchAt(const AeroelasticModel& m, double theta, const UgResult& ug,
                                const FirstInstabilityOptions& o, std::vector<cd>& roots,
                                const ProgressCallback& progress) {
    OnsetSearch search(m, theta, ug, o, roots);
    FirstInstabilityResult r = search.run(progress);
    roots = search.startRoots();
    if (o.method != EigenvalueMethod::Tracked || !o.verify ||
        trackedResultHolds(m, theta, r, search.lastSteady()))
        return r;
    FirstInstabilityOptions d = o;
    d.method = EigenvalueMethod::Dense;
    r = OnsetSearch(m, theta, ug, d, {}).run(progress);
    for (auto& on : r.onsets)
        on.note += "; an eigenvalue other than the tracked structural roots crossed first";
    return r;
}
}  // namespace

FirstInstabilityResult firstInstability(const AeroelasticModel& m, double theta, const UgResult& ug,
                                        const FirstInstabilityOptions& o,
                                        const ProgressCallback& progress) {
    o.validate();
    requireRootAngles({theta});
    std::vector<cd> roots;
    return searchAt(m, theta, ug, o, roots, progress);
}

FirstInstabilityBoundary firstInstabilityBoundary(const AeroelasticModel& m,
                                                  const std::vector<double>& angles,
                                                  const FirstInstabilityOptions& o,
                                                  const ProgressCallback& progress) {
    o.validate();
    requireRootAngles(angles);
    FirstInstabilityBoundary b;
    b.ug = analyzeUg(m, o.ug);
    std::vector<cd> roots;  // continued from one root angle to the next
    bool all = true;
    for (size_t i = 0; i < angles.size(); ++i) {
        FirstInstabilityResult r = searchAt(m, angles[i], b.ug, o, roots, {});
        all = all && r.status.converged;
        b.points.push_back(std::move(r));
        if (progress && !progress(double(i + 1) / angles.size(), "first-instability boundary"))
            throw Cancelled();
    }
    b.status.converged = all;
    b.status.iterations = int(b.points.size());
    b.status.stop(all ? SolverReason::Converged : SolverReason::Partial,
                  all ? "converged" : "no onset at some root angles (see each point)");
    return b;
}

}  // namespace flutter::aeroelastic
