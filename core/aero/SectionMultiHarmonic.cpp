#include "core/aero/SectionMultiHarmonic.h"

#include "core/aero/HarmonicCollocation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <string>

namespace flutter::aero {

void SectionAftOptions::validate() const {
    if (harmonics < 1 || harmonics > kMaxHarmonics)
        throw InputError("harmonics", std::to_string(harmonics),
                         "must be 1.." + std::to_string(kMaxHarmonics));
    if (samples != 0 && samples < 4 * harmonics + 1)
        throw InputError("samples", std::to_string(samples),
                         "must be 0 (automatic) or >= 4H + 1 = " +
                             std::to_string(4 * harmonics + 1));
    if (coefficients == StallCoefficients::Frozen && !std::isnan(frozenDCL) &&
        !std::isfinite(frozenDCL))
        throw InputError("frozen_delta_cl", InputError::str(frozenDCL),
                         "must be finite (or NaN for the cycle mean)");
}

int SectionAftOptions::sampleCount() const {
    if (samples > 0) return samples;
    int n = 32;
    while (n < 32 * harmonics) n *= 2;
    return n;
}

namespace {
struct StallForcing {
    Eigen::VectorXd a, r, g;
};

// Samples a, r and g = −r [ΔC_z(α) + e dΔC_z/dα α'] of one coefficient at the phases; the stall
// laws take the lift's ΔC_L for both coefficients (model.md §6).
StallForcing stallForcing(const StaticCurve& curve, const StallLaw& law,
                          const Eigen::VectorXd& dclState, const Eigen::VectorXd& as,
                          const Eigen::VectorXd& ads) {
    const int N = int(as.size());
    StallForcing f{Eigen::VectorXd(N), Eigen::VectorXd(N), Eigen::VectorXd(N)};
    for (int j = 0; j < N; ++j) {
        const StallState st = stallStateFrom(law, dclState[j]);
        f.a[j] = st.a;
        f.r[j] = st.r;
        f.g[j] = -st.r * (curve.stallDeviation(as[j]) +
                          st.e * curve.stallDeviationDerivative(as[j]) * ads[j]);
    }
    return f;
}
}  // namespace

SectionAftResult sectionAftHarmonics(const SectionMotion& mo, double k,
                                     const StaticCurveSet& curves, const OneraCoefficients& on,
                                     const SectionAftOptions& opt) {
    opt.validate();
    requirePositive("k", k);
    const HarmonicBasis B(opt.harmonics, opt.sampleCount());
    const Eigen::MatrixXd d1 = k * B.D1, d2 = d1 * d1, ed = B.E * d1;
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(B.M), h = Eigen::VectorXd::Zero(B.M);
    theta << mo.theta0, mo.thetaS, mo.thetaC, Eigen::VectorXd::Zero(B.M - 3);
    h << mo.h0, mo.hS, mo.hC, Eigen::VectorXd::Zero(B.M - 3);
    const Eigen::VectorXd thetaDot = d1 * theta, thetaDDot = d1 * thetaDot, hDot = d1 * h;
    SectionAftResult r;
    r.harmonics = B.H;
    r.samples = B.N;
    r.alpha = theta - hDot;
    const Eigen::VectorXd alphaDot = thetaDot - d1 * hDot;
    const double a0L = curves.lift.a0(), a0M = curves.moment.a0();
    r.liftLag =
        lagHarmonics(on.lift, a0L, on.sigmaLift(a0L), r.alpha, alphaDot, thetaDot, thetaDDot, k);
    r.momentLag =
        lagHarmonics(on.moment, a0M, on.moment.sigma, r.alpha, alphaDot, thetaDot, thetaDDot, k);
    r.liftStall = r.momentStall = Eigen::VectorXd::Zero(B.M);
    const Eigen::VectorXd as = B.E * r.alpha, ads = B.E * alphaDot;
    Eigen::VectorXd dL(B.N);
    for (int j = 0; j < B.N; ++j) dL[j] = curves.lift.stallDeviation(as[j]);
    r.meanDCL = dL.mean();
    if (opt.stall) {
        Eigen::VectorXd dclState = dL;
        if (opt.coefficients == StallCoefficients::Frozen)
            dclState.setConstant(std::isnan(opt.frozenDCL) ? r.meanDCL : opt.frozenDCL);
        const StallForcing fl =
            stallForcing(curves.lift, on.law(opt.reynolds, Coefficient::Lift), dclState, as, ads);
        const StallForcing fm = stallForcing(
            curves.moment, on.law(opt.reynolds, Coefficient::Moment), dclState, as, ads);
        r.liftStall = periodicStallHarmonics(B.E, B.P, fl.a, fl.r, fl.g, d2, ed, k);
        r.momentStall = periodicStallHarmonics(B.E, B.P, fm.a, fm.r, fm.g, d2, ed, k);
    }
    r.lift = on.lift.s * alphaDot + on.lift.kv * thetaDDot + r.liftLag + r.liftStall;
    r.moment = on.moment.s * alphaDot + on.moment.kv * thetaDDot + r.momentLag + r.momentStall;
    return r;
}

LoopSamples synthesiseLoop(const SectionAftResult& r, int n) {
    if (n < 1) throw InputError("points", std::to_string(n), "must be >= 1");
    LoopSamples s;
    for (int i = 0; i < n; ++i) {
        const double phase = 2 * units::kPi * i / n;
        s.alpha.push_back(harmonicSeriesAt(r.alpha, phase));
        s.cl.push_back(harmonicSeriesAt(r.lift, phase));
        s.cm.push_back(harmonicSeriesAt(r.moment, phase));
    }
    return s;
}

}  // namespace flutter::aero
