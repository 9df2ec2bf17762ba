// The NACA 00tt fairing section (model.md §4, (2-19)–(2-21)).
#include "core/structure/NacaFairing.h"

#include "core/common/Error.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
// ∫ t du of the 4-digit thickness t = 10 t_max [0.2969√u − 0.1260u − 0.3516u² + 0.2843u³ −
// 0.1015u⁴] from u = 0 to u, by its antiderivative.
double thicknessPrimitive(double tMax, double u) {
    return 10 * tMax *
           (0.2969 * 2.0 / 3.0 * std::pow(u, 1.5) - 0.1260 / 2 * u * u - 0.3516 / 3 * u * u * u +
            0.2843 / 4 * std::pow(u, 4) - 0.1015 / 5 * std::pow(u, 5));
}
}  // namespace

TEST(NacaFairing, SeedChordIntegrals) {
    const NacaFairing bare(1.0, 0.0);
    const GaussRule r = bare.chordRule(12);
    double a = 0, b = 0, c = 0, d = 0;
    for (size_t k = 0; k < r.x.size(); ++k) {
        const double t = bare.thickness(r.x[k]), e = r.x[k];
        a += r.w[k] * t;
        b += r.w[k] * 12 * e * e * t;
        c += r.w[k] * e * t;
        d += r.w[k] * t * t * t;
    }
    // the seed's closed forms (2-20), (2-21) to their three figures
    EXPECT_NEAR(a, 0.685, 0.0005);
    EXPECT_NEAR(b, 0.506, 0.0005);
    EXPECT_NEAR(c, 0.0545, 0.00005);  // positive: the centroid lies ahead of mid-chord
    EXPECT_NEAR(std::cbrt(d), 0.779, 0.0005);
    // and ∫ t du exactly: 10 [0.2969·2/3 - 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1015/5]
    EXPECT_NEAR(a, 10 * (0.2969 * 2 / 3 - 0.1260 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1015 / 5),
                1e-13);
    // NACA 0012 maximum thickness at 30% chord: 2 z_s = t_max to the formula's 4 figures.
    EXPECT_NEAR(bare.thickness(0.5 - 0.3), 1.0, 5e-4);
    // With a plate inside, the foam ends where the section is as thick as the plate.
    const NacaFairing f(0.12 * 0.076, 0.804e-3);
    EXPECT_NEAR(f.thickness(f.foamLeadingEdge()), 0.804e-3, 1e-12);
    EXPECT_NEAR(f.thickness(f.foamTrailingEdge()), 0.804e-3, 1e-12);
    EXPECT_EQ(f.foamThickness(0.4999), 0.0);
    EXPECT_THROW(NacaFairing(0.001, 0.002), InputError);
}

// The half-thickness against the published NACA 0012 ordinates (Abbott & von Doenhoff, Theory
// of Wing Sections, Appendix I: y_t in per cent of chord, printed to 0.001 %; allowed one unit
// of that last figure). u is the chord fraction from the leading edge, η = 1/2 − u.
TEST(NacaFairing, HalfThicknessMatchesThePublishedNaca0012Ordinates) {
    const double chord = 0.076;
    const NacaFairing naca0012(0.12 * chord, 0.0);
    const double table[][2] = {{0.0, 0.0},  {1.25, 1.894}, {2.5, 2.615}, {5, 3.555},  {7.5, 4.200},
                               {10, 4.683}, {15, 5.345},   {20, 5.737},  {25, 5.941}, {30, 6.002},
                               {40, 5.803}, {50, 5.294},   {60, 4.563},  {70, 3.664}, {80, 2.623},
                               {90, 1.448}, {95, 0.807},   {100, 0.126}};
    for (const auto& row : table) {
        const double u = row[0] / 100, yt = row[1] / 100 * chord;
        EXPECT_NEAR(naca0012.halfThickness(0.5 - u), yt, 1e-5 * chord) << "x/c = " << u;
    }
    // thickness scales with t_max: NACA 0015 is 15/12 of NACA 0012 at every station
    const NacaFairing naca0015(0.15 * chord, 0.0);
    for (double u : {0.05, 0.3, 0.77})
        EXPECT_NEAR(naca0015.thickness(0.5 - u), 1.25 * naca0012.thickness(0.5 - u), 1e-15);
    // outside the chord the section is clamped to its leading and trailing edge values
    EXPECT_EQ(naca0012.halfThickness(0.7), 0.0);
    EXPECT_EQ(naca0012.halfThickness(-0.6), naca0012.halfThickness(-0.5));
}

// The foam interval's ends are where the section is as thick as the plate, and the chord rule
// integrates the thickness over it exactly (a polynomial in s = √u), against the antiderivative.
TEST(NacaFairing, ChordRuleIntegratesTheFoamIntervalExactly) {
    const double tMax = 0.12 * 0.076, tGe = 0.804e-3;
    const NacaFairing f(tMax, tGe);
    const double uLe = 0.5 - f.foamLeadingEdge(), uTe = 0.5 - f.foamTrailingEdge();
    ASSERT_GT(uLe, 0.0);
    ASSERT_LT(uLe, 0.3);  // ahead of the maximum thickness
    ASSERT_GT(uTe, 0.3);
    ASSERT_LT(uTe, 1.0);  // the plate is thicker than the section's trailing edge (0.25% chord)
    const GaussRule r = f.chordRule(12);
    double len = 0, t = 0, foam = 0;
    for (size_t k = 0; k < r.x.size(); ++k) {
        EXPECT_GE(r.x[k], f.foamTrailingEdge());
        EXPECT_LE(r.x[k], f.foamLeadingEdge());
        if (k > 0) {  // distinct and in order along the chord
            EXPECT_GT((r.x[k] - r.x[k - 1]) * (r.x[1] - r.x[0]), 0.0) << k;
        }
        len += r.w[k];
        t += r.w[k] * f.thickness(r.x[k]);
        foam += r.w[k] * f.foamThickness(r.x[k]);
    }
    const double exactT = thicknessPrimitive(tMax, uTe) - thicknessPrimitive(tMax, uLe);
    EXPECT_NEAR(len, uTe - uLe, 1e-14);
    EXPECT_NEAR(t, exactT, 1e-13 * exactT);
    EXPECT_NEAR(foam, exactT - tGe * (uTe - uLe), 1e-12 * foam);
    // A plate thinner than the trailing edge (2 z_s(1) = 0.0252 t_max): foam to the very end.
    const NacaFairing thin(1.0, 0.02);
    EXPECT_EQ(thin.foamTrailingEdge(), -0.5);
    EXPECT_NEAR(thin.thickness(thin.foamLeadingEdge()), 0.02, 1e-14);
}

TEST(NacaFairing, BadDimensionsNameTheFieldAndTheRule) {
    try {
        NacaFairing(0.0, 0.0);
        ADD_FAILURE() << "accepted t_max = 0";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "fairing maximum thickness");
        EXPECT_EQ(e.value(), "0");
        EXPECT_EQ(e.rule(), "must be positive");
    }
    try {
        NacaFairing(0.01, -1e-3);
        ADD_FAILURE() << "accepted a negative plate thickness";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "plate thickness under the fairing");
        EXPECT_EQ(e.value(), "-0.001");
        EXPECT_NE(e.rule().find("t_max = 0.01"), std::string::npos) << e.rule();
    }
}
