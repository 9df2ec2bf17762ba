#include "core/calibration/RunConversion.h"

#include "core/calibration/StaticCalibration.h"
#include "core/common/Error.h"

namespace flutter::calibration {
namespace {
std::optional<double> meanOf(const std::optional<double>& a, const std::optional<double>& b) {
    if (a && b) return 0.5 * (*a + *b);
    return a ? a : b;
}
}  // namespace

std::map<std::string, double> runWindOffZeros(const lab::WindTunnelRun& r, const std::string& bc,
                                              const std::string& tc) {
    std::map<std::string, double> z;
    if (auto v = meanOf(r.zeroBendingBefore, r.zeroBendingAfter)) z[bc] = *v;
    if (auto v = meanOf(r.zeroTorsionBefore, r.zeroTorsionAfter)) z[tc] = *v;
    return z;
}

void applyReduction(lab::WindTunnelRun& run, const signal::RunReduction& red,
                    const CalibrationFit& fit, const RunConversionOptions& o) {
    const auto* b = red.channel(o.bendingChannel);
    const auto* t = red.channel(o.torsionChannel);
    if (!b) throw InputError("reduction channel", o.bendingChannel, "must be present (bending)");
    if (!t) throw InputError("reduction channel", o.torsionChannel, "must be present (torsion)");
    run.meanBending = b->mean;
    run.meanTorsion = t->mean;
    run.oscBending = b->amplitude;
    run.oscTorsion = t->amplitude;
    // Zeroed means are changes from the wind-off zero; without zeros they are changes from 0,
    // so convert the raw reading through the fit instead.
    const bool zeroed = b->zero != 0 || t->zero != 0;
    const ConvertedReading c =
        zeroed ? convertZeroedReading(fit, b->zeroedMean, t->zeroedMean, 0.95, 1, o.useCoupled)
               : convertReading(fit, b->mean, t->mean, 0.95, 1, o.useCoupled);
    run.tipDeflectionMean = c.tipDeflectionM.estimate;
    run.tipTwistMean = c.tipTwistRad.estimate;
    const PhysicalOscillation p =
        convertOscillation(fit, b->amplitude, b->phaseRad, t->amplitude, t->phaseRad, o.useCoupled);
    run.tipDeflectionAmplitude = p.tipDeflectionAmplitudeM;
    run.tipTwistAmplitude = p.tipTwistAmplitudeRad;
    run.flutterObserved = !red.steady;
    if (!red.steady)
        run.frequency = red.frequencyHz;
    else
        run.frequency.reset();
}

}  // namespace flutter::calibration
