#include "core/structure/ModeShape.h"

#include "core/common/Error.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/TestSpecimens.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
StructuralModel isotropic(int modes) {
    StructuralOptions o;
    o.modes = modes;
    return buildStructuralModel(structtest::isotropicPlate(), structtest::isotropicLibrary(), o);
}
ModeGrid synthetic(int n, double (*f)(double, double)) {
    ModeGrid g;
    for (int i = 0; i < n; ++i) g.x.push_back(double(i) / (n - 1));
    for (int j = 0; j < n; ++j) g.y.push_back(double(j) / (n - 1));
    g.w.resize(n, n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) g.w(j, i) = f(g.x[i], g.y[j]);
    return g;
}
}  // namespace

TEST(ModeShape, SecondBendingNodeLineOfTheCantilever) {
    // The cantilever's 2nd bending mode has its node at x/l = 0.7834 (Blevins, Table 8-1).
    // Modes 1-4 of the isotropic plate decouple, so the Ritz coordinate is the natural mode.
    const StructuralModel m = isotropic(4);
    const ModeGrid g = sampleModeShape(m, Eigen::VectorXd::Unit(4, 2), 81, 11);
    const auto lines = nodeLines(g);
    ASSERT_EQ(lines.size(), 1u);
    ASSERT_EQ(lines[0].size(), 11u);
    for (const auto& p : lines[0]) EXPECT_NEAR(p.x() / m.length, 0.7834, 3e-4);
    EXPECT_NEAR(std::abs(lines[0].front().y() - lines[0].back().y()), m.chord, 1e-12);
}

TEST(ModeShape, FirstTorsionNodeLineAlongTheMidChord) {
    const StructuralModel m = isotropic(4);
    const auto lines = nodeLines(sampleModeShape(m, Eigen::VectorXd::Unit(4, 1), 41, 21));
    ASSERT_EQ(lines.size(), 1u);
    for (const auto& p : lines[0]) EXPECT_NEAR(p.y(), 0.0, 1e-12);
    EXPECT_NEAR(std::min(lines[0].front().x(), lines[0].back().x()), 0.0, 1e-6);
    EXPECT_NEAR(std::max(lines[0].front().x(), lines[0].back().x()), m.length, 1e-12);
}

TEST(ModeShape, MarchingSquaresClosedLoopAndSaddle) {
    const auto circle = nodeLines(synthetic(101, [](double x, double y) {
        return (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) - 0.09;
    }));
    ASSERT_EQ(circle.size(), 1u);
    EXPECT_LT((circle[0].front() - circle[0].back()).norm(), 1e-15);  // closed
    for (const auto& p : circle[0]) EXPECT_NEAR((p - Eigen::Vector2d(0.5, 0.5)).norm(), 0.3, 1e-4);
    // Two crossing lines x = 0.505 and y = 0.505 (saddle cell in the middle): every point lies on
    // one.
    const auto cross =
        nodeLines(synthetic(21, [](double x, double y) { return (x - 0.505) * (y - 0.505); }));
    EXPECT_EQ(cross.size(), 2u);
    for (const auto& l : cross)
        for (const auto& p : l)
            EXPECT_LT(std::min(std::abs(p.x() - 0.505), std::abs(p.y() - 0.505)), 1e-12);
}

TEST(ModeShape, Mac) {
    const Eigen::Vector3d a(1, 2, 3), b(-2, 1, 0);
    EXPECT_NEAR(mac(a, 3 * a), 1.0, 1e-15);
    EXPECT_NEAR(mac(a, -a), 1.0, 1e-15);
    EXPECT_NEAR(mac(a, b), 0.0, 1e-15);
    EXPECT_NEAR(mac(a, a + b), 14.0 * 14.0 / (14.0 * 19.0), 1e-15);
    const StructuralModel m =
        buildStructuralModel(bundledSpecimen("P+1520"), laminate::MaterialLibrary::bundled());
    const VibrationModes v = freeVibration(m);
    EXPECT_NEAR(mac(v.shapes.col(0), v.shapes.col(1), m.M), 0.0, 1e-20 + 1e-12);  // M-orthogonal
    EXPECT_THROW(mac(a, Eigen::Vector2d(1, 2)), InputError);
    EXPECT_THROW(mac(a, Eigen::Vector3d::Zero()), InputError);
    EXPECT_THROW(sampleModeShape(m, Eigen::VectorXd::Zero(2)), InputError);
}

namespace {
// P-0290 with the default 5 modes; the natural mode whose Ritz vector is dominated by the
// Ritz function `ritz` (0 = 1st bending, 2 = 2nd bending).
struct P0290 {
    StructuralModel m =
        buildStructuralModel(bundledSpecimen("P-0290"), laminate::MaterialLibrary::bundled());
    VibrationModes v = freeVibration(m);
    Eigen::VectorXd modeDominatedBy(int ritz) const {
        for (int k = 0; k < v.shapes.cols(); ++k) {
            Eigen::Index imax;
            v.shapes.col(k).cwiseAbs().maxCoeff(&imax);
            if (imax == ritz) return v.shapes.col(k);
        }
        return {};
    }
};
}  // namespace

// Node lines exclude the clamped edge (w ≡ 0 there for every mode). The 1st bending mode of
// P-0290 has no node line; its Ritz vector carries a little of the chordwise function ξ(1−ξ),
// whose non-zero root slope makes w change sign across the chord within ~1e-3 l of the clamp,
// which used to be reported as a line along the clamp.
TEST(ModeShape, FirstBendingOfP0290HasNoNodeLine) {
    const P0290 p;
    const Eigen::VectorXd q = p.modeDominatedBy(0);
    ASSERT_EQ(q.size(), p.m.size());
    EXPECT_TRUE(nodeLines(sampleModeShape(p.m, q)).empty());
    EXPECT_TRUE(nodeLines(sampleModeShape(p.m, q, 201, 41)).empty());
}

// 2nd bending of P-0290: one line across the chord near the cantilever beam's node 0.7834 l
// (Blevins, Table 8-1). The plate mode mixes in the chordwise Ritz function (q4/q2 ≈ 0.12 on
// P-0290), which bends the line by a few 1e-3 l (0.7827–0.7851 l measured): it must cross the
// whole chord, stay within 0.01 l of the beam node, and agree with an independent root of w(x, y)
// along the span found by bisection on the model's deflection at the chord stations the line
// crosses (marching squares interpolates linearly within a cell h = l/60: error ≈ h²/8·|w''/w'| ≲
// 1e-3 l).
TEST(ModeShape, SecondBendingOfP0290HasOneSpanwiseCrossingLine) {
    const P0290 p;
    const Eigen::VectorXd q = p.modeDominatedBy(2);
    ASSERT_EQ(q.size(), p.m.size());
    const auto lines = nodeLines(sampleModeShape(p.m, q));
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NEAR(std::abs(lines[0].front().y() - lines[0].back().y()), p.m.chord, 1e-12);
    for (const auto& pt : lines[0]) {
        EXPECT_NEAR(pt.x() / p.m.length, 0.7834, 0.01);
        double a = 0.5 * p.m.length, b = p.m.length;  // bisection for w(x, y) = 0 on [0.5 l, l]
        const double wa = p.m.deflection(q, a, pt.y());
        ASSERT_LT(wa * p.m.deflection(q, b, pt.y()), 0);
        for (int it = 0; it < 60; ++it) {
            const double c = 0.5 * (a + b);
            if ((p.m.deflection(q, c, pt.y()) < 0) == (wa < 0))
                a = c;
            else
                b = c;
        }
        EXPECT_NEAR(pt.x(), 0.5 * (a + b), 1e-3 * p.m.length);
    }
}
