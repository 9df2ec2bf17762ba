// Second method for the plate's K and M: for uniform D and m, (2-7) and (2-8) separate into
// products of 1-D integrals, K_ij = l c Σ D_ab X_ab Y_ab (the seed's STIFF routine). Here X is
// a 48-point Gauss rule over the whole span (no split) and Y is exact polynomial algebra in η,
// so neither shares the model's 2-D quadrature loop.
#include "core/numerics/GaussLegendre.h"
#include "core/structure/StructuralModel.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {

// ψ_i as polynomial coefficients in η (c0 + c1 η + c2 η²), and its derivatives.
std::vector<double> psiPoly(int i, int d) {
    std::vector<double> c = i == 0 || i == 2   ? std::vector<double>{1, 0, 0}
                            : i == 1 || i == 3 ? std::vector<double>{0, 1, 0}
                                               : std::vector<double>{-1.0 / 3.0, 0, 4};
    for (int k = 0; k < d; ++k) c = {c[1], 2 * c[2], 0};
    return c;
}

// ∫_{-1/2}^{1/2} p(η) q(η) dη exactly.
double yIntegral(int i, int di, int j, int dj) {
    const auto a = psiPoly(i, di), b = psiPoly(j, dj);
    double s = 0;
    for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
            const int k = p + q;
            s += a[p] * b[q] * (std::pow(0.5, k + 1) - std::pow(-0.5, k + 1)) / (k + 1);
        }
    return s;
}

double xIntegral(const RitzModeSet& s, int i, int di, int j, int dj) {
    const GaussRule g = gaussLegendre(48, 0.0, 1.0);
    double v = 0;
    for (size_t k = 0; k < g.x.size(); ++k)
        v += g.w[k] * s.phi(i, g.x[k], di) * s.phi(j, g.x[k], dj);
    return v;
}

}  // namespace

TEST(SeparableStiffness, CoupledPlateMatchesProductsOf1DIntegrals) {
    for (const char* code : {"P+1520", "P-3020", "P-0290"}) {
        const StructuralModel m =
            buildStructuralModel(bundledSpecimen(code), laminate::MaterialLibrary::bundled());
        const Eigen::Matrix3d& D = m.laminate.D;
        const double l = m.length, c = m.chord, mass = m.laminate.massPerArea;
        const RitzModeSet& s = m.modes;
        for (int i = 0; i < m.size(); ++i) {
            for (int j = 0; j < m.size(); ++j) {
                auto XY = [&](int di, int dj) {
                    return xIntegral(s, i, di, j, dj) * yIntegral(i,
                                                                  di == 2   ? 0
                                                                  : di == 1 ? 1
                                                                            : 2,
                                                                  j,
                                                                  dj == 2   ? 0
                                                                  : dj == 1 ? 1
                                                                            : 2);
                };
                // (2-7) with γ,xx = φ''ψ/l², γ,yy = φψ''/c², γ,xy = φ'ψ'/(lc); dA = l c dξ dη
                const double k =
                    l * c *
                    (D(0, 0) * XY(2, 2) / std::pow(l, 4) + D(1, 1) * XY(0, 0) / std::pow(c, 4) +
                     4 * D(2, 2) * XY(1, 1) / (l * l * c * c) +
                     D(0, 1) * (XY(2, 0) + XY(0, 2)) / (l * l * c * c) +
                     2 * D(0, 2) * (XY(2, 1) + XY(1, 2)) / (std::pow(l, 3) * c) +
                     2 * D(1, 2) * (XY(0, 1) + XY(1, 0)) / (l * std::pow(c, 3)));
                const double scale = std::sqrt(std::abs(m.K(i, i) * m.K(j, j)));
                // 12 points per segment resolve the tip layer e^{-2f(1-ξ)} (f ≈ 16.5 for P-3020's
                // 2nd torsion) to ~1e-9
                EXPECT_NEAR(m.K(i, j), k, 1e-8 * scale) << code << " K" << i << j;
                const double mm = mass * l * c * xIntegral(s, i, 0, j, 0) * yIntegral(i, 0, j, 0);
                EXPECT_NEAR(m.M(i, j), mm, 1e-10 * std::sqrt(m.M(i, i) * m.M(j, j)))
                    << code << " M" << i << j;
            }
        }
        // the normalised cantilever modes have ∫φ² dξ = 1, so M11 = M33 = m l c
        EXPECT_NEAR(m.M(0, 0), mass * l * c, 1e-10 * mass * l * c);
        EXPECT_NEAR(m.M(2, 2), mass * l * c, 1e-10 * mass * l * c);
    }
}

TEST(SeparableStiffness, ThinTorsionBoundaryLayerStillResolved) {
    // β ≈ 1e-4 (f ≈ 100): a long narrow isotropic strip. The tip layer gets its own segment, so
    // the default rule agrees with a 40-point one.
    laminate::MaterialLibrary lib = laminate::MaterialLibrary::bundled();
    laminate::PlyMaterial p;
    p.name = "iso";
    p.E_L = p.E_T = 70e9;
    p.nu_LT = 0.3;
    p.G_LT = 70e9 / 2.6;
    p.density = 2700;
    p.plyThickness = 1e-3;
    lib.plies.push_back(p);
    Specimen sp;
    sp.code = "STRIP";
    sp.layup = "[0]T";
    sp.freeLength = 1.0;
    sp.chord = 0.04;
    sp.plyMaterial = "iso";
    const StructuralModel a = buildStructuralModel(sp, lib);
    StructuralOptions fine;
    fine.gaussPoints = 40;
    const StructuralModel b = buildStructuralModel(sp, lib, fine);
    EXPECT_LT(a.beta, 1.1e-4);
    EXPECT_GT(a.modes.f(2), 95.0);
    for (int i = 0; i < 5; ++i) {
        EXPECT_NEAR(a.K(i, i), b.K(i, i), 1e-8 * b.K(i, i)) << i;
        EXPECT_NEAR(a.M(i, i), b.M(i, i), 1e-8 * b.M(i, i)) << i;
    }
}
