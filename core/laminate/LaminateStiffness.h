#pragma once
#include "core/laminate/Layup.h"
#include "core/laminate/Material.h"

#include <Eigen/Core>

namespace flutter::laminate {

// Unidirectional reduced stiffnesses (2-1) [Pa].
struct ReducedStiffness {
    double Q11 = 0, Q22 = 0, Q12 = 0, Q66 = 0;
};
ReducedStiffness reducedStiffness(const PlyMaterial& ply);  // (2-1)
ReducedStiffness
reducedStiffness(const IsotropicMaterial& material);  // Q11 = Q22 = E/(1-ν²), Q66 = G

// Tsai–Pagano invariants (2-2): I1 = (Q11+Q22+2Q12)/4, I2 = (Q11+Q22-2Q12+4Q66)/8,
// R1 = (Q11-Q22)/2, R2 = (Q11+Q22-2Q12-4Q66)/8.
struct Invariants {
    double I1 = 0, I2 = 0, R1 = 0, R2 = 0;
};
Invariants invariants(const ReducedStiffness& q);

// Rotated stiffness Q(θ) in the (1 = span, 2 = chord toward the LE, 6 = shear) axes (2-3),
// θ in radians, positive from the span axis toward the leading edge:
//   Q11 = I1+I2+R1 cos2θ+R2 cos4θ, Q22 = I1+I2-R1 cos2θ+R2 cos4θ, Q12 = I1-I2-R2 cos4θ,
//   Q66 = I2-R2 cos4θ, Q16 = R1/2 sin2θ + R2 sin4θ, Q26 = R1/2 sin2θ - R2 sin4θ.
Eigen::Matrix3d rotatedStiffness(const ReducedStiffness& q, double thetaRad);

// Laminate stiffness (2-4): A = Σ Q(θk)(zk - zk-1), B = Σ Q (zk² - zk-1²)/2,
// D = Σ Q (zk³ - zk-1³)/3, plies of equal thickness, z from the mid-plane.
struct LaminateStiffness {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();  // N/m
    Eigen::Matrix3d B = Eigen::Matrix3d::Zero();  // N
    Eigen::Matrix3d D = Eigen::Matrix3d::Zero();  // N·m
    double thickness = 0;                         // m
    double massPerArea = 0;                       // kg/m²
    bool unsymmetric = false;  // B ≠ 0: the plate model ignores the extension–bending coupling
    std::string warning;       // non-empty when unsymmetric
};

// plyThickness > 0 overrides the material's (e.g. a measured laminate thickness / plies).
LaminateStiffness laminateStiffness(const Layup& layup, const PlyMaterial& ply,
                                    double plyThickness = 0);

}  // namespace flutter::laminate
