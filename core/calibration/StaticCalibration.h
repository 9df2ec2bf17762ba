#pragma once
// Static calibration: from a static test's points to a CalibrationFit, and readings back
// through it (docs/calibration.md, "Static calibration").
#include "core/calibration/CalibrationFit.h"
#include "core/calibration/StaticReadings.h"

namespace flutter::calibration {

struct StaticCalibrationOptions {
    bool crossCoupled = false;   // also fit the 2x2 matrix (needs w and theta varied independently)
    double flagThreshold = 3.0;  // flag points with |externally studentised residual| above this
};

// Bending output ~ tip deflection and torsion output ~ tip twist over all points (and the
// coupled matrix when asked). InputError on too few points or no variation.
CalibrationFit fitStaticCalibration(const StaticReadings& test,
                                    const StaticCalibrationOptions& opt = {});

// Fits the coupled matrix alone (n >= 4 points, rank-3 design).
CoupledCalibration fitCoupledCalibration(const std::vector<StaticReading>& points);

// A reading converted back to tip deflection and twist, with intervals at `confidence`.
struct ConvertedReading {
    Interval tipDeflectionM;
    Interval tipTwistRad;
    bool coupled = false;  // converted through the 2x2 matrix
};

// Converts the means of m readings. Uncoupled: each channel through its line, Fieller interval
// (calibrationInterval). Coupled: x = S^-1 (y - offset) with the linearised covariance
//   cov x = S^-1 diag( s_k^2 (1/m + z^T (X^T X)^-1 z) ) S^-T,  z = (1, x),
// (outputs' residuals taken as uncorrelated) and t quantile with n - 3 dof.
ConvertedReading convertReading(const CalibrationFit& fit, double bendingOutput,
                                double torsionOutput, double confidence = 0.95, int m = 1,
                                bool useCoupled = true);

// Same for readings from which the wind-off zeros were subtracted (run means): the zero is taken
// as the fit's no-load output (intercept, or the coupled offset); its own scatter is ignored.
ConvertedReading convertZeroedReading(const CalibrationFit& fit, double bendingChange,
                                      double torsionChange, double confidence = 0.95, int m = 1,
                                      bool useCoupled = true);

// Converts wind-off-zeroed oscillation amplitudes (phasors) to tip motion: amplitude / |slope|,
// phase + 180 deg for a negative slope; coupled: S^-1 applied to the complex amplitudes.
struct PhysicalOscillation {
    double tipDeflectionAmplitudeM = 0, tipDeflectionPhaseRad = 0;
    double tipTwistAmplitudeRad = 0, tipTwistPhaseRad = 0;
};
PhysicalOscillation convertOscillation(const CalibrationFit& fit, double bendingAmplitude,
                                       double bendingPhaseRad, double torsionAmplitude,
                                       double torsionPhaseRad, bool useCoupled = true);

}  // namespace flutter::calibration
