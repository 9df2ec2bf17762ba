#pragma once
#include "core/laminate/LaminateStiffness.h"
#include "core/laminate/Material.h"
#include "core/structure/RitzModes.h"
#include "core/structure/Specimen.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace flutter::structure {

struct StructuralOptions {
    int modes = 5;                       // 1..5, the seed's order (RitzModeSet)
    int gaussPoints = 12;                // per direction and per span segment
    double fairingBendingKnockdown = 1;  // multiplies the foam's D11 and D12 (chordwise slits)
    double fairingTorsionKnockdown = 1;  // multiplies the foam's D66
    bool cubicStiffening = false;        // use K22^C (2-13)
    std::optional<double> cubicTorsion;  // K22^C override [N/m³]; else the specimen's fitted value
    void validate() const;
};

// The Rayleigh–Ritz model of one specimen: w(x, y, t) = Σ φ_i(x/l) ψ_i(y/c) q_i(t), q_i in metres.
struct StructuralModel {
    std::string specimenCode;
    RitzModeSet modes;
    Eigen::MatrixXd K, M;  // (2-7), (2-8): N/m and kg
    double length = 0, chord = 0;
    double cubicTorsion = 0;  // K22^C [N/m³], generalised, acts on the 1st torsion coordinate
    int torsionIndex = -1;    // index of the 1st torsion coordinate (1), -1 if modes < 2
    laminate::LaminateStiffness laminate;  // the plate alone
    double beta = 0;                       // (2-15), from the plate's D11, D66
    bool hasFairing = false;
    double fairingStart = 1.0 / 6.0;    // ξ where the fairing begins (span split point)
    std::vector<std::string> warnings;  // e.g. unsymmetric laminate, assumed material data

    int size() const { return modes.size(); }

    // Shape vectors over the modes at (ξ, η): w = shape·q, ∂w/∂y = slopeShape·q, ...
    Eigen::VectorXd shape(double xi, double eta) const;       // γ_i = φ_i ψ_i
    Eigen::VectorXd slopeShape(double xi, double eta) const;  // ∂γ_i/∂y = φ_i ψ_i'/c [1/m]

    // Physical fields for modal amplitudes q [m]: w [m] and θ = ∂w/∂y [rad] at x [m], y [m].
    double deflection(const Eigen::VectorXd& q, double x, double y) const;
    double pitch(const Eigen::VectorXd& q, double x, double y) const;
    // Strip-theory quantities: h = w(x, +c/4), θ = ∂w/∂y at (x, +c/4) (model.md §1).
    double heave(const Eigen::VectorXd& q, double x) const { return deflection(q, x, chord / 4); }
    double pitchAtQuarterChord(const Eigen::VectorXd& q, double x) const {
        return pitch(q, x, chord / 4);
    }
};

// Builds K and M (model.md §4): plate D and m over the whole planform, plus the NACA fairing
// from ξ = fairingStart to the tip, by Gauss–Legendre in ξ (per span segment [0, ξs], [ξs, 1];
// plates without a fairing are split at 1/6 too; thin torsion boundary layers, f > 40, get
// their own segments) and in η (see NacaFairing for the foam's chord rule). The plate's
// thickness is the specimen's measured one when given (ply thickness = measured / plies).
// β and the mode shapes come from the plate alone, as in the seed. Throws InputError.
//
// For strip theory: h_i(ξ) = shape(ξ, 0.25)(i), θ_i(ξ) = slopeShape(ξ, 0.25)(i), so that
// h = Σ h_i q_i and θ = Σ θ_i q_i at any Gauss station.
StructuralModel buildStructuralModel(const Specimen& specimen,
                                     const laminate::MaterialLibrary& materials,
                                     const StructuralOptions& options = {});

// Tip outputs (model.md §5): mid-chord deflection Σ q_i φ_i(1) ψ_i(0) [m] and twist
// Σ q_i φ_i(1) ψ_i'(0)/c [rad] (atan of it when exactAngle).
double tipDeflection(const StructuralModel& model, const Eigen::VectorXd& q);
double tipTwist(const StructuralModel& model, const Eigen::VectorXd& q, bool exactAngle = false);

}  // namespace flutter::structure
