#include "core/aero/OneraIdentification.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/LevenbergMarquardt.h"

#include <cmath>
#include <limits>

namespace flutter::aero {
namespace {
using units::degToRad;
const double kInf = std::numeric_limits<double>::infinity();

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

LoopError pooledLoopError(const std::vector<AirfoilFrame>& frames, const StaticCurveSet& curves,
                          const OneraCoefficients& onera, const FrameLoopOptions& opt) {
    std::vector<double> rl, rm;
    for (const auto& f : frames) {
        const auto L = predictFrameLoop(f, curves, onera, opt);
        const auto a = loopResiduals(L.alpha, L.cl, f.cl), b = loopResiduals(L.alpha, L.cm, f.cm);
        rl.insert(rl.end(), a.begin(), a.end());
        rm.insert(rm.end(), b.begin(), b.end());
    }
    return {errorStats(rl), errorStats(rm)};
}

namespace {
// Parameter layout per coefficient: λ, α, s, σ, a0, a2, r0, r2, e0, e2.
const char* kNames[] = {"lambda", "alpha",  "s",      "sigma",  "law_a0",
                        "law_a2", "law_r0", "law_r2", "law_e0", "law_e2"};

void pack(const OneraLinear& z, const StallLaw& l, Eigen::VectorXd& x) {
    x.resize(10);
    x << z.lambda, z.alpha, z.s, z.sigma, l.a0, l.a2, l.r0, l.r2, l.e0, l.e2;
}
void unpack(const Eigen::VectorXd& x, OneraLinear& z, StallLaw& l) {
    z.lambda = x[0];
    z.alpha = x[1];
    z.s = x[2];
    z.sigma = x[3];
    l = {x[4], x[5], x[6], x[7], x[8], x[9]};
}
}  // namespace

OneraFitResult fitOnera(const std::vector<AirfoilFrame>& frames, const StaticCurveSet& curves,
                        const OneraCoefficients& initial, const OneraFitOptions& opt) {
    if (frames.empty()) throw InputError("frames", "none", "at least one dynamic frame is needed");
    const bool low = frames.front().reynolds() <= initial.criticalReynolds;
    for (const auto& f : frames) {
        requirePositive("frame " + f.name + " reduced_frequency", f.reducedFrequency);
        if ((f.reynolds() <= initial.criticalReynolds) != low)
            throw InputError(
                "frames", f.name,
                "all frames of one fit must lie on the same side of the critical Reynolds number");
    }
    OneraFitResult res;
    res.set = initial;
    res.set.name = opt.name;
    res.set.description =
        "ONERA coefficients fitted (Levenberg-Marquardt, loop-error residuals) to frames";
    for (const auto& f : frames) res.set.description += " " + f.name;
    res.set.lift.sigma = initial.sigmaLift(curves.lift.a0());
    res.set.sigmaLiftFollowsA0 = false;
    for (const auto& f : frames) {
        FrameErrors fe;
        fe.frame = f.name;
        fe.before = loopError(predictFrameLoop(f, curves, initial, opt.loop), f);
        res.frames.push_back(fe);
    }
    res.before = pooledLoopError(frames, curves, initial, opt.loop);

    Eigen::VectorXd lo(10), hi(10);
    for (int z = 0; z < 2; ++z) {
        const bool lift = z == 0;
        if (lift ? !opt.fitLift : !opt.fitMoment) continue;
        OneraLinear& lin = lift ? res.set.lift : res.set.moment;
        StallLaw& law = lift ? (low ? res.set.liftLowRe : res.set.liftHighRe)
                             : (low ? res.set.momentLowRe : res.set.momentHighRe);
        if (lift) {
            lo << 0.01, 0.0, 0.0, 0.0, 0.02, 0.0, 0.02, 0.0, -3.0, -10.0;
            hi << 2.0, 1.5, 10.0, 15.0, 2.0, 5.0, 1.5, 3.0, 3.0, 5.0;
        } else {
            lo << 0.0, 0.0, -3.0, -3.0, 0.02, 0.0, 0.02, 0.0, -3.0, -10.0;
            hi << 2.0, 2.0, 1.0, 1.0, 2.0, 5.0, 1.5, 3.0, 3.0, 5.0;
        }
        Eigen::VectorXd x0;
        pack(lin, law, x0);
        x0 = x0.cwiseMax(lo).cwiseMin(hi);
        OneraCoefficients trial = res.set;
        auto residuals = [&](const Eigen::VectorXd& x) {
            unpack(x, lift ? trial.lift : trial.moment,
                   lift ? (low ? trial.liftLowRe : trial.liftHighRe)
                        : (low ? trial.momentLowRe : trial.momentHighRe));
            std::vector<double> r;
            for (const auto& f : frames) {
                const auto L = predictFrameLoop(f, curves, trial, opt.loop);
                const auto e =
                    lift ? loopResiduals(L.alpha, L.cl, f.cl) : loopResiduals(L.alpha, L.cm, f.cm);
                r.insert(r.end(), e.begin(), e.end());
            }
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
        const LmResult r = levenbergMarquardt({residuals, lo, hi}, x0, lmo);
        unpack(r.x, lin, law);
        for (int i = 0; i < 10; ++i)
            res.parameters.push_back({std::string(lift ? "lift." : "moment.") + kNames[i], r.x[i],
                                      r.standardErrors[i], r.atBound[std::size_t(i)]});
        (lift ? res.liftStatus : res.momentStatus) = r.status;
    }
    for (std::size_t i = 0; i < frames.size(); ++i)
        res.frames[i].after =
            loopError(predictFrameLoop(frames[i], curves, res.set, opt.loop), frames[i]);
    res.after = pooledLoopError(frames, curves, res.set, opt.loop);
    return res;
}

}  // namespace flutter::aero
