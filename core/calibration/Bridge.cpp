#include "core/calibration/Bridge.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>

namespace flutter::calibration {

std::string toString(BridgeType t) {
    switch (t) {
    case BridgeType::Quarter: return "quarter";
    case BridgeType::Half: return "half";
    case BridgeType::Full: return "full";
    }
    return "half";
}

BridgeType bridgeTypeFromString(const std::string& s) {
    if (s == "quarter") return BridgeType::Quarter;
    if (s == "half" || s == "two-arm") return BridgeType::Half;
    if (s == "full" || s == "four-arm") return BridgeType::Full;
    throw InputError("bridge type", s, "must be quarter, half (two-arm) or full (four-arm)");
}

void BridgeConfig::validate() const {
    requirePositive("gauge factor", gaugeFactor);
    requirePositive("bridge excitation [V]", excitationV);
    requireFinite("amplifier gain", amplifierGain);
    if (amplifierGain == 0.0) throw InputError("amplifier gain", "0", "must not be zero");
    requirePositive("gauge resistance [ohm]", gaugeResistanceOhm);
    requireFinite("lead resistance [ohm]", leadResistanceOhm);
    if (leadResistanceOhm < 0)
        throw InputError("lead resistance [ohm]", InputError::str(leadResistanceOhm),
                         "must not be negative");
}

double bridgeRatio(double v, const BridgeConfig& cfg) {
    cfg.validate();
    requireFinite("amplifier output [V]", v);
    return v / (cfg.amplifierGain * cfg.excitationV);
}

double bridgeMvPerV(double v, const BridgeConfig& cfg) {
    return units::ratioToMvPerV(bridgeRatio(v, cfg));
}

double strainFromRatio(double vr, const BridgeConfig& cfg) {
    cfg.validate();
    requireFinite("bridge ratio [V/V]", vr);
    const double lead = 1.0 + cfg.leadResistanceOhm / cfg.gaugeResistanceOhm;
    switch (cfg.type) {
    case BridgeType::Quarter:
        if (!(vr < 0.5))
            throw InputError("bridge ratio [V/V]", InputError::str(vr),
                             "must be below 0.5 for a quarter bridge");
        return 4.0 * vr / (cfg.gaugeFactor * (1.0 - 2.0 * vr)) * lead;
    case BridgeType::Half: return 2.0 * vr / cfg.gaugeFactor * lead;
    case BridgeType::Full: return vr / cfg.gaugeFactor;
    }
    return 0.0;
}

double strainFromVolts(double v, const BridgeConfig& cfg) {
    return strainFromRatio(bridgeRatio(v, cfg), cfg);
}

double wheatstoneRatio(double r1, double r2, double r3, double r4) {
    requirePositive("bridge arm R1", r1);
    requirePositive("bridge arm R2", r2);
    requirePositive("bridge arm R3", r3);
    requirePositive("bridge arm R4", r4);
    return r1 / (r1 + r2) - r4 / (r3 + r4);
}

double ratioFromStrain(double eps, const BridgeConfig& cfg) {
    cfg.validate();
    requireFinite("strain", eps);
    const double rg = cfg.gaugeResistanceOhm, rl = cfg.leadResistanceOhm;
    const double x = cfg.gaugeFactor * eps;  // dR/R of an active gauge
    switch (cfg.type) {
    case BridgeType::Quarter:  // R1 active (+ lead), R2 completion (+ lead), R3 = R4 = R_g
        return wheatstoneRatio(rg * (1 + x) + rl, rg + rl, rg, rg);
    case BridgeType::Half:  // R1 = +eps, R2 = -eps (each with a lead), R3 = R4 = R_g
        return wheatstoneRatio(rg * (1 + x) + rl, rg * (1 - x) + rl, rg, rg);
    case BridgeType::Full:  // R1, R3 = +eps; R2, R4 = -eps
        return wheatstoneRatio(rg * (1 + x), rg * (1 - x), rg * (1 + x), rg * (1 - x));
    }
    return 0.0;
}

double voltsFromStrain(double eps, const BridgeConfig& cfg) {
    return ratioFromStrain(eps, cfg) * cfg.amplifierGain * cfg.excitationV;
}

}  // namespace flutter::calibration
