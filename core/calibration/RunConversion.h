#pragma once
// A reduced wind-tunnel run (signal/Reduction.h) converted through a calibration into the run's
// fields (lab::WindTunnelRun; docs/calibration.md §8):
//   wind-off zero of each channel = mean of the run's zero readings before and after (either
//     alone when only one was taken), subtracted from the record mean;
//   meanBending/meanTorsion = record means, oscBending/oscTorsion = amplitudes (raw outputs);
//   tip deflection/twist means = convertZeroedReading of the zeroed means (change over the
//     fit's no-load output divided by the slope);
//   amplitudes = convertOscillation (amplitude / |slope|);
//   steady/unsteady: the reduction's threshold test (any channel's amplitude above its stated
//     threshold, in output units); flutterObserved = unsteady; frequency set only when unsteady.
#include "core/calibration/CalibrationFit.h"
#include "core/lab/LabRecords.h"
#include "core/signal/Reduction.h"

#include <map>
#include <string>

namespace flutter::calibration {

// Channel name -> zero; empty when the run has no zero readings.
std::map<std::string, double> runWindOffZeros(const lab::WindTunnelRun& run,
                                              const std::string& bendingChannel = "bending",
                                              const std::string& torsionChannel = "torsion");

struct RunConversionOptions {
    std::string bendingChannel = "bending", torsionChannel = "torsion";
    bool useCoupled = false;
};

// Writes the results into `run` (the calibration ids are the caller's to set).
void applyReduction(lab::WindTunnelRun& run, const signal::RunReduction& reduction,
                    const CalibrationFit& fit, const RunConversionOptions& options = {});

}  // namespace flutter::calibration
