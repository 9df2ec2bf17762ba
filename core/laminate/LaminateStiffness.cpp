#include "core/laminate/LaminateStiffness.h"

#include "core/common/Units.h"

#include <cmath>

namespace flutter::laminate {

ReducedStiffness reducedStiffness(const PlyMaterial& ply) {
    ply.validate();
    // (2-1): ν_TL = ν_LT E_T/E_L, Q11 = E_L/(1-ν_LT ν_TL), Q12 = ν_LT E_T/(1-..), Q22 = E_T/(1-..)
    const double nuTL = ply.nu_LT * ply.E_T / ply.E_L;
    const double den = 1.0 - ply.nu_LT * nuTL;
    if (!(den > 0))
        throw InputError("ply " + ply.name + " nu_LT", InputError::str(ply.nu_LT),
                         "gives 1 - nu_LT nu_TL <= 0 (not positive definite)");
    return {ply.E_L / den, ply.E_T / den, ply.nu_LT * ply.E_T / den, ply.G_LT};
}

ReducedStiffness reducedStiffness(const IsotropicMaterial& m) {
    m.validate();
    const double den = 1.0 - m.nu * m.nu;
    const double G = m.G > 0 ? m.G : m.E / (2.0 * (1.0 + m.nu));
    return {m.E / den, m.E / den, m.nu * m.E / den, G};
}

Invariants invariants(const ReducedStiffness& q) {
    return {(q.Q11 + q.Q22 + 2 * q.Q12) / 4, (q.Q11 + q.Q22 - 2 * q.Q12 + 4 * q.Q66) / 8,
            (q.Q11 - q.Q22) / 2, (q.Q11 + q.Q22 - 2 * q.Q12 - 4 * q.Q66) / 8};
}

Eigen::Matrix3d rotatedStiffness(const ReducedStiffness& q, double t) {
    const Invariants v = invariants(q);  // (2-2), (2-3)
    const double c2 = std::cos(2 * t), c4 = std::cos(4 * t), s2 = std::sin(2 * t),
                 s4 = std::sin(4 * t);
    Eigen::Matrix3d Q;
    Q(0, 0) = v.I1 + v.I2 + v.R1 * c2 + v.R2 * c4;
    Q(1, 1) = v.I1 + v.I2 - v.R1 * c2 + v.R2 * c4;
    Q(0, 1) = Q(1, 0) = v.I1 - v.I2 - v.R2 * c4;
    Q(2, 2) = v.I2 - v.R2 * c4;
    Q(0, 2) = Q(2, 0) = v.R1 / 2 * s2 + v.R2 * s4;
    Q(1, 2) = Q(2, 1) = v.R1 / 2 * s2 - v.R2 * s4;
    return Q;
}

LaminateStiffness laminateStiffness(const Layup& layup, const PlyMaterial& ply,
                                    double plyThickness) {
    if (layup.angles.empty()) throw InputError("layup", layup.notation, "has no plies");
    const ReducedStiffness q = reducedStiffness(ply);
    const double tp = plyThickness > 0 ? plyThickness : ply.plyThickness;
    requirePositive("ply thickness", tp);
    const int n = layup.plies();
    LaminateStiffness L;
    L.thickness = n * tp;
    L.massPerArea = ply.density * L.thickness;
    for (int k = 0; k < n; ++k) {
        const double a = layup.angles[k];
        if (!(std::abs(a) <= 90.0))
            throw InputError("ply angle " + std::to_string(k + 1), InputError::str(a),
                             "must lie in [-90, 90] degrees");
        const double zl = -L.thickness / 2 + k * tp, zu = zl + tp;  // (2-4)
        const Eigen::Matrix3d Q = rotatedStiffness(q, units::degToRad(a));
        L.A += Q * (zu - zl);
        L.B += Q * (zu * zu - zl * zl) / 2;
        L.D += Q * (zu * zu * zu - zl * zl * zl) / 3;
    }
    // B is a sum of terms ±Q·tp·z; relative to A·h it is round-off when the stack is symmetric.
    L.unsymmetric = L.B.cwiseAbs().maxCoeff() > 1e-12 * L.A.cwiseAbs().maxCoeff() * L.thickness;
    if (L.unsymmetric)
        L.warning = "unsymmetric layup " + layup.notation +
                    ": B != 0, the plate model ignores the extension-bending coupling";
    return L;
}

}  // namespace flutter::laminate
