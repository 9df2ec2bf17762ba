#pragma once
#include "core/structure/StructuralModel.h"

#include <Eigen/Core>
#include <vector>

namespace flutter::structure {

// w(x, y) of modal amplitudes q sampled on a regular nx × ny grid over the plate.
// x runs from the clamp (x[0] = 0) to the tip, y from the trailing edge (-c/2) to the leading
// edge (+c/2); the grid is marked clamped (see nodeLines).
struct ModeGrid {
    std::vector<double> x, y;  // [m]
    Eigen::MatrixXd w;         // w(j, i) at (x[i], y[j]) [m]
    // The first column x[0] lies on a clamped edge, where w ≡ 0 for every mode by the boundary
    // condition (model.md §3). The clamp itself is not a node line of interest.
    bool clampedFirstColumn = false;
};
ModeGrid sampleModeShape(const StructuralModel& model, const Eigen::VectorXd& q, int nx = 61,
                         int ny = 21);

// Node lines: the zero set of w by marching squares (linear interpolation on the cell edges,
// saddle cells resolved by the cell-centre average), segments joined into polylines [m].
// A grid value of exactly 0 counts as positive.
// On a clamped grid the clamped edge is excluded: w vanishes identically there, and next to it
// w ≈ ξ a(η) + ξ² b(η) where a comes only from the seed's chordwise function ξ(1 − ξ), which
// violates the root-slope condition (RitzModes.h), so the sign of w changes across the chord in
// a boundary layer of width ~|a/b| at the clamp (up to 3.4e-3 l for P-0290's 1st bending, q4/q0 =
// −0.018) — an artefact of the kinematically inadmissible function, not a node line. The clamp
// column therefore takes the signs and values of the first interior column x[1]: node lines are
// resolved at grid scale off the clamp, and a line that reaches the clamp (1st torsion's
// mid-chord line) is continued straight to x = 0; nothing is reported along the clamp itself.
using Polyline = std::vector<Eigen::Vector2d>;
std::vector<Polyline> nodeLines(const ModeGrid& grid);

// Modal assurance criterion (aᵀb)² / ((aᵀa)(bᵀb)) ∈ [0, 1]; the weighted form uses aᵀWb.
double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::MatrixXd& weight);

}  // namespace flutter::structure
