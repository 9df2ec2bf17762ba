#include "core/aeroelastic/AeroelasticConfig.h"

#include "core/common/Error.h"

namespace flutter::aeroelastic {

void AeroelasticConfig::validate() const {
    if (modes < 1 || modes > 5) throw InputError("modes", std::to_string(modes), "must be 1..5");
    if (gaussPoints < 2 || gaussPoints > 64)
        throw InputError("gauss_points", std::to_string(gaussPoints), "must be 2..64");
    requirePositive("air_density", airDensity);
    requirePositive("air_viscosity", airViscosity);
    requirePositive("fairing_bending_knockdown", fairingBendingKnockdown);
    requirePositive("fairing_torsion_knockdown", fairingTorsionKnockdown);
    if (cubicTorsion) requireFinite("cubic_torsion", *cubicTorsion);
    if (curveSet.empty()) throw InputError("curve_set", "", "must name a curve set or a JSON file");
    if (oneraSet.empty())
        throw InputError("onera_set", "", "must name a coefficient set or a JSON file");
}

}  // namespace flutter::aeroelastic
