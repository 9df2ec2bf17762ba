// The cantilever torsion mode with root warping restraint (model.md §3, (2-14)–(2-18)).
#include "core/structure/TorsionMode.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/structure/RitzModes.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
std::vector<double> betas() {
    std::vector<double> b;
    for (int k = 0; k <= 16; ++k) b.push_back(std::pow(10.0, -4.0 + k * 0.25));  // 1e-4 .. 1
    return b;
}

// The frequency equation in the scan's own basis (2-14b), φ = B1 cos gξ + B2 sin gξ +
// B3 cosh fξ + B4 sinh fξ, eliminated by hand: φ(0) = 0 gives B3 = −B1, φ'(0) = 0 gives
// B4 = −(g/f) B2, and the 2×2 determinant of φ''(1) = 0 and φ'(1) − βφ'''(1) = 0 (model.md's
// erratum row) is
//   2 g²f² + (g⁴ + f⁴) cos g cosh f + g f (f² − g²) sin g sinh f = 0,
// here divided by f⁴ cosh f so that it stays finite for f ~ 1/√β. β → ∞ (f → g) gives the
// cantilever beam's 1 + cos g cosh g = 0; β → 0 gives cos g = 0.
double closedFormEquation(double beta, double g) {
    const double f = std::sqrt(g * g + 1 / beta), r = g / f;
    return 2 * r * r / std::cosh(f) + (1 + r * r * r * r) * std::cos(g) +
           r * (1 - r * r) * std::sin(g) * std::tanh(f);
}

// The n-th root of the closed form: a scan in g finer than the one in TorsionMode::solve,
// then bisection.
double closedFormRoot(double beta, int n) {
    const double step = 1e-3;
    double a = step, fa = closedFormEquation(beta, a);
    int found = 0;
    for (double b = 2 * step; b < 3 * units::kPi; b += step) {
        const double fb = closedFormEquation(beta, b);
        if ((fa < 0) != (fb < 0) && ++found == n) {
            double lo = a, hi = b;
            for (int it = 0; it < 100; ++it) {
                const double mid = 0.5 * (lo + hi), fm = closedFormEquation(beta, mid);
                if ((fm < 0) == (fa < 0))
                    lo = mid;
                else
                    hi = mid;
            }
            return 0.5 * (lo + hi);
        }
        a = b;
        fa = fb;
    }
    return std::nan("");
}
}  // namespace

TEST(TorsionMode, BoundaryConditionsAcrossBeta) {
    for (double beta : betas()) {
        for (int n : {1, 2}) {
            const TorsionMode m = TorsionMode::solve(beta, n);
            const double f = m.f;
            EXPECT_NEAR(m.f * m.f, m.g * m.g + 1 / beta, 1e-12 * m.f * m.f);  // (2-16)
            EXPECT_LT(std::abs(m.value(0, 0)), 1e-9) << beta;
            EXPECT_LT(std::abs(m.value(0, 1)) / f, 1e-9) << beta;
            EXPECT_LT(std::abs(m.value(1, 2)) / (f * f), 1e-9) << beta;
            EXPECT_LT(std::abs(m.value(1, 1) - beta * m.value(1, 3)) / f, 1e-9) << beta;
            EXPECT_NEAR(m.value(1, 0), 1.0, 1e-12);  // (2-18) normalisation
            EXPECT_NEAR(m.B3(), -m.B1, 1e-12 * std::max(1.0, std::abs(m.B1)));
            // The ODE θ'''' - θ''/β = g²f² θ holds inside the span.
            for (double xi : {0.1, 0.5, 0.9, 0.99}) {
                const double d4 = m.value(xi, 4), d2 = m.value(xi, 2) / beta,
                             d0 = m.g * m.g * f * f * m.value(xi);
                EXPECT_LT(std::abs(d4 - d2 - d0),
                          1e-10 * (std::abs(d4) + std::abs(d2) + std::abs(d0)) + 1e-12)
                    << "beta " << beta << " xi " << xi;
            }
            // the n-th root: mode n has n - 1 interior zeros
            int zeros = 0;
            for (int k = 1; k < 1000; ++k)
                if ((m.value(k / 1000.0) < 0) != (m.value((k + 1) / 1000.0) < 0)) ++zeros;
            EXPECT_EQ(zeros, n - 1) << beta;
        }
    }
}

TEST(TorsionMode, LimitsOfBeta) {
    const double pi = units::kPi;
    // β → 0: g → (2n-1)π/2 with a correction that shrinks like √β.
    for (int n : {1, 2}) {
        const double g0 = (2 * n - 1) * pi / 2;
        const double d6 = TorsionMode::solve(1e-6, n).g - g0,
                     d8 = TorsionMode::solve(1e-8, n).g - g0;
        EXPECT_GT(d8, 0);
        EXPECT_LT(d8, 2e-3 * n);
        EXPECT_NEAR(d8 / d6, 0.1, 0.01);
    }
    // β → ∞: the warping term dominates and the modes tend to the cantilever beam's.
    EXPECT_NEAR(TorsionMode::solve(1e8, 1).g, RitzModeSet::epsilon(1), 1e-6);
    EXPECT_NEAR(TorsionMode::solve(1e8, 2).g, RitzModeSet::epsilon(2), 1e-6);
    EXPECT_THROW(TorsionMode::solve(0.0, 1), InputError);
    EXPECT_THROW(TorsionMode::solve(0.01, 3), InputError);
}

// g_n against the root of the closed-form frequency equation of the cosh/sinh basis, which the
// solver never forms (it scans the determinant of the exponential basis): the two agree to
// the bisection's precision over β from 1e-4 (f = 100) to 1e4 (nearly the beam).
TEST(TorsionMode, RootsSolveTheClosedFormFrequencyEquation) {
    for (double beta : {1e-4, 1e-3, 0.0123, 0.1, 1.0, 1e2, 1e4}) {
        for (int n : {1, 2}) {
            const double g = TorsionMode::solve(beta, n).g, expected = closedFormRoot(beta, n);
            ASSERT_TRUE(std::isfinite(expected)) << beta << " " << n;
            EXPECT_NEAR(g, expected, 1e-11 * expected) << "beta " << beta << " mode " << n;
        }
    }
}

// The amplitudes against the same hand elimination: B3 = −B1, B4 = −(g/f) B2 and, from
// φ''(1) = 0, B2/B1 = −(g² cos g + f² cosh f)/(g² sin g + g f sinh f). At β = 0.02 (f ≈ 7)
// cosh f and sinh f differ by 1e-6 of themselves, so B3 cosh + B4 sinh is still well conditioned.
TEST(TorsionMode, AmplitudesMatchTheHandEliminationAndTipNormalisation) {
    const double beta = 0.02;
    for (int n : {1, 2}) {
        const TorsionMode m = TorsionMode::solve(beta, n);
        const double g = m.g, f = m.f;
        EXPECT_NEAR(m.B4(), -(g / f) * m.B2, 1e-12 * std::abs(m.B2)) << n;
        const double ratio = -(g * g * std::cos(g) + f * f * std::cosh(f)) /
                             (g * g * std::sin(g) + g * f * std::sinh(f));
        EXPECT_NEAR(m.B2 / m.B1, ratio, 1e-9 * std::abs(ratio)) << n;
        // (2-14b) evaluated directly reproduces value() and the tip normalisation φ(1) = 1.
        for (double xi : {0.0, 0.3, 0.7, 1.0}) {
            const double direct = m.B1 * std::cos(g * xi) + m.B2 * std::sin(g * xi) +
                                  m.B3() * std::cosh(f * xi) + m.B4() * std::sinh(f * xi);
            EXPECT_NEAR(m.value(xi), direct, 1e-9) << n << " " << xi;
        }
        EXPECT_NEAR(m.value(1.0), 1.0, 1e-12);
    }
}

TEST(TorsionMode, BadInputNamesTheField) {
    try {
        TorsionMode::solve(-1.0, 1);
        ADD_FAILURE() << "accepted a negative beta";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "torsion parameter beta");
        EXPECT_EQ(e.value(), "-1");
        EXPECT_EQ(e.rule(), "must be positive");
    }
    try {
        TorsionMode::solve(0.01, 0);
        ADD_FAILURE() << "accepted mode 0";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "torsion mode number");
        EXPECT_EQ(e.value(), "0");
        EXPECT_NE(e.rule().find("1 or 2"), std::string::npos);
    }
}
