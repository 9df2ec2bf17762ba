#include "core/aero/OneraIdentification.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/io/NumberText.h"
#include "core/numerics/LevenbergMarquardt.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace flutter::aero {
namespace {
using units::degToRad;
using units::kPi;

StaticCurve staticModel(const Eigen::VectorXd& p, const std::vector<double>& knotsDeg) {
    std::vector<std::pair<double, double>> pts{{p[1], p[0] * p[1]}};
    for (std::size_t k = 0; k < knotsDeg.size(); ++k)
        pts.push_back({degToRad(knotsDeg[k]), p[Eigen::Index(2 + k)]});
    return StaticCurve::fromTable(p[0], pts);
}

Eigen::VectorXd staticResiduals(const StaticCurve& c, const std::vector<AirfoilFrame>& fr,
                                bool lift) {
    std::vector<double> r;
    for (const auto& f : fr)
        for (const auto& pt : lift ? f.cl : f.cm)
            r.push_back(pt.value - c.value(degToRad(pt.alphaDeg)));
    return Eigen::Map<Eigen::VectorXd>(r.data(), Eigen::Index(r.size()));
}

std::vector<ParameterEstimate> estimates(const std::vector<std::string>& names, const LmResult& r) {
    std::vector<ParameterEstimate> out;
    for (std::size_t i = 0; i < names.size(); ++i)
        out.push_back(
            {names[i], r.x[Eigen::Index(i)], r.standardErrors[Eigen::Index(i)], r.atBound[i]});
    return out;
}

ErrorStats statsOf(const Eigen::VectorXd& r) {
    return errorStats(std::vector<double>(r.data(), r.data() + r.size()));
}

std::string machText(double m) { return numtext::fixed(m, 3); }
}  // namespace

StaticFitResult fitStaticCurves(const std::vector<AirfoilFrame>& qs, const StaticCurveSet& initial,
                                const StaticFitOptions& opt) {
    if (qs.empty())
        throw InputError("static_frames", "none", "at least one quasi-static frame is needed");
    for (std::size_t k = 0; k < opt.knotsDeg.size(); ++k)
        if (!(opt.knotsDeg[k] > opt.breakMaxDeg) ||
            (k > 0 && !(opt.knotsDeg[k] > opt.knotsDeg[k - 1])))
            throw InputError("knots_deg", InputError::str(opt.knotsDeg[k]),
                             "knots must increase and lie above the largest break angle");
    StaticFitResult res;
    res.curves = initial;
    res.curves.name = opt.name;
    res.curves.description = "static curves fitted to quasi-static frames";
    for (const auto& f : qs) res.curves.description += " " + f.name;
    const Eigen::Index n = Eigen::Index(2 + opt.knotsDeg.size());
    std::vector<std::string> names{"a0_per_rad", "break_rad"};
    for (double k : opt.knotsDeg) names.push_back("c_at_" + InputError::str(k) + "_deg");
    for (int z = 0; z < 2; ++z) {
        const bool lift = z == 0;
        const StaticCurve& c0 = lift ? initial.lift : initial.moment;
        Eigen::VectorXd x0(n), lo(n), hi(n);
        x0[0] = c0.a0();
        x0[1] = std::min(std::max(c0.stallAngle(), degToRad(opt.breakMinDeg)),
                         degToRad(opt.breakMaxDeg));
        lo[0] = lift ? 0.0 : -2.0;
        hi[0] = lift ? 10.0 : 2.0;
        lo[1] = degToRad(opt.breakMinDeg);
        hi[1] = degToRad(opt.breakMaxDeg);
        for (std::size_t k = 0; k < opt.knotsDeg.size(); ++k) {
            x0[Eigen::Index(2 + k)] = c0.value(degToRad(opt.knotsDeg[k]));
            lo[Eigen::Index(2 + k)] = -3;
            hi[Eigen::Index(2 + k)] = 3;
        }
        LmProblem prob{[&](const Eigen::VectorXd& p) {
                           return staticResiduals(staticModel(p, opt.knotsDeg), qs, lift);
                       },
                       lo, hi};
        LmOptions lo_;
        lo_.starts = opt.starts;
        lo_.maxIterations = 100;
        const LmResult r = levenbergMarquardt(prob, x0, lo_);
        const StaticCurve fitted = staticModel(r.x, opt.knotsDeg);
        (lift ? res.curves.lift : res.curves.moment) = fitted;
        (lift ? res.lift : res.moment) = estimates(names, r);
        (lift ? res.liftStatus : res.momentStatus) = r.status;
        (lift ? res.liftBefore : res.momentBefore) = statsOf(staticResiduals(c0, qs, lift));
        (lift ? res.liftAfter : res.momentAfter) = statsOf(staticResiduals(fitted, qs, lift));
    }
    return res;
}

StaticFamilyFit fitStaticCurveFamily(const std::vector<AirfoilFrame>& qs,
                                     const StaticCurveSet& initial, const StaticFitOptions& opt,
                                     double machTolerance) {
    if (qs.empty())
        throw InputError("static_frames", "none", "at least one quasi-static frame is needed");
    StaticFamilyFit out;
    out.family.name = opt.name;
    out.family.description = "static curves per Mach number, fitted to quasi-static frames";
    for (const auto& group : groupByMach(qs, machTolerance)) {
        MachCurves m;
        m.mach = m.reynolds = 0;
        for (const auto& f : group) {
            m.mach += f.mach / double(group.size());
            m.reynolds += f.reynolds() / double(group.size());
            m.frames.push_back(f.name);
            out.family.description += " " + f.name;
        }
        StaticFitOptions o = opt;
        o.name = opt.name + "-M" + machText(m.mach);
        out.fits.push_back(fitStaticCurves(group, initial, o));
        m.curves = out.fits.back().curves;
        out.family.members.push_back(m);
    }
    return out;
}

const char* oneraParameterName(int i) {
    static const char* const names[kOneraParameters] = {"lambda", "alpha",  "s",      "sigma",
                                                        "law_a0", "law_a2", "law_r0", "law_r2",
                                                        "law_e0", "law_e2"};
    if (i < 0 || i >= kOneraParameters)
        throw InputError("onera_parameter", std::to_string(i), "must lie in [0, 9]");
    return names[i];
}

OneraParameterRanges physicalOneraRanges() {
    OneraParameterRanges r;
    const ParameterRange law[6] = {{0.05, 1.0}, {0.0, 2.0},  {0.05, 0.6},
                                   {0.0, 1.0},  {-3.0, 0.0}, {-5.0, 0.0}};
    r.lift = {{{0.05, 0.5}, {0.4, 1.0}, {0.0, 2 * kPi}, {0.0, 4 * kPi}}};
    r.moment = {{{0, 0, false}, {0, 0, false}, {0, 0, false}, {-kPi, 0.0}}};
    for (int i = 0; i < 6; ++i)
        r.lift[std::size_t(kLawA0 + i)] = r.moment[std::size_t(kLawA0 + i)] = law[i];
    return r;
}

namespace {
double parameter(const OneraLinear& z, const StallLaw& l, int i) {
    const double v[kOneraParameters] = {z.lambda, z.alpha, z.s,  z.sigma, l.a0,
                                        l.a2,     l.r0,    l.r2, l.e0,    l.e2};
    return v[i];
}
void setParameter(OneraLinear& z, StallLaw& l, int i, double v) {
    double* p[kOneraParameters] = {&z.lambda, &z.alpha, &z.s,  &z.sigma, &l.a0,
                                   &l.a2,     &l.r0,    &l.r2, &l.e0,    &l.e2};
    *p[i] = v;
}

// A dynamic frame of a fit and the static curves it is predicted with.
struct FittedFrame {
    const AirfoilFrame* frame;
    const StaticCurveSet* curves;
};

std::vector<FittedFrame> withCurves(const std::vector<AirfoilFrame>& frames,
                                    const StaticCurveFamily& family) {
    std::vector<FittedFrame> out;
    for (const auto& f : frames) out.push_back({&f, &family.nearest(f.mach).curves});
    return out;
}

// All frames of one fit on one side of the critical Reynolds number; returns that side.
bool lowReynolds(const std::vector<AirfoilFrame>& frames, const OneraCoefficients& initial) {
    if (frames.empty()) throw InputError("frames", "none", "at least one dynamic frame is needed");
    const bool low = frames.front().reynolds() <= initial.criticalReynolds;
    for (const auto& f : frames) {
        requirePositive("frame " + f.name + " reduced_frequency", f.reducedFrequency);
        if ((f.reynolds() <= initial.criticalReynolds) != low)
            throw InputError(
                "frames", f.name,
                "all frames of one fit must lie on the same side of the critical Reynolds number");
    }
    return low;
}

OneraProvenance provenanceOf(const std::vector<AirfoilFrame>& frames) {
    OneraProvenance p;
    p.known = true;
    p.machMin = p.kMin = std::numeric_limits<double>::infinity();
    p.machMax = p.kMax = -std::numeric_limits<double>::infinity();
    for (const auto& f : frames) {
        p.frames.push_back(f.name);
        p.machMin = std::min(p.machMin, f.mach);
        p.machMax = std::max(p.machMax, f.mach);
        p.kMin = std::min(p.kMin, f.reducedFrequency);
        p.kMax = std::max(p.kMax, f.reducedFrequency);
    }
    return p;
}

std::vector<double> coefficientResiduals(const std::vector<FittedFrame>& fc,
                                         const OneraCoefficients& set, const FrameLoopOptions& o,
                                         bool lift) {
    std::vector<double> r;
    for (const auto& x : fc) {
        const auto L = predictFrameLoop(*x.frame, *x.curves, set, o);
        const auto e = lift ? loopResiduals(L.alpha, L.cl, x.frame->cl)
                            : loopResiduals(L.alpha, L.cm, x.frame->cm);
        r.insert(r.end(), e.begin(), e.end());
    }
    return r;
}

LoopError pooled(const std::vector<FittedFrame>& fc, const OneraCoefficients& set,
                 const FrameLoopOptions& o) {
    return {errorStats(coefficientResiduals(fc, set, o, true)),
            errorStats(coefficientResiduals(fc, set, o, false))};
}

// Bounded least squares with an active set around levenbergMarquardt, whose projected steps
// crawl when the optimum lies on a bound (the other parameters' step is computed as if the
// bounded one could still move). Pass 1 fits every parameter; a parameter that ends on a bound
// is then held there and the others are refitted from that point (one start). A parameter
// held in an earlier pass is released when moving it inward lowers the cost (on a bound the
// optimum needs the cost to rise inward). At most four passes; held parameters are reported
// at their bound with no standard error.
LmResult activeSetFit(const LmProblem& p, const Eigen::VectorXd& x0, LmOptions o) {
    const Eigen::Index n = x0.size();
    std::vector<bool> held(std::size_t(n), false);
    Eigen::VectorXd x = x0;
    LmResult last;
    std::vector<Eigen::Index> fr;
    int iterations = 0;
    const ProgressCallback progress = o.progress;
    for (int pass = 0; pass < 4; ++pass) {
        fr.clear();
        for (Eigen::Index i = 0; i < n; ++i)
            if (!held[std::size_t(i)]) fr.push_back(i);
        if (fr.empty()) break;
        const Eigen::Index m = Eigen::Index(fr.size());
        Eigen::VectorXd y(m), lo(m), hi(m);
        for (Eigen::Index j = 0; j < m; ++j) {
            y[j] = x[fr[std::size_t(j)]];
            lo[j] = p.lower[fr[std::size_t(j)]];
            hi[j] = p.upper[fr[std::size_t(j)]];
        }
        const Eigen::VectorXd base = x;
        auto full = [&fr, base](const Eigen::VectorXd& v) {
            Eigen::VectorXd z = base;
            for (std::size_t j = 0; j < fr.size(); ++j) z[fr[j]] = v[Eigen::Index(j)];
            return z;
        };
        if (progress)
            o.progress = [&progress, pass](double f, const std::string& msg) {
                return progress(pass == 0 ? 0.8 * f : 0.8 + 0.2 * (pass - 1 + f) / 3,
                                pass == 0 ? msg : "bounds held, pass " + std::to_string(pass + 1));
            };
        last = levenbergMarquardt(
            {[&](const Eigen::VectorXd& v) { return p.residuals(full(v)); }, lo, hi}, y, o);
        iterations += last.status.iterations;
        x = full(last.x);
        o.starts = 1;
        bool changed = false;
        const double cost = p.residuals(x).squaredNorm();
        for (Eigen::Index i = 0; i < n; ++i) {
            if (!held[std::size_t(i)]) continue;
            const double h = 1e-4 * std::max(1.0, std::abs(x[i]));
            Eigen::VectorXd xi = x;
            xi[i] = x[i] <= p.lower[i] ? std::min(x[i] + h, p.upper[i])
                                       : std::max(x[i] - h, p.lower[i]);
            if (p.residuals(xi).squaredNorm() < cost) {
                held[std::size_t(i)] = false;
                changed = true;
            }
        }
        for (std::size_t j = 0; j < fr.size(); ++j)
            if (last.atBound[j]) {
                held[std::size_t(fr[j])] = true;
                changed = true;
            }
        if (!changed) break;
    }
    LmResult out = last;
    out.x = x;
    out.status.iterations = iterations;
    out.standardErrors = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
    out.atBound.assign(std::size_t(n), true);
    for (std::size_t j = 0; j < fr.size() && j < last.atBound.size(); ++j) {
        out.standardErrors[fr[j]] = last.standardErrors[Eigen::Index(j)];
        out.atBound[std::size_t(fr[j])] = last.atBound[j];
    }
    return out;
}

// Fits the free parameters of one coefficient (z = 0 lift, 1 moment) of res.set in place.
void fitCoefficient(int z, bool low, const std::vector<FittedFrame>& fc, const OneraFitOptions& opt,
                    OneraFitResult& res) {
    const bool lift = z == 0;
    const auto& ranges = lift ? opt.ranges.lift : opt.ranges.moment;
    auto target = [&](OneraCoefficients& c) -> std::pair<OneraLinear*, StallLaw*> {
        if (lift) return {&c.lift, low ? &c.liftLowRe : &c.liftHighRe};
        return {&c.moment, low ? &c.momentLowRe : &c.momentHighRe};
    };
    std::vector<int> idx;
    for (int i = 0; i < kOneraParameters; ++i)
        if (ranges[std::size_t(i)].fitted) idx.push_back(i);
    if (idx.empty()) return;
    const Eigen::Index n = Eigen::Index(idx.size());
    Eigen::VectorXd x0(n), lo(n), hi(n);
    const auto [lin0, law0] = target(res.set);
    for (Eigen::Index j = 0; j < n; ++j) {
        const ParameterRange& pr = ranges[std::size_t(idx[std::size_t(j)])];
        if (!(pr.lo <= pr.hi))
            throw InputError(std::string(lift ? "lift." : "moment.") +
                                 oneraParameterName(idx[std::size_t(j)]) + " range",
                             InputError::str(pr.lo) + " > " + InputError::str(pr.hi),
                             "the lower end must not exceed the upper");
        lo[j] = pr.lo;
        hi[j] = pr.hi;
        x0[j] = std::clamp(parameter(*lin0, *law0, idx[std::size_t(j)]), pr.lo, pr.hi);
    }
    OneraCoefficients trial = res.set;
    auto residuals = [&](const Eigen::VectorXd& x) {
        const auto [lin, law] = target(trial);
        for (Eigen::Index j = 0; j < n; ++j) setParameter(*lin, *law, idx[std::size_t(j)], x[j]);
        std::vector<double> r = coefficientResiduals(fc, trial, opt.loop, lift);
        return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(r.data(), Eigen::Index(r.size())));
    };
    LmOptions lmo;
    lmo.starts = opt.starts;
    lmo.maxIterations = opt.maxIterations;
    lmo.fdStep = 1e-5;
    lmo.costTolerance = 1e-7;
    lmo.stepTolerance = 1e-7;
    if (opt.progress)
        lmo.progress = [&](double f, const std::string& m) {
            return opt.progress(0.5 * z + 0.5 * f, std::string(lift ? "lift " : "moment ") + m);
        };
    const LmResult r = activeSetFit({residuals, lo, hi}, x0, lmo);
    for (Eigen::Index j = 0; j < n; ++j) {
        const int i = idx[std::size_t(j)];
        setParameter(*lin0, *law0, i, r.x[j]);
        res.parameters.push_back({std::string(lift ? "lift." : "moment.") + oneraParameterName(i),
                                  r.x[j], r.standardErrors[j], r.atBound[std::size_t(j)]});
    }
    (lift ? res.liftStatus : res.momentStatus) = r.status;
}
}  // namespace

LoopError pooledLoopError(const std::vector<AirfoilFrame>& frames, const StaticCurveFamily& curves,
                          const OneraCoefficients& onera, const FrameLoopOptions& opt) {
    return pooled(withCurves(frames, curves), onera, opt);
}

LoopError pooledLoopError(const std::vector<AirfoilFrame>& frames, const StaticCurveSet& curves,
                          const OneraCoefficients& onera, const FrameLoopOptions& opt) {
    return pooledLoopError(frames, singleSetFamily(curves), onera, opt);
}

OneraFitResult fitOnera(const std::vector<AirfoilFrame>& frames, const StaticCurveFamily& curves,
                        const OneraCoefficients& initial, const OneraFitOptions& opt) {
    const bool low = lowReynolds(frames, initial);
    const std::vector<FittedFrame> fc = withCurves(frames, curves);
    OneraFitResult res;
    res.set = initial;
    res.set.name = opt.name;
    res.set.description =
        "ONERA coefficients fitted (Levenberg-Marquardt, loop-error residuals) to frames";
    for (const auto& f : frames) res.set.description += " " + f.name;
    res.set.provenance = provenanceOf(frames);
    if (opt.fitLift && res.set.sigmaLiftFollowsA0) {
        // σ_L becomes a parameter of its own, started at the a0L of the first frame's curves.
        res.set.lift.sigma = initial.sigmaLift(fc.front().curves->lift.a0());
        res.set.sigmaLiftFollowsA0 = false;
    }
    for (const auto& x : fc)
        res.frames.push_back(
            {x.frame->name,
             loopError(predictFrameLoop(*x.frame, *x.curves, initial, opt.loop), *x.frame),
             {}});
    res.before = pooled(fc, initial, opt.loop);
    if (opt.fitLift) fitCoefficient(0, low, fc, opt, res);
    if (opt.fitMoment) fitCoefficient(1, low, fc, opt, res);
    for (std::size_t i = 0; i < fc.size(); ++i)
        res.frames[i].after = loopError(
            predictFrameLoop(*fc[i].frame, *fc[i].curves, res.set, opt.loop), *fc[i].frame);
    res.after = pooled(fc, res.set, opt.loop);
    return res;
}

OneraFitResult fitOnera(const std::vector<AirfoilFrame>& frames, const StaticCurveSet& curves,
                        const OneraCoefficients& initial, const OneraFitOptions& opt) {
    return fitOnera(frames, singleSetFamily(curves), initial, opt);
}

LeaveOneOutResult leaveOneFrameOut(const std::vector<AirfoilFrame>& frames,
                                   const StaticCurveFamily& curves,
                                   const OneraCoefficients& initial, const OneraFitOptions& opt,
                                   const FrameLoopOptions& report) {
    if (frames.size() < 2)
        throw InputError("frames", std::to_string(frames.size()),
                         "leaving one frame out needs at least two frames");
    const double fits = double(frames.size() + 1);
    auto part = [&](std::size_t j) {
        OneraFitOptions o = opt;
        if (opt.progress)
            o.progress = [&opt, j, fits](double f, const std::string& m) {
                return opt.progress(
                    (double(j) + f) / fits,
                    (j == 0 ? std::string("all frames: ") : "fold " + std::to_string(j) + ": ") +
                        m);
            };
        return o;
    };
    LeaveOneOutResult out;
    out.all = fitOnera(frames, curves, initial, part(0));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        std::vector<AirfoilFrame> others;
        for (std::size_t j = 0; j < frames.size(); ++j)
            if (j != i) others.push_back(frames[j]);
        OneraFitOptions o = part(i + 1);
        o.name = opt.name + "-without-" + frames[i].name;
        out.folds.push_back(fitOnera(others, curves, initial, o));
    }
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const AirfoilFrame& f = frames[i];
        const StaticCurveSet& c = curves.nearest(f.mach).curves;
        out.rows.push_back({f.name, f.mach, f.reducedFrequency,
                            loopError(predictFrameLoop(f, c, out.all.set, report), f),
                            loopError(predictFrameLoop(f, c, out.folds[i].set, report), f)});
    }
    return out;
}

}  // namespace flutter::aero
