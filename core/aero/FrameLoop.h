#pragma once
// Predicted loops for measured airfoil frames: the frame's own motion (pitch about the
// quarter chord, α = mean + amplitude sin kτ), Reynolds number and reduced frequency.
#include "core/aero/AirfoilFrame.h"
#include "core/aero/LoopError.h"
#include "core/aero/OneraCoefficients.h"
#include "core/aero/SectionHarmonicBalance.h"
#include "core/aero/SectionTimeMarching.h"

namespace flutter::aero {

enum class LoopMethod {
    TimeMarching,    // RK4, stall coefficients from the instantaneous ΔC_L (default)
    HarmonicBalance  // (2-62)–(2-70) with the 2nd harmonic, coefficients at the mean ΔC_L
};

struct FrameLoopOptions {
    LoopMethod method = LoopMethod::TimeMarching;
    int stepsPerCycle = 720;  // also the number of loop points (≥ 720 for the loop error)
    int cycles = 6;
};

SectionMotion frameMotion(const AirfoilFrame& f);
LoopSamples predictFrameLoop(const AirfoilFrame& f, const StaticCurveSet& curves,
                             const OneraCoefficients& onera, const FrameLoopOptions& opt = {});

}  // namespace flutter::aero
