#pragma once
// Strain-gauge Wheatstone bridges: amplifier volts -> bridge ratio (V/V, mV/V) -> strain.
// Equations (docs/calibration.md; Vishay Micro-Measurements Tech Note TN-507):
//
//   V_r = V_out / (G V_ex)                         bridge ratio of the balanced bridge [V/V]
//   quarter bridge (1 active arm):  eps = 4 V_r / (GF (1 - 2 V_r)) * (1 + R_L/R_g)
//   half bridge, adjacent arms, equal and opposite strains (bending):
//                                   eps = 2 V_r / GF * (1 + R_L/R_g)
//   full bridge, four active arms, +eps,-eps,+eps,-eps (bending, or a torsion shear pair):
//                                   eps = V_r / GF
//
// Sign convention: V_r > 0 for tension in the arm-1 gauge. TN-507 defines V_r with the
// opposite sign and writes the quarter bridge as eps = -4 V_r / (GF (1 + 2 V_r)); the two are
// the same equation with V_r -> -V_r. The quarter-bridge form is exact (no linearisation): see
// wheatstoneRatio() and the derivation in docs/calibration.md. R_L is the resistance of one
// lead wire of a three-wire connection (0 for none).
// For a full bridge of 90-degree shear rosettes (the torsion bridge, EA-06-250TK), eps is the
// strain along each gauge's +-45 degree axis and the engineering shear strain is gamma = 2 eps.
#include <string>

namespace flutter::calibration {

enum class BridgeType {
    Quarter,  // one active gauge, three completion resistors
    Half,     // two active gauges in adjacent arms, equal and opposite strain (bending pair)
    Full,     // four active gauges, alternating sign (+,-,+,-)
};

std::string toString(BridgeType t);                     // "quarter", "half", "full"
BridgeType bridgeTypeFromString(const std::string& s);  // throws InputError

struct BridgeConfig {
    BridgeType type = BridgeType::Half;
    double gaugeFactor = 2.0;           // GF, dimensionless
    double excitationV = 5.0;           // V_ex [V]
    double amplifierGain = 1000.0;      // G, V/V between bridge output and recorded volts
    double gaugeResistanceOhm = 120.0;  // R_g
    double leadResistanceOhm = 0.0;     // R_L per lead (three-wire quarter/half bridge)

    // Throws InputError naming the bad field.
    void validate() const;
};

// V_r = V_out / (G V_ex) [V/V].
double bridgeRatio(double amplifierOutputV, const BridgeConfig& cfg);
// Same in mV/V.
double bridgeMvPerV(double amplifierOutputV, const BridgeConfig& cfg);
// Strain from the bridge ratio (equations above). Throws InputError where the quarter-bridge
// inversion is undefined (V_r >= 1/2).
double strainFromRatio(double ratio, const BridgeConfig& cfg);
// Strain from recorded amplifier volts.
double strainFromVolts(double amplifierOutputV, const BridgeConfig& cfg);

// Forward model (for simulation and for the tests): the exact bridge ratio for a strain eps in
// the active gauges (dR/R = GF eps in each, sign pattern of the bridge type, lead resistance in
// series with each active arm and with its adjacent completion arm), and the recorded volts.
double ratioFromStrain(double strain, const BridgeConfig& cfg);
double voltsFromStrain(double strain, const BridgeConfig& cfg);

// Exact Wheatstone output ratio V_out/V_ex of arms R1..R4, with R1-R2 one half-bridge divider
// and R4-R3 the other (R1 and R4 on the same excitation terminal):
//   V_out / V_ex = R1/(R1+R2) - R4/(R3+R4).
double wheatstoneRatio(double r1, double r2, double r3, double r4);

}  // namespace flutter::calibration
