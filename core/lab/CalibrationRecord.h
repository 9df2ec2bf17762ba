#pragma once
// A CalibrationFit as the lab's stored calibration versions (lab::Calibration,
// core/lab/GaugeRecords.h: one record per channel, y = slope x + intercept with x the bridge
// output and y the tip deflection [m] or twist [rad]) and back.
//
// The fit is output = a + b·physical (StaticCalibration.h). Its classical inverse is stored:
//   slope = 1/b, intercept = −a/b,
//   se(slope) = se(b)/b², se(intercept) by the delta method on (a, b):
//     ∂(−a/b)/∂a = −1/b, ∂(−a/b)/∂b = a/b²,
//     var = se(a)²/b² + a² se(b)²/b⁴ − 2 a cov(a,b)/b³,
//   residual SE s/|b| (in physical units), R² and n unchanged,
//   points (output, physical) — everything the fit used, so fitFromRecords() refits exactly
//   the same line (and its intervals and outlier flags) from the stored points.
#include "core/calibration/CalibrationFit.h"
#include "core/calibration/StaticReadings.h"
#include "core/lab/LabRecords.h"

#include <utility>

namespace flutter::calibration {

struct CalibrationRecords {
    lab::Calibration bending, torsion;
};

// Records of a fit from the static readings it was fitted to (points in the fit's order). The
// caller sets ids.
CalibrationRecords toCalibrationRecords(const CalibrationFit& fit, const StaticReadings& test);

// The per-channel fit refitted from the stored points (single-line fits; the coupled matrix is
// not stored). InputError when a record has fewer than 3 points.
CalibrationFit fitFromRecords(const lab::Calibration& bending, const lab::Calibration& torsion,
                              const std::string& outputUnit = "V", double flagThreshold = 3.0);

}  // namespace flutter::calibration
