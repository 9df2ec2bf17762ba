#include "core/aeroelastic/AeroelasticModel.h"

#include "core/aero/AeroSetJson.h"
#include "core/common/Error.h"
#include "core/laminate/Material.h"
#include "core/numerics/GaussLegendre.h"

#include <cmath>

namespace flutter::aeroelastic {

namespace {
structure::StructuralModel buildFor(const structure::Specimen& s,
                                    const laminate::MaterialLibrary& lib,
                                    const AeroelasticConfig& c) {
    c.validate();
    structure::StructuralOptions o;
    o.modes = c.modes;
    o.gaussPoints = c.gaussPoints;
    o.fairingBendingKnockdown = c.fairingBendingKnockdown;
    o.fairingTorsionKnockdown = c.fairingTorsionKnockdown;
    o.cubicStiffening = c.cubicStiffening;
    o.cubicTorsion = c.cubicTorsion;
    return structure::buildStructuralModel(s, lib, o);
}
}  // namespace

AeroelasticModel::AeroelasticModel(const structure::Specimen& s, const AeroelasticConfig& c)
    : structure_(buildFor(s, laminate::MaterialLibrary::bundled(), c)), config_(c) {
    init();
}

AeroelasticModel::AeroelasticModel(const structure::Specimen& s,
                                   const laminate::MaterialLibrary& lib, const AeroelasticConfig& c)
    : structure_(buildFor(s, lib, c)), config_(c) {
    init();
}

AeroelasticModel::AeroelasticModel(structure::StructuralModel m, const AeroelasticConfig& c)
    : structure_(std::move(m)), config_(c) {
    config_.modes = structure_.size();
    config_.validate();
    init();
}

void AeroelasticModel::init() {
    curves_ = std::make_shared<aero::StaticCurveSet>(aero::resolveCurveSet(config_.curveSet));
    if (config_.inducedDrag && curves_->drag.aspectRatio == 0)
        curves_->drag.aspectRatio = aspectRatio();
    if (!config_.inducedDrag) curves_->drag.aspectRatio = 0;
    prepared_ = std::make_shared<aero::PreparedCurves>(*curves_);
    dragPieces_ = aero::dragPieces(curves_->drag);
    onera_ = aero::resolveOnera(config_.oneraSet);
    angleFactor_ = config_.finiteSpanReduction
                       ? aero::finiteSpanAngle(1.0, curves_->lift.a0(), aspectRatio())
                       : 1.0;
    cubic_ = config_.cubicStiffening ? structure_.cubicTorsion : 0.0;
    if (config_.cubicStiffening && (cubic_ == 0 || structure_.torsionIndex < 0))
        throw InputError("cubic_stiffening", "on",
                         "needs a torsion mode and a fitted or given K22^C");

    // Spanwise stations: Gauss–Legendre per span segment [0, ξs], [ξs, 1] (the fairing's start),
    // the same split the structure uses.
    const double l = structure_.length, c = structure_.chord;
    std::vector<std::pair<double, double>> segments{{0.0, 1.0}};
    if (structure_.hasFairing && structure_.fairingStart > 0 && structure_.fairingStart < 1)
        segments = {{0.0, structure_.fairingStart}, {structure_.fairingStart, 1.0}};
    const int n = size();
    for (auto [a, b] : segments) {
        const GaussRule r = gaussLegendre(config_.gaussPoints, a, b);
        for (size_t k = 0; k < r.x.size(); ++k) {
            StripStation st;
            st.xi = r.x[k];
            st.weight = r.w[k] * l;
            st.liftFactor = config_.spanwiseLiftDrop ? aero::spanwiseLiftFactor(st.xi) : 1.0;
            st.heave.resize(n);
            st.pitch.resize(n);
            for (int i = 0; i < n; ++i) {
                const double phi = structure_.modes.phi(i, st.xi);
                st.heave[i] = phi * structure_.modes.psi(i, 0.25);
                st.pitch[i] = phi * structure_.modes.psi(i, 0.25, 1) / c;
            }
            stations_.push_back(std::move(st));
        }
    }
}

Eigen::VectorXd AeroelasticModel::tipDeflectionShape() const {
    Eigen::VectorXd s(size());
    for (int i = 0; i < size(); ++i)
        s[i] = structure_.modes.phi(i, 1.0) * structure_.modes.psi(i, 0.0);
    return s;
}

Eigen::VectorXd AeroelasticModel::tipTwistShape() const {
    Eigen::VectorXd s(size());
    for (int i = 0; i < size(); ++i)
        s[i] = structure_.modes.phi(i, 1.0) * structure_.modes.psi(i, 0.0, 1) / structure_.chord;
    return s;
}

double AeroelasticModel::tipDeflection(const Eigen::VectorXd& q) const {
    return tipDeflectionShape().dot(q);
}

double AeroelasticModel::tipTwist(const Eigen::VectorXd& q) const {
    const double t = tipTwistShape().dot(q);
    return config_.exactAngle ? std::atan(t) : t;
}

}  // namespace flutter::aeroelastic
