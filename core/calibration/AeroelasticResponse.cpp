#include "core/calibration/AeroelasticResponse.h"

#include "core/aeroelastic/SteadyDeflection.h"
#include "core/common/Error.h"

#include <algorithm>
#include <cmath>

namespace flutter::calibration {

ResponseModel aeroelasticResponse(std::shared_ptr<const aeroelastic::AeroelasticModel> model,
                                  const AeroelasticResponseOptions& o) {
    if (!model) throw InputError("aeroelastic model", "none", "is required");
    if (!(o.settleS >= 0))
        throw InputError("settling time", InputError::str(o.settleS), "must be >= 0");
    requireFinite("perturbation twist", o.perturbationTwistRad);
    o.march.validate();
    return [model, o](double U, double thetaR, double duration, double fs) {
        TipResponse r;
        r.model = "aeroelastic time marching (model.md §11, RK4), " +
                  model->structure().specimenCode + ", " + std::to_string(model->size()) +
                  " modes, settle " + InputError::str(o.settleS) + " s";
        const aeroelastic::AeroelasticTimeSystem sys(*model, U, thetaR);
        const auto steady = aeroelastic::solveSteady(*model, U, thetaR);
        Eigen::VectorXd q =
            steady.status.converged ? steady.q : Eigen::VectorXd::Zero(model->size());
        const int t = model->torsionIndex();
        if (t >= 0) {
            const double g = model->tipTwistShape()(t);
            if (g != 0) q(t) += o.perturbationTwistRad / g;
        }
        const auto res =
            aeroelastic::timeMarch(sys, sys.steadyState(q), o.settleS + duration, o.march);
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
