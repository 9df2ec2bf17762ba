// The aeroelastic model's strip stations and tip functionals against independent quadrature
// and finite differences of the Ritz mode shapes (model.md §1, §4–§6).
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aero/StallFourier.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/laminate/Material.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
AeroelasticModel model(const char* code, AeroelasticConfig c = {}) {
    return AeroelasticModel(structure::bundledSpecimen(code), c);
}
}  // namespace

// The stations are a Gauss–Legendre rule of G points per span segment: it integrates ξ^j over
// [0, 1] exactly up to j = 2G − 1 (∫ ξ^j dξ = 1/(j + 1)), the weights carry the length l, and a
// wing (fairing from ξ = 1/6) has G stations on each side of the split.
TEST(AeroelasticModel, StationsIntegratePolynomialsExactlyOverTheSpan) {
    for (const char* code : {"P-0290", "W-0290"}) {
        const AeroelasticModel m = model(code);
        const auto& S = m.stations();
        const int G = m.config().gaussPoints;
        const bool wing = m.structure().hasFairing;
        ASSERT_EQ(int(S.size()), wing ? 2 * G : G) << code;
        for (int j = 0; j <= 2 * G - 1; ++j) {
            double sum = 0;
            for (const auto& st : S) sum += st.weight * std::pow(st.xi, j);
            EXPECT_NEAR(sum / m.length(), 1.0 / (j + 1), 1e-13) << code << " j " << j;
        }
        if (wing) {
            int inboard = 0;
            for (const auto& st : S) inboard += st.xi < m.structure().fairingStart;
            EXPECT_EQ(inboard, G) << code;
        }
    }
}

// heave·q is the deflection at the quarter chord, pitch·q its chordwise slope there (by central
// differences of the deflection across the chord, not the modes' analytic ψ'); the tip shapes
// are the mid-chord deflection and slope at x = l.
TEST(AeroelasticModel, StationVectorsAreTheQuarterChordDeflectionAndSlope) {
    const AeroelasticModel m = model("W+1520", [] {
        AeroelasticConfig c;
        c.modes = 5;
        return c;
    }());
    const auto& s = m.structure();
    const double c = m.chord(), l = m.length(), d = 1e-5 * c;
    Eigen::VectorXd q(5);
    q << 2e-3, -1e-3, 5e-4, 3e-4, -2e-4;
    auto slope = [&](double x, double y) {
        return (s.deflection(q, x, y + d) - s.deflection(q, x, y - d)) / (2 * d);
    };
    for (const auto& st : m.stations()) {
        const double x = st.xi * l;
        EXPECT_NEAR(st.heave.dot(q), s.deflection(q, x, c / 4), 1e-12 * q.norm());
        EXPECT_NEAR(st.pitch.dot(q), slope(x, c / 4), 1e-7 * q.norm() / c);
    }
    EXPECT_NEAR(m.tipDeflection(q), s.deflection(q, l, 0), 1e-12 * q.norm());
    EXPECT_NEAR(m.tipTwist(q), slope(l, 0), 1e-7 * q.norm() / c);
    EXPECT_NEAR(m.tipTwistShape().dot(q), m.tipTwist(q), 1e-15);
}

// (C-2) F = 1.11 (1 − ξ⁹) or 1; (C-3) f = 1/(1 + a0L/(π AR)), AR = 2l/c; Re = ρUc/μ.
TEST(AeroelasticModel, SpanwiseDropFiniteSpanFactorAndReynoldsFollowTheirClosedForms) {
    AeroelasticConfig c;
    c.finiteSpanReduction = true;
    const AeroelasticModel m = model("P-0290", c);
    for (const auto& st : m.stations())
        EXPECT_NEAR(st.liftFactor, 1.11 * (1 - std::pow(st.xi, 9)), 1e-15);
    const double ar = 2 * m.length() / m.chord();
    EXPECT_NEAR(m.aspectRatio(), ar, 1e-15 * ar);
    EXPECT_NEAR(m.angleFactor(), 1 / (1 + 4.72 / (units::kPi * ar)), 1e-12);
    EXPECT_NEAR(m.reynolds(20), 1.226 * 20 * m.chord() / 1.78e-5, 1e-9 * m.reynolds(20));
    c = {};
    c.spanwiseLiftDrop = false;
    const AeroelasticModel flat = model("P-0290", c);
    EXPECT_EQ(flat.angleFactor(), 1.0);
    for (const auto& st : flat.stations()) EXPECT_EQ(st.liftFactor, 1.0);
}

// The drag pieces are the static polar C_D0(α) + C_Ls(α)²/(π AR) of (C-1), (C-4): the profile
// polynomial in |α| and the square of the static lift before the spanwise drop, on both sides
// of every break (each piece checked at points inside it) and without the induced part when it
// is off.
TEST(AeroelasticModel, DragPiecesAreTheStaticPolar) {
    for (bool induced : {true, false}) {
        AeroelasticConfig c;
        c.inducedDrag = induced;
        const AeroelasticModel m = model("P-0290", c);
        const auto& cs = m.curves();
        const double ar = induced ? 2 * m.length() / m.chord() : 0;
        int checked = 0;
        for (const aero::PolynomialPiece& p : m.dragPieces())
            for (double t : {0.1, 0.5, 0.9}) {
                const double lo = std::max(p.lo, -1.2), hi = std::min(p.hi, 1.2);
                const double a = lo + t * (hi - lo);
                double v = 0;
                for (size_t j = p.coeffs.size(); j-- > 0;) v = v * (a - p.anchor) + p.coeffs[j];
                const double cl = cs.lift.value(a);
                const double ref = cs.drag.profile(a) + (ar > 0 ? cl * cl / (units::kPi * ar) : 0);
                EXPECT_NEAR(v, ref, 1e-12 * std::max(1.0, ref)) << a;
                ++checked;
            }
        EXPECT_GE(checked, 3 * 2 * (2 + 1));  // attached and each region, both signs
    }
}

// A model from a given structural model takes its number of modes; cubic stiffening needs a
// value (the bundled specimens have no fitted K22^C); an unknown curve set is bad input.
TEST(AeroelasticModel, TakesTheStructuresSizeAndRejectsBadInput) {
    structure::StructuralOptions so;
    so.modes = 3;
    const AeroelasticModel m3(structure::buildStructuralModel(
        structure::bundledSpecimen("P-0290"), laminate::MaterialLibrary::bundled(), so));
    EXPECT_EQ(m3.size(), 3);
    EXPECT_EQ(m3.config().modes, 3);
    AeroelasticConfig c;
    c.cubicStiffening = true;
    try {
        model("P-0290", c);
        ADD_FAILURE() << "cubic stiffening without K22^C was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(e.field().find("K22^C"), std::string::npos) << e.what();
    }
    c.cubicTorsion = 5e6;
    EXPECT_EQ(model("P-0290", c).cubicTorsion(), 5e6);
    c = {};
    c.curveSet = "no-such-curves";
    EXPECT_THROW(model("P-0290", c), InputError);
}
