#include "core/structure/StructuralModel.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/GaussLegendre.h"
#include "core/structure/NacaFairing.h"
#include "core/structure/TestSpecimens.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
Eigen::VectorXd frequenciesHz(const StructuralModel& m) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.K, m.M);
    return es.eigenvalues().array().sqrt() / (2 * units::kPi);
}
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
StructuralOptions withModes(int n) {
    StructuralOptions o;
    o.modes = n;
    return o;
}
}  // namespace

TEST(StructuralModel, IsotropicPlateMatchesBeamAndTorsionClosedForms) {
    // Modes 1-4 of an isotropic plate decouple (ψ = 1 vs η, and the beam and torsion modes are
    // eigenfunctions of self-adjoint problems), so each Rayleigh quotient is a closed form:
    //   bending  ω = ε² / l² √(D11/m),   torsion  ω = g f / l² √(D11/m)   (λ = g²f², model.md §3).
    const auto lib = structtest::isotropicLibrary();
    const StructuralModel m = buildStructuralModel(structtest::isotropicPlate(), lib, withModes(4));
    const double D11 = m.laminate.D(0, 0), mass = m.laminate.massPerArea, l = m.length;
    const double w0 = std::sqrt(D11 / mass) / (l * l) / (2 * units::kPi);
    std::vector<double> expected = {
        RitzModeSet::epsilon(1) * RitzModeSet::epsilon(1) * w0, m.modes.g(1) * m.modes.f(1) * w0,
        RitzModeSet::epsilon(2) * RitzModeSet::epsilon(2) * w0, m.modes.g(2) * m.modes.f(2) * w0};
    std::sort(expected.begin(), expected.end());
    const Eigen::VectorXd f = frequenciesHz(m);
    for (int i = 0; i < 4; ++i) EXPECT_LT(rel(f(i), expected[i]), 1e-6) << i;
    // β from (2-15)
    EXPECT_LT(rel(m.beta, D11 * m.chord * m.chord / (48 * m.laminate.D(2, 2) * l * l)), 1e-14);
}

TEST(StructuralModel, IsotropicTipDeflectionBoundsAndAnticlasticSoftening) {
    const auto lib = structtest::isotropicLibrary();
    const double F = 1.0;
    auto tip = [&](int modes) {
        const StructuralModel m =
            buildStructuralModel(structtest::isotropicPlate(), lib, withModes(modes));
        Eigen::VectorXd Q(modes);
        for (int i = 0; i < modes; ++i)
            Q(i) = F * m.modes.phi(i, 1.0) * m.modes.psi(i, 0.0);  // (2-22)
        return tipDeflection(m, m.K.ldlt().solve(Q));
    };
    const StructuralModel m = buildStructuralModel(structtest::isotropicPlate(), lib, withModes(4));
    const double D11 = m.laminate.D(0, 0), l = m.length, c = m.chord, nu = 0.3;
    const double plate = F * l * l * l / (3 * D11 * c);  // the beam with D11 c as bending stiffness
    const double d4 = tip(4), d5 = tip(5);
    EXPECT_LT(d4, plate);            // Ritz is stiffer than the exact solution
    EXPECT_GT(d4, 0.99 * plate);     // two beam modes capture 99% of it
    EXPECT_GT(d5, d4 * (1 + 1e-4));  // the chordwise mode lets the anticlastic curvature soften it
    EXPECT_LT(d5, plate / (1 - nu * nu));  // ... toward, but not beyond, the ν-free beam E h³ c/12
}

TEST(StructuralModel, WingFairingMatchesSeedClosedForms) {
    const auto& lib = laminate::MaterialLibrary::bundled();
    const Specimen& ws = bundledSpecimen("W-0290");
    const StructuralModel wing = buildStructuralModel(ws, lib);
    const StructuralModel plate = buildStructuralModel(bundledSpecimen("P-0290"), lib);
    ASSERT_TRUE(wing.hasFairing);
    const auto& foam = lib.foam(ws.fairingMaterial);
    const double c = ws.chord, l = ws.freeLength, tMax = 0.12 * c, tGe = plate.laminate.thickness;
    // spanwise integrals over the fairing by an independent fine rule
    const GaussRule g = gaussLegendre(40, ws.fairingStart, 1.0);
    double phi11 = 0, phi12 = 0, dd11 = 0;
    for (size_t k = 0; k < g.x.size(); ++k) {
        phi11 += g.w[k] * std::pow(wing.modes.phi(0, g.x[k]), 2) * l;
        phi12 += g.w[k] * wing.modes.phi(0, g.x[k]) * wing.modes.phi(1, g.x[k]) * l;
        dd11 += g.w[k] * std::pow(wing.modes.phi(0, g.x[k], 2) / (l * l), 2) * l;
    }
    // The closed forms let the foam go negative where the section is thinner than the plate; we
    // clamp it there, which changes the chord integrals by at most t_GE (|η| ≤ 1/2) times the
    // chord fraction without foam.
    const NacaFairing section(tMax, tGe);
    const double bare = (0.5 - section.foamLeadingEdge()) + (section.foamTrailingEdge() + 0.5);
    ASSERT_GT(bare, 0.0);
    ASSERT_LT(bare, 0.1);
    // (2-20a): M11^s = ρ_s c (0.685 t_max - t_GE) ∫ φ1² dx
    const double m11 = foam.density * c * (0.685083 * tMax - tGe) * phi11;
    EXPECT_NEAR(wing.M(0, 0) - plate.M(0, 0), m11, foam.density * c * tGe * bare * phi11);
    // (2-20c) with the erratum's sign: M12^s = +0.0545 ρ_s c t_max ∫ φ1 φ2 dx
    EXPECT_GT(wing.M(0, 1), 0.0);
    EXPECT_NEAR(wing.M(0, 1), 0.0545083 * foam.density * c * tMax * phi12,
                foam.density * c * tGe * 0.5 * bare * std::abs(phi12));
    // (2-21a): K11^s = 2c Q11^s [(0.779 t_max/2)³ - (t_GE/2)³]/3 ∫ φ1,xx² dx
    const double q11 = laminate::reducedStiffness(foam).Q11;
    const double k11 =
        2 * c * q11 * (std::pow(0.779088 * tMax / 2, 3) - std::pow(tGe / 2, 3)) / 3 * dd11;
    EXPECT_LT(rel(wing.K(0, 0) - plate.K(0, 0), k11), 2e-3);
    // Knock-downs: bending 0 removes the foam's D11, D12 (K11 has nothing else), torsion 0 its D66.
    StructuralOptions o;
    o.fairingBendingKnockdown = 0;
    const StructuralModel kb = buildStructuralModel(ws, lib, o);
    EXPECT_LT(rel(kb.K(0, 0), plate.K(0, 0)), 1e-12);
    EXPECT_LT(rel(kb.M(0, 0), wing.M(0, 0)), 1e-14);
    o = {};
    o.fairingTorsionKnockdown = 0.5;
    const StructuralModel kt = buildStructuralModel(ws, lib, o);
    EXPECT_LT(rel(kt.K(0, 0), wing.K(0, 0)), 1e-12);
    EXPECT_LT(kt.K(1, 1), wing.K(1, 1));
    EXPECT_GT(kt.K(1, 1), plate.K(1, 1));
    EXPECT_FALSE(wing.warnings.empty());  // the foam's properties are an assumed placeholder
}

TEST(StructuralModel, QuadratureConvergedAtTheDefault) {
    const auto& lib = laminate::MaterialLibrary::bundled();
    StructuralOptions fine;
    fine.gaussPoints = 24;
    for (const char* code : {"P+1520", "W+1520"}) {
        const StructuralModel a = buildStructuralModel(bundledSpecimen(code), lib);
        const StructuralModel b = buildStructuralModel(bundledSpecimen(code), lib, fine);
        EXPECT_LT((a.K - b.K).norm(), 1e-9 * b.K.norm()) << code;
        EXPECT_LT((a.M - b.M).norm(), 1e-9 * b.M.norm()) << code;
    }
}

TEST(StructuralModel, FieldsAndTipOutputs) {
    const StructuralModel m =
        buildStructuralModel(bundledSpecimen("P+1520"), laminate::MaterialLibrary::bundled());
    ASSERT_EQ(m.size(), 5);
    EXPECT_EQ(m.torsionIndex, 1);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
    q(1) = 0.01;  // pure first torsion: w = q2 φ2(ξ) y/c, θ = q2 φ2/c
    EXPECT_NEAR(tipTwist(m, q), 0.01 / m.chord, 1e-14);
    EXPECT_NEAR(tipTwist(m, q, true), std::atan(0.01 / m.chord), 1e-14);
    EXPECT_NEAR(tipDeflection(m, q), 0.0, 1e-16);
    EXPECT_NEAR(m.heave(q, m.length), 0.01 * 0.25, 1e-14);
    EXPECT_NEAR(m.pitchAtQuarterChord(q, m.length), 0.01 / m.chord, 1e-14);
    q.setZero();
    q(0) = 0.001;
    EXPECT_NEAR(tipDeflection(m, q), 0.002, 1e-14);  // φ1(1) = 2
    EXPECT_THROW(tipDeflection(m, Eigen::VectorXd::Zero(3)), InputError);
}

TEST(StructuralModel, BundledPlateFrequenciesNearTheSeed) {
    // P-0290 with the literature AS4/3501-6 data is expected at about 11.0, 39.7, 69.2, 133 Hz.
    const Eigen::VectorXd f = frequenciesHz(
        buildStructuralModel(bundledSpecimen("P-0290"), laminate::MaterialLibrary::bundled()));
    EXPECT_NEAR(f(0), 11.0, 0.1);
    EXPECT_NEAR(f(1), 39.7, 0.1);
    EXPECT_NEAR(f(2), 69.2, 0.1);
    EXPECT_NEAR(f(3), 133.0, 1.0);
}

namespace {
std::string errorOf(const Specimen& s, const laminate::MaterialLibrary& lib) {
    try {
        buildStructuralModel(s, lib);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(StructuralModel, BadInputNamesFieldAndValue) {
    const auto& lib = laminate::MaterialLibrary::bundled();
    Specimen s = bundledSpecimen("P-0290");
    s.freeLength = -0.3;
    EXPECT_NE(errorOf(s, lib).find("free length = -0.3"), std::string::npos) << errorOf(s, lib);
    s = bundledSpecimen("P-0290");
    s.chord = 0;
    EXPECT_NE(errorOf(s, lib).find("chord = 0"), std::string::npos) << errorOf(s, lib);
    s = bundledSpecimen("P-0290");
    s.measuredThickness = -1e-3;
    EXPECT_NE(errorOf(s, lib).find("thickness = -0.001"), std::string::npos) << errorOf(s, lib);
    s = bundledSpecimen("P-0290");
    s.layup = "[0_2/90";
    EXPECT_NE(errorOf(s, lib).find("layup = [0_2/90"), std::string::npos) << errorOf(s, lib);
    s.layup = "";
    EXPECT_NE(errorOf(s, lib).find("layup"), std::string::npos);
    s = bundledSpecimen("P-0290");
    s.layup = "[0/100]s";
    EXPECT_NE(errorOf(s, lib).find("outside"), std::string::npos) << errorOf(s, lib);
    s = bundledSpecimen("P-0290");
    s.layup = "[0/90]s";  // 4 plies, specimen says 6
    EXPECT_NE(errorOf(s, lib).find("plies"), std::string::npos) << errorOf(s, lib);
    s = bundledSpecimen("P-0290");
    s.plyMaterial = "unobtainium";
    EXPECT_NE(errorOf(s, lib).find("unobtainium"), std::string::npos) << errorOf(s, lib);
    StructuralOptions o;
    o.modes = 6;
    EXPECT_THROW(buildStructuralModel(bundledSpecimen("P-0290"), lib, o), InputError);
    o = {};
    o.cubicStiffening = true;  // no fitted K22^C in the bundled data and none given
    EXPECT_THROW(buildStructuralModel(bundledSpecimen("P-0290"), lib, o), InputError);
    o.cubicTorsion = 1e5;
    EXPECT_EQ(buildStructuralModel(bundledSpecimen("P-0290"), lib, o).cubicTorsion, 1e5);
}

// A fitted K22^C belongs to the mode basis of its fit: a model with that many modes uses it, a
// model with another number refuses it naming both counts; a K22^C without a fit's modes
// (given by hand) and an explicit value serve any model.
TEST(StructuralModel, FittedCubicTorsionIsUsedOnlyInItsOwnModeBasis) {
    const auto& lib = laminate::MaterialLibrary::bundled();
    Specimen w = bundledSpecimen("W-0290");
    w.cubicTorsionStiffness = 1.5655e5;
    w.cubicTorsionModes = 2;
    StructuralOptions o;
    o.cubicStiffening = true;
    o.modes = 2;
    EXPECT_EQ(buildStructuralModel(w, lib, o).cubicTorsion, 1.5655e5);
    o.modes = 5;
    try {
        buildStructuralModel(w, lib, o);
        FAIL() << "a 2-mode K22^C was used in a 5-mode model";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("was fitted in a 2-mode model and this model has 5 modes"),
                  std::string::npos)
            << m;
    }
    o.cubicTorsion = 3.0e5;  // given for this analysis
    EXPECT_EQ(buildStructuralModel(w, lib, o).cubicTorsion, 3.0e5);
    o.cubicTorsion.reset();
    w.cubicTorsionModes.reset();  // typed in by hand: no basis recorded
    EXPECT_EQ(buildStructuralModel(w, lib, o).cubicTorsion, 1.5655e5);
}
