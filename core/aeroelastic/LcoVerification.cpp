#include "core/aeroelastic/LcoVerification.h"

#include "core/common/Error.h"

#include <cmath>

namespace flutter::aeroelastic {

LcoVerification verifyLco(const AeroelasticModel& m, const LcoPoint& p,
                          const LcoVerificationOptions& o, const ProgressCallback& progress) {
    if (!p.status.converged)
        throw InputError("lco", p.status.reason, "only a converged cycle can be verified");
    if (o.cycles < 4) throw InputError("cycles", std::to_string(o.cycles), "must be >= 4");
    LcoVerification v;
    v.hb = {p.tipTwist.mean, p.tipTwist.amplitude(), p.frequencyHz, 0};
    if (p.state.higher.cols() > 0)  // several harmonics: the peak measures, as measureTail's
        v.hb = {p.tipTwistPeakMean, p.tipTwistPeakAmplitude, p.frequencyHz, 0};
    AeroelasticTimeSystem sys(m, p.state.velocity, p.state.rootAngle, o.march.stallMode);
    const Eigen::VectorXd x0 = sys.stateOnCycle(p.state);
    const double T = 1 / p.frequencyHz;
    const TimeMarchResult r = timeMarch(sys, x0, o.cycles * T, o.march, progress);
    if (!r.status.converged) {
        v.note = "the march left the cycle: " + r.status.reason;
        v.stable = false;
        return v;
    }
    v.tm = measureTail(r.time, r.tipTwist, 3 * T);
    v.amplitudeDifference = v.tm.amplitude / v.hb.amplitude - 1;
    v.meanDifference = v.tm.mean - v.hb.mean;
    v.frequencyDifference = v.tm.frequencyHz > 0 ? v.tm.frequencyHz / v.hb.frequencyHz - 1 : -1;
    v.stayed = v.tm.frequencyHz > 0 && v.tm.amplitude < o.leaveFactor * v.hb.amplitude &&
               v.tm.amplitude > v.hb.amplitude / o.leaveFactor;
    if (!v.stayed) {
        v.note = "the march left the cycle (tip-twist amplitude " +
                 InputError::str(v.tm.amplitude) + " rad vs " + InputError::str(v.hb.amplitude) +
                 ")";
        v.stable = false;
        return v;
    }
    if (o.floquet) {
        v.floquet =
            floquetMultipliers(sys, r.finalState, 1 / v.tm.frequencyHz, o.floquetStepsPerPeriod);
        v.stable = v.floquet->stable;
    }
    return v;
}

}  // namespace flutter::aeroelastic
