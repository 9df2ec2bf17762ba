#pragma once
// The loop error metric: the one measure of a predicted loop against a measured frame, used
// wherever the two are compared (docs/cli/aero.md, "Loop error").
//
// Definition. The predicted loop is one closed cycle sampled at n ≥ 720 points. It is cut
// into branches: maximal runs along which α is monotone (the up- and down-stroke for a sine,
// more for a general motion), wrapping around the end of the cycle. For each measured point
// (α_m, C_m) and each branch whose α-range contains α_m, C_p is the branch's value at α_m by
// linear interpolation between its two neighbouring samples; the point's error is the
// smallest |C_m − C_p| over those branches (the nearest branch at α_m). A measured α_m
// outside the predicted α-range (digitising scatter at the ends of the swing) is compared
// with the predicted value at the nearest end of the swing. The report is the RMS and the
// maximum of these errors over the points of each coefficient.
#include "core/aero/AirfoilFrame.h"
#include "core/aero/SectionHarmonicBalance.h"

#include <vector>

namespace flutter::aero {

struct ErrorStats {
    double rms = 0, max = 0;
    int points = 0;
};
struct LoopError {
    ErrorStats cl, cm;
};

// Signed errors C_m − C_p (nearest branch) of measured points against one predicted
// coefficient loop (alpha in rad, both vectors one closed cycle).
std::vector<double> loopResiduals(const std::vector<double>& alphaRad,
                                  const std::vector<double>& predicted,
                                  const std::vector<LoopPoint>& measured);
ErrorStats errorStats(const std::vector<double>& residuals);
// Both coefficients of a frame against a predicted loop; InputError if the loop has < 720 points.
LoopError loopError(const LoopSamples& predicted, const AirfoilFrame& frame);

}  // namespace flutter::aero
