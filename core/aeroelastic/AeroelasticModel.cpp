#include "core/aeroelastic/AeroelasticModel.h"

#include "core/aero/AeroSetJson.h"
#include "core/aero/StallFourier.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/numerics/GaussLegendre.h"

#include <cmath>

namespace flutter::aeroelastic {

namespace {
using Poly = std::vector<double>;  // Σ c_j t^j

Poly multiply(const Poly& a, const Poly& b) {
    Poly r(a.size() + b.size() - 1, 0.0);
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
    return r;
}

void addTo(Poly& a, const Poly& b, double w = 1) {
    if (a.size() < b.size()) a.resize(b.size(), 0.0);
    for (size_t j = 0; j < b.size(); ++j) a[j] += w * b[j];
}

// Σ c_j x^j with x = sign (anchor + t), as a polynomial in t.
Poly substitute(const Poly& c, double sign, double anchor) {
    Poly r{0.0}, power{1.0};
    const Poly x{sign * anchor, sign};
    for (size_t j = 0; j < c.size(); ++j) {
        addTo(r, power, c[j]);
        power = multiply(power, x);
    }
    return r;
}

// The static polar as pieces (AeroelasticModel::dragPieces): on each piece of the lift curve —
// attached on [−α_1, 0] and [0, α_1] (anchor 0, C_Ls = a0 α), each stall region and its odd
// image (anchor ±α_i, C_Ls = a0 α − ΔC(α) with ΔC's piece from aero::stallPieces) — C_Ls² /(π AR)
// plus the profile drag Σ c_j |α|^j re-expanded about the piece's anchor (|α| = ±(anchor + t)).
std::vector<aero::PolynomialPiece> dragPolarPieces(const aero::StaticCurve& lift,
                                                   const aero::DragModel& drag) {
    const double a1 = lift.stallAngle();  // +∞ without a stall region
    std::vector<aero::PolynomialPiece> ds = aero::stallPieces(lift);
    ds.push_back({0.0, a1, 0.0, {0.0}});
    ds.push_back({-a1, 0.0, 0.0, {0.0}});
    std::vector<aero::PolynomialPiece> out;
    for (const aero::PolynomialPiece& d : ds) {
        Poly cl{lift.a0() * d.anchor, lift.a0()};
        addTo(cl, d.coeffs, -1.0);
        const double sign = d.lo >= 0 ? 1.0 : -1.0;
        Poly cd = substitute(drag.coeffs, sign, d.anchor);
        if (drag.aspectRatio > 0) addTo(cd, multiply(cl, cl), 1 / (units::kPi * drag.aspectRatio));
        out.push_back({d.lo, d.hi, d.anchor, cd});
    }
    return out;
}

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
    dragPieces_ = dragPolarPieces(curves_->lift, curves_->drag);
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
