#include "core/structure/StructuralModel.h"

#include "core/common/Error.h"
#include "core/numerics/GaussLegendre.h"
#include "core/structure/NacaFairing.h"

#include <Eigen/Dense>
#include <cmath>

namespace flutter::structure {

void StructuralOptions::validate() const {
    if (modes < 1 || modes > 5)
        throw InputError("modes", std::to_string(modes), "must lie in 1..5");
    if (gaussPoints < 2 || gaussPoints > 64)
        throw InputError("Gauss points", std::to_string(gaussPoints), "must lie in 2..64");
    auto factor = [](const char* n, double v) {
        if (!(v >= 0 && v <= 1)) throw InputError(n, InputError::str(v), "must lie in [0, 1]");
    };
    factor("fairing bending knock-down", fairingBendingKnockdown);
    factor("fairing torsion knock-down", fairingTorsionKnockdown);
    if (cubicTorsion) {
        requireFinite("K22^C", *cubicTorsion);
        if (*cubicTorsion < 0)
            throw InputError("K22^C", InputError::str(*cubicTorsion), "must not be negative");
    }
}

namespace {

// Adds ∬ over [xi0, xi1] × chord rule of (κ_i^T D κ_j, m γ_i γ_j) with κ = (γ,xx, γ,yy, 2γ,xy)
// (2-7), (2-8). D(η) and m(η) do not vary along a segment.
template <class Layer>
void addLayer(StructuralModel& s, double xi0, double xi1, int nx, const GaussRule& chord,
              const Layer& layer) {
    const int n = s.size();
    const double l = s.length, c = s.chord;
    const GaussRule gx = gaussLegendre(nx, xi0, xi1);
    Eigen::MatrixXd kap(3, n);
    Eigen::VectorXd gam(n);
    for (size_t b = 0; b < chord.x.size(); ++b) {
        const double eta = chord.x[b];
        Eigen::Matrix3d D;
        double m;
        layer(eta, D, m);
        for (size_t a = 0; a < gx.x.size(); ++a) {
            const double xi = gx.x[a], w = gx.w[a] * chord.w[b] * l * c;  // dA = l c dξ dη
            for (int i = 0; i < n; ++i) {
                const double p0 = s.modes.phi(i, xi, 0), p1 = s.modes.phi(i, xi, 1),
                             p2 = s.modes.phi(i, xi, 2);
                const double q0 = s.modes.psi(i, eta, 0), q1 = s.modes.psi(i, eta, 1),
                             q2 = s.modes.psi(i, eta, 2);
                kap(0, i) = p2 * q0 / (l * l);
                kap(1, i) = p0 * q2 / (c * c);
                kap(2, i) = 2 * p1 * q1 / (l * c);
                gam(i) = p0 * q0;
            }
            s.K.noalias() += w * kap.transpose() * D * kap;
            s.M.noalias() += (w * m) * gam * gam.transpose();
        }
    }
}

// Span segments: [0, ξs], [ξs, 1], and, when the torsion modes' boundary layers e^{-fξ}
// (root) and e^{-f(1-ξ)} (tip) are thin (f > 40, β ≲ 6e-4), further splits at 10/f and
// 1 - 10/f so that each layer gets its own Gauss points (β = 1e-4 has f ≈ 100). The
// bundled specimens (f ≤ 17) keep the two segments.
std::vector<double> spanCuts(const StructuralModel& s) {
    const int n = s.size();
    const double xs = s.fairingStart;
    const double fMax = n >= 4 ? s.modes.f(2) : n >= 2 ? s.modes.f(1) : 0.0;
    const double layerWidth = fMax > 40 ? 10.0 / fMax : 0.0;
    std::vector<double> cuts = {0.0};
    if (layerWidth > 0 && layerWidth < (xs > 0 ? xs : 1.0) - 0.05) cuts.push_back(layerWidth);
    if (xs > 0) cuts.push_back(xs);
    if (layerWidth > 0 && 1.0 - layerWidth > xs + 0.05) cuts.push_back(1.0 - layerWidth);
    cuts.push_back(1.0);
    return cuts;
}

// Adds the foam fairing over the segments from ξs on (model.md §4), its stiffness knocked
// down by the options.
void addFairing(StructuralModel& s, const Specimen& sp, const laminate::MaterialLibrary& lib,
                const StructuralOptions& opt, const std::vector<double>& cuts) {
    const laminate::IsotropicMaterial& foam = lib.foam(sp.fairingMaterial);
    if (foam.status == laminate::MaterialStatus::Assumed)
        s.warnings.push_back("fairing material '" + foam.name +
                             "' has assumed (not measured) properties");
    const laminate::ReducedStiffness qs = laminate::reducedStiffness(foam);
    Eigen::Matrix3d Qs = laminate::rotatedStiffness(qs, 0.0);
    Qs(0, 0) *= opt.fairingBendingKnockdown;
    Qs(0, 1) *= opt.fairingBendingKnockdown;
    Qs(1, 0) *= opt.fairingBendingKnockdown;
    Qs(2, 2) *= opt.fairingTorsionKnockdown;
    const double tGe = s.laminate.thickness;
    const NacaFairing section(sp.thicknessRatio * sp.chord, tGe);
    auto layer = [&](double eta, Eigen::Matrix3d& Dl, double& m) {
        // model.md §4: m = ρ_s (t - t_GE), D = Q^s · 2[z_s³ - (t_GE/2)³]/3 (zero where no foam)
        const double zs = std::max(section.halfThickness(eta), tGe / 2);
        Dl = Qs * (2.0 * (zs * zs * zs - tGe * tGe * tGe / 8) / 3.0);
        m = foam.density * section.foamThickness(eta);
    };
    const GaussRule foamChord = section.chordRule(opt.gaussPoints);
    for (size_t k = 0; k + 1 < cuts.size(); ++k)
        if (cuts[k] >= s.fairingStart)
            addLayer(s, cuts[k], cuts[k + 1], opt.gaussPoints, foamChord, layer);
}

// K22^C of the cubic torsional stiffening (2-13): the options' value, else the specimen's.
void setCubicTorsion(StructuralModel& s, const Specimen& sp, const StructuralOptions& opt) {
    if (s.torsionIndex < 0)
        throw InputError("modes", std::to_string(s.size()),
                         "cubic stiffening needs the 1st torsion mode (modes >= 2)");
    if (opt.cubicTorsion) {
        s.cubicTorsion = *opt.cubicTorsion;
    } else if (sp.cubicTorsionStiffness) {
        // A fitted K22^C belongs to the mode basis it was fitted in (Specimen.h).
        if (sp.cubicTorsionModes && *sp.cubicTorsionModes != s.size())
            throw InputError("specimen " + sp.code + " K22^C",
                             InputError::str(*sp.cubicTorsionStiffness),
                             "was fitted in a " + std::to_string(*sp.cubicTorsionModes) +
                                 "-mode model and this model has " + std::to_string(s.size()) +
                                 " modes; K22^C depends on the mode basis: fit it again with " +
                                 std::to_string(s.size()) + " modes, or give a value");
        s.cubicTorsion = *sp.cubicTorsionStiffness;
    } else
        throw InputError(
            "specimen " + sp.code + " K22^C", "(none)",
            "cubic stiffening needs a K22^C: none is stored with the specimen (fit one from a "
            "couple test by calibration, or give a value)");
}

}  // namespace

StructuralModel buildStructuralModel(const Specimen& sp, const laminate::MaterialLibrary& lib,
                                     const StructuralOptions& opt) {
    sp.validate();
    opt.validate();
    StructuralModel s;
    s.specimenCode = sp.code;
    s.length = sp.freeLength;
    s.chord = sp.chord;
    const laminate::Layup layup = laminate::parseLayup(sp.layup);
    if (sp.plies > 0 && layup.plies() != sp.plies)
        throw InputError("specimen " + sp.code + " layup", sp.layup,
                         "expands to " + std::to_string(layup.plies()) +
                             " plies, the specimen has " + std::to_string(sp.plies));
    const laminate::PlyMaterial& ply = lib.ply(sp.plyMaterial);
    const double tPly = sp.measuredThickness ? *sp.measuredThickness / layup.plies() : 0.0;
    s.laminate = laminate::laminateStiffness(layup, ply, tPly);
    if (s.laminate.unsymmetric) s.warnings.push_back(s.laminate.warning);
    if (ply.status == laminate::MaterialStatus::Assumed)
        s.warnings.push_back("ply material '" + ply.name +
                             "' has assumed (not measured) properties");
    const Eigen::Matrix3d& D = s.laminate.D;
    s.beta = D(0, 0) * s.chord * s.chord / (48 * D(2, 2) * s.length * s.length);  // (2-15)
    s.modes = RitzModeSet(opt.modes, s.beta);
    const int n = opt.modes;
    s.torsionIndex = n >= 2 ? 1 : -1;
    s.K = Eigen::MatrixXd::Zero(n, n);
    s.M = Eigen::MatrixXd::Zero(n, n);

    s.hasFairing = sp.hasFairing();
    s.fairingStart = s.hasFairing ? sp.fairingStart : 1.0 / 6.0;
    const int ng = opt.gaussPoints;
    // The plate: uniform D and m; the Gauss rule in η is exact for its polynomial integrands.
    const GaussRule plateChord = gaussLegendre(ng, -0.5, 0.5);
    const double mPlate = s.laminate.massPerArea;
    auto plate = [&](double, Eigen::Matrix3d& Dl, double& m) {
        Dl = D;
        m = mPlate;
    };
    const std::vector<double> cuts = spanCuts(s);
    for (size_t k = 0; k + 1 < cuts.size(); ++k)
        addLayer(s, cuts[k], cuts[k + 1], ng, plateChord, plate);
    if (s.hasFairing) addFairing(s, sp, lib, opt, cuts);
    // symmetrise against round-off
    s.K = 0.5 * (s.K + s.K.transpose()).eval();
    s.M = 0.5 * (s.M + s.M.transpose()).eval();
    if (opt.cubicStiffening) setCubicTorsion(s, sp, opt);
    return s;
}

Eigen::VectorXd StructuralModel::shape(double xi, double eta) const {
    Eigen::VectorXd v(size());
    for (int i = 0; i < size(); ++i) v(i) = modes.phi(i, xi) * modes.psi(i, eta);
    return v;
}

Eigen::VectorXd StructuralModel::slopeShape(double xi, double eta) const {
    Eigen::VectorXd v(size());
    for (int i = 0; i < size(); ++i) v(i) = modes.phi(i, xi) * modes.psi(i, eta, 1) / chord;
    return v;
}

double StructuralModel::deflection(const Eigen::VectorXd& q, double x, double y) const {
    return shape(x / length, y / chord).dot(q);
}

double StructuralModel::pitch(const Eigen::VectorXd& q, double x, double y) const {
    return slopeShape(x / length, y / chord).dot(q);
}

static void checkSize(const StructuralModel& m, const Eigen::VectorXd& q) {
    if (q.size() != m.size())
        throw InputError("modal amplitudes", std::to_string(q.size()) + " values",
                         "must have one per mode (" + std::to_string(m.size()) + ")");
}

double tipDeflection(const StructuralModel& m, const Eigen::VectorXd& q) {
    checkSize(m, q);
    return m.shape(1.0, 0.0).dot(q);
}

double tipTwist(const StructuralModel& m, const Eigen::VectorXd& q, bool exactAngle) {
    checkSize(m, q);
    const double t = m.slopeShape(1.0, 0.0).dot(q);
    return exactAngle ? std::atan(t) : t;
}

}  // namespace flutter::structure
