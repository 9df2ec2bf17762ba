#pragma once
// One configuration shared by every aeroelastic analysis (U-g, steady, harmonic balance, time
// marching), so that their results can be compared (model.md §6, default configuration table).
#include <optional>
#include <string>

namespace flutter::aeroelastic {

struct AeroelasticConfig {
    std::string curveSet = "appendix-c-wing";  // built-in name or JSON file (aero::resolveCurveSet)
    std::string oneraSet = "appendix-d";       // built-in name or JSON file (aero::resolveOnera)
    bool spanwiseLiftDrop = true;              // (C-2) C_L3D = 1.11 (1 − ξ⁹) C_L2D
    bool finiteSpanReduction = false;          // (C-3) every angle × 1/(1 + a0L/(π AR))
    bool drag = true;                          // drag in the modal forces (2-72)
    bool inducedDrag = true;  // C_Ls²/(π AR), AR = 2l/c, when the curve set has no AR of its own
    bool exactAngle = false;  // tip twist reported as atan
    bool cubicStiffening = false;        // K22^C (2-13), needs a fitted or given value
    std::optional<double> cubicTorsion;  // K22^C override [N/m³]
    int modes = 2;                       // 1..5 in the seed's order (2 = 1st bending + 1st torsion)
    int gaussPoints = 12;                // per direction and per span segment
    double airDensity = 1.226;           // ρ [kg/m³]
    double airViscosity = 1.78e-5;       // μ [Pa s]
    double fairingBendingKnockdown = 1, fairingTorsionKnockdown = 1;  // StructuralOptions

    // Throws InputError naming the field, value and rule.
    void validate() const;
};

}  // namespace flutter::aeroelastic
