#pragma once
// The structural Ritz model of a specimen together with the strip aerodynamics' data: the
// resolved curves and ONERA coefficients and the spanwise Gauss stations (model.md §6, §9).
#include "core/aero/OneraCoefficients.h"
#include "core/aero/SectionHarmonicBalance.h"
#include "core/aero/StaticCurve.h"
#include "core/aeroelastic/AeroelasticConfig.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "core/structure/StructuralModel.h"

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace flutter::aeroelastic {

// One spanwise Gauss station of the strip theory.
struct StripStation {
    double xi = 0;          // x/l
    double weight = 0;      // quadrature weight in x [m]
    double liftFactor = 1;  // (C-2) 1.11 (1 − ξ⁹), or 1 when the drop is off
    Eigen::VectorXd heave;  // h = heave·q: γ_i(ξ, +1/4) = φ_i ψ_i(1/4) (quarter-chord deflection)
    Eigen::VectorXd pitch;  // θ = pitch·q: φ_i ψ_i'(1/4)/c [1/m]
};

class AeroelasticModel {
public:
    // Builds the structure with config.modes modes; throws InputError on bad input.
    AeroelasticModel(const structure::Specimen& specimen, const AeroelasticConfig& config = {});
    // The same with a given material library (the CLI's lookup).
    AeroelasticModel(const structure::Specimen& specimen,
                     const laminate::MaterialLibrary& materials, const AeroelasticConfig& config);
    // Uses a given structural model (its size sets the number of modes).
    AeroelasticModel(structure::StructuralModel structure, const AeroelasticConfig& config = {});

    const structure::StructuralModel& structure() const { return structure_; }
    const AeroelasticConfig& config() const { return config_; }
    const aero::StaticCurveSet& curves() const { return *curves_; }
    const aero::PreparedCurves& preparedCurves() const { return *prepared_; }
    // The static drag polar C_D(α) = C_D0(α) + C_Ls(α)²/(π AR) (C-1), (C-4) as polynomial pieces
    // over the α axis, C_Ls the static curve's lift before the spanwise drop (model.md §11:
    // drag has no lag, in every analysis); the induced part is left out when the curve set
    // has no aspect ratio and config.inducedDrag is off.
    const std::vector<aero::PolynomialPiece>& dragPieces() const { return dragPieces_; }
    const aero::OneraCoefficients& onera() const { return onera_; }
    const std::vector<StripStation>& stations() const { return stations_; }

    int size() const { return structure_.size(); }
    double semiChord() const { return structure_.chord / 2; }
    double chord() const { return structure_.chord; }
    double length() const { return structure_.length; }
    double aspectRatio() const { return 2 * structure_.length / structure_.chord; }
    double rho() const { return config_.airDensity; }
    double reynolds(double velocity) const {
        return rho() * velocity * chord() / config_.airViscosity;
    }
    // Multiplier of every angle from (C-3), 1 when off.
    double angleFactor() const { return angleFactor_; }
    // K22^C [N/m³] in use (0 when cubic stiffening is off).
    double cubicTorsion() const { return cubic_; }
    int torsionIndex() const { return structure_.torsionIndex; }

    // Tip outputs (model.md §5): mid-chord deflection [m], twist [rad] (atan when exactAngle).
    double tipDeflection(const Eigen::VectorXd& q) const;
    double tipTwist(const Eigen::VectorXd& q) const;
    // The same as linear functionals of q (gradients), for amplitudes of harmonics.
    Eigen::VectorXd tipDeflectionShape() const;
    Eigen::VectorXd tipTwistShape() const;

private:
    void init();
    structure::StructuralModel structure_;
    AeroelasticConfig config_;
    std::shared_ptr<aero::StaticCurveSet> curves_;
    std::shared_ptr<aero::PreparedCurves> prepared_;
    std::vector<aero::PolynomialPiece> dragPieces_;
    aero::OneraCoefficients onera_;
    std::vector<StripStation> stations_;
    double angleFactor_ = 1, cubic_ = 0;
};

}  // namespace flutter::aeroelastic
