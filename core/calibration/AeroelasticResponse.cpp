#include "core/calibration/AeroelasticResponse.h"

#include "core/aeroelastic/SteadyDeflection.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/io/NumberText.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace flutter::calibration {

namespace {

void validate(const AeroelasticResponseOptions& o) {
    if (!(o.settleS >= 0))
        throw InputError("settling time", InputError::str(o.settleS), "must be >= 0");
    requireFinite("perturbation twist", o.perturbationTwistRad);
    o.march.validate();
    if (o.turbulence) o.turbulence->validate();
    if (!(o.tapImpulseNs >= 0) || !std::isfinite(o.tapImpulseNs))
        throw InputError("tap impulse", InputError::str(o.tapImpulseNs) + " N s", "must be >= 0");
    if (!(o.tapChordPosition >= 0 && o.tapChordPosition <= 1))
        throw InputError("tap chord position", InputError::str(o.tapChordPosition),
                         "must lie in [0, 1] (0 = leading edge)");
    if (!(o.tapTimeS >= 0) || !std::isfinite(o.tapTimeS))
        throw InputError("tap time", InputError::str(o.tapTimeS) + " s", "must be >= 0");
}

// Appends the march's samples from `from` on (the first sample of a continuation repeats the
// previous march's last) with their times shifted by `offset`.
void append(aeroelastic::TimeMarchResult& all, const aeroelastic::TimeMarchResult& part,
            double offset) {
    const size_t from = all.time.empty() ? 0 : 1;
    for (size_t i = from; i < part.time.size(); ++i) {
        all.time.push_back(part.time[i] + offset);
        all.tipDeflection.push_back(part.tipDeflection[i]);
        all.tipTwist.push_back(part.tipTwist[i]);
    }
    all.finalState = part.finalState;
    all.status = part.status;
}

// The march over the settling time and the record, with the tap between two marches.
aeroelastic::TimeMarchResult march(const aeroelastic::AeroelasticModel& model,
                                   const aeroelastic::AeroelasticTimeSystem& sys, Eigen::VectorXd x,
                                   double duration, const AeroelasticResponseOptions& o) {
    auto mo = o.march;
    const double total = o.settleS + duration;
    if (o.turbulence) {
        TurbulenceOptions t = *o.turbulence;
        t.seed += static_cast<unsigned>(std::llround(sys.velocity() * 100));
        mo.gust = TurbulenceGust(t, total).signal();
    }
    const double tapAt = o.settleS + o.tapTimeS;
    if (!(o.tapImpulseNs > 0) || !(tapAt < total)) return aeroelastic::timeMarch(sys, x, total, mo);
    aeroelastic::TimeMarchResult all;
    if (tapAt > 0) {
        append(all, aeroelastic::timeMarch(sys, x, tapAt, mo), 0);
        if (!all.status.converged) return all;
        x = all.finalState;
    }
    const int n = model.size();
    const double chord = model.chord();
    const Eigen::VectorXd p =
        o.tapImpulseNs *
        (model.tipDeflectionShape() + chord * (0.5 - o.tapChordPosition) * model.tipTwistShape());
    // dq/dτ = (b/U) dq/dt.
    x.segment(n, n) += model.semiChord() / sys.velocity() * model.structure().M.ldlt().solve(p);
    mo.startTimeS = tapAt;
    append(all, aeroelastic::timeMarch(sys, x, total - tapAt, mo), tapAt);
    return all;
}

}  // namespace

ResponseModel aeroelasticResponse(std::shared_ptr<const aeroelastic::AeroelasticModel> model,
                                  const AeroelasticResponseOptions& o) {
    if (!model) throw InputError("aeroelastic model", "none", "is required");
    validate(o);
    return [model, o](double U, double thetaR, double duration, double fs) {
        TipResponse r;
        r.model = "aeroelastic time marching (model.md §11, RK4), " +
                  model->structure().specimenCode + ", " + std::to_string(model->size()) +
                  " modes, settle " + InputError::str(o.settleS) + " s";
        if (o.turbulence)
            r.model += ", turbulence " +
                       numtext::significant(units::radToDeg(o.turbulence->rmsAngleRad), 3) +
                       " deg RMS in " + numtext::significant(o.turbulence->minFrequencyHz, 3) +
                       "-" + numtext::significant(o.turbulence->maxFrequencyHz, 3) + " Hz";
        if (o.tapImpulseNs > 0)
            r.model += ", tip tap " + InputError::str(o.tapImpulseNs) + " N s at " +
                       InputError::str(o.tapTimeS) + " s";
        const aeroelastic::AeroelasticTimeSystem sys(*model, U, thetaR);
        const auto steady = aeroelastic::solveSteady(*model, U, thetaR);
        Eigen::VectorXd q =
            steady.status.converged ? steady.q : Eigen::VectorXd::Zero(model->size());
        const int t = model->torsionIndex();
        if (t >= 0) {
            const double g = model->tipTwistShape()(t);
            if (g != 0) q(t) += o.perturbationTwistRad / g;
        }
        const auto res = march(*model, sys, sys.steadyState(q), duration, o);
        r.converged = res.status.converged;
        r.message = res.status.reason;
        const size_t n = static_cast<size_t>(std::llround(duration * fs));
        size_t j = 0;
        for (size_t i = 0; i < n; ++i) {
            const double ti = o.settleS + i / fs;
            while (j + 2 < res.time.size() && res.time[j + 1] < ti) ++j;
            if (res.time.size() < 2) break;
            const double t0 = res.time[j], t1 = res.time[j + 1];
            const double a = t1 > t0 ? std::clamp((ti - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
            r.tipDeflectionM.push_back((1 - a) * res.tipDeflection[j] +
                                       a * res.tipDeflection[j + 1]);
            r.tipTwistRad.push_back((1 - a) * res.tipTwist[j] + a * res.tipTwist[j + 1]);
        }
        for (size_t i = 0; i < r.tipTwistRad.size(); ++i)
            if (!std::isfinite(r.tipTwistRad[i]) || !std::isfinite(r.tipDeflectionM[i])) {
                r.converged = false;
                r.message = "non-finite response";
                r.tipDeflectionM.resize(i);
                r.tipTwistRad.resize(i);
                break;
            }
        return r;
    };
}

}  // namespace flutter::calibration
