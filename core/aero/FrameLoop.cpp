#include "core/aero/FrameLoop.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

namespace flutter::aero {

SectionMotion frameMotion(const AirfoilFrame& f) {
    return pitchMotion(units::degToRad(f.alphaMeanDeg), units::degToRad(f.alphaAmplitudeDeg), 0.25);
}

LoopSamples predictFrameLoop(const AirfoilFrame& f, const StaticCurveSet& curves,
                             const OneraCoefficients& onera, const FrameLoopOptions& opt) {
    const SectionMotion m = frameMotion(f);
    const double k = f.reducedFrequency;
    requirePositive("reduced_frequency", k);
    const double re = f.reynolds();
    if (opt.method == LoopMethod::HarmonicBalance) {
        const auto r = sectionHarmonics(m, k, curves, onera, {true, true, re});
        return reconstructLoop(m, k, r, opt.stepsPerCycle);
    }
    OneraStationModel model{&curves, &onera, re, true, StallCoefficients::Instantaneous};
    return marchHarmonicLoop(m, k, model, {opt.stepsPerCycle, opt.cycles}).loop;
}

}  // namespace flutter::aero
