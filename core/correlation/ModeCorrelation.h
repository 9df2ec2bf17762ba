#pragma once
// Natural frequencies of a vibration test against the free vibration of the structural model
// (the correlation report, docs/cli/report.md, "What a report contains"; core/structure
// FreeVibration, (2-25)).
//
// Measured shapes: a measured mode may carry shape points (x spanwise from the clamp, y
// chordwise from the leading edge, amplitude at any scale). A predicted mode q is sampled at
// the same points, w_k = w(x_k, c/2 − y_k) (the model's y runs from mid-chord toward the
// leading edge, model.md §4), and MAC = (aᵀb)² / ((aᵀa)(bᵀb)) (structure::mac) of the two
// point vectors: independent of scale and sign, 1 for the same shape.
//
// Pairing: 1) the measured modes with shape points are paired by the best MAC: the (measured,
// predicted) pair of largest MAC first, then the largest among the rest, and so on;
// 2) each predicted mode is named by its dominant Ritz coordinate (the largest |q_i| √M_ii,
// i.e. the largest share of the modal kinetic energy), "1B", "1T", "2B", "2T", "1C"
// (chordwise); a remaining measured mode whose label is one of these is paired with the
// predicted mode of that name; 3) the rest are paired in ascending frequency with the
// remaining predicted modes. MAC is given wherever a measured shape exists (shape points, or a
// shape in Ritz coordinates passed in measuredShapes), else absent: "no measured mode shape".
#include "core/lab/LabRecords.h"
#include "core/structure/RitzModes.h"
#include "core/structure/StructuralModel.h"

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flutter::correlation {

struct ModeComparison {
    std::string label;          // the measured mode's label
    std::string predictedMode;  // name of the paired predicted mode ("1st torsion"), "" if none
    std::optional<double> predictedHz, measuredHz;
    std::optional<double> mac;  // only with a measured shape
    bool pairedByMac = false;   // paired by the best MAC (else by label or frequency order)
    std::string missingReason;  // why predictedHz or mac is absent
};

// "1B", "1T", "2B", "2T", "1C".
std::string shortModeLabel(structure::RitzModeSet::Kind k);

struct PredictedMode {
    std::string label;  // short label of the dominant coordinate
    std::string name;   // RitzModeSet::name
    double frequencyHz = 0;
    Eigen::VectorXd shape;  // Ritz coordinates (M-normalised)
};
std::vector<PredictedMode> predictedModes(const structure::StructuralModel& model);

// The predicted shape q (Ritz coordinates) at the measured points, w(x, c/2 − y) [m per unit q].
Eigen::VectorXd sampleAtPoints(const structure::StructuralModel& model, const Eigen::VectorXd& q,
                               const std::vector<lab::ModeShapePoint>& points);
// MAC of the measured points' amplitudes against q sampled there; InputError when there is no
// point or every amplitude is zero.
double shapeMac(const structure::StructuralModel& model, const Eigen::VectorXd& q,
                const std::vector<lab::ModeShapePoint>& points);

// One row per measured mode, in the test's order. measuredShapes (optional) maps a measured
// label to its shape in the model's Ritz coordinates.
std::vector<ModeComparison>
correlateModes(const structure::StructuralModel& model, const lab::VibrationTest& test,
               const std::map<std::string, Eigen::VectorXd>& measuredShapes = {});

}  // namespace flutter::correlation
