#pragma once
// Verification of a harmonic-balance limit cycle by time marching (model.md §11): start the
// full system on the HB cycle (TimeMarching::stateOnCycle), march `cycles` periods so that
// transients decay, and compare the tip-twist amplitude, mean and frequency of the last three
// periods with the HB's; then the Floquet multipliers about the marched cycle (when it is
// still periodic) give the stability verdict. A cycle the march leaves (non-finite state, or
// amplitude more than `leaveFactor` times the HB's) is reported as left and unstable.
#include "core/aeroelastic/FloquetStability.h"
#include "core/aeroelastic/HarmonicBalanceSolver.h"

namespace flutter::aeroelastic {

struct LcoVerificationOptions {
    int cycles = 30;
    int floquetStepsPerPeriod = 200;
    bool floquet = true;
    double leaveFactor = 2.0;
    TimeMarchOptions march;
};

struct LcoVerification {
    bool stayed = false;   // the march kept a periodic motion of comparable amplitude
    CycleMeasures hb, tm;  // tip twist
    double amplitudeDifference = 0, meanDifference = 0,
           frequencyDifference =
               0;  // TM − HB (relative for amplitude and frequency; rad for the mean)
    std::optional<FloquetResult> floquet;
    std::optional<bool> stable;
    std::string note;
};

LcoVerification verifyLco(const AeroelasticModel& model, const LcoPoint& cycle,
                          const LcoVerificationOptions& options = {},
                          const ProgressCallback& progress = {});

}  // namespace flutter::aeroelastic
