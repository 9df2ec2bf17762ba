#include "core/structure/RitzModes.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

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

TEST(RitzModes, BeamConstantsAndBoundaryConditions) {
    EXPECT_NEAR(RitzModeSet::epsilon(1), 1.875104, 5e-7);
    EXPECT_NEAR(RitzModeSet::alpha(1), 0.734096, 5e-7);
    EXPECT_NEAR(RitzModeSet::epsilon(2), 4.694091, 5e-7);
    EXPECT_NEAR(RitzModeSet::alpha(2), 1.018466,
                2e-6);  // printed 1.3e-6 low (1.0184673 to 8 figures)
    const RitzModeSet s(5, 0.02);
    for (int i : {0, 2}) {
        const double e = RitzModeSet::epsilon(i == 0 ? 1 : 2);
        EXPECT_NEAR(s.phi(i, 0, 0), 0, 1e-14);
        EXPECT_NEAR(s.phi(i, 0, 1), 0, 1e-13);
        EXPECT_NEAR(s.phi(i, 1, 2) / (e * e), 0, 1e-12);
        EXPECT_NEAR(s.phi(i, 1, 3) / (e * e * e), 0, 1e-12);
        EXPECT_NEAR(std::abs(s.phi(i, 1, 0)), 2.0,
                    1e-12);  // free-end value of the normalised beam mode
    }
    EXPECT_DOUBLE_EQ(s.phi(4, 0.5), 0.25);  // ξ(1-ξ) as printed
    EXPECT_DOUBLE_EQ(s.psi(4, 0.5), 2.0 / 3.0);
    EXPECT_EQ(s.kind(1), RitzModeSet::Kind::FirstTorsion);
}

TEST(RitzModes, DerivativesMatchFiniteDifferences) {
    const RitzModeSet s(5, 0.01);
    const double h = 1e-5;
    for (int i = 0; i < 5; ++i) {
        for (int d = 0; d < 3; ++d) {
            for (double xi : {0.2, 0.55, 0.93}) {
                const double fd = (s.phi(i, xi + h, d) - s.phi(i, xi - h, d)) / (2 * h);
                EXPECT_NEAR(s.phi(i, xi, d + 1), fd, 1e-6 * (1 + std::abs(fd)))
                    << i << " " << d << " " << xi;
            }
            for (double eta : {-0.4, 0.1, 0.3}) {
                const double fd = (s.psi(i, eta + h, d) - s.psi(i, eta - h, d)) / (2 * h);
                EXPECT_NEAR(s.psi(i, eta, d + 1), fd, 1e-7 * (1 + std::abs(fd)));
            }
        }
    }
}

TEST(RitzModes, ModeCountAndBadInput) {
    for (int n = 1; n <= 5; ++n) EXPECT_EQ(RitzModeSet(n, 0.02).size(), n);
    EXPECT_THROW(RitzModeSet(0, 0.02), InputError);
    EXPECT_THROW(RitzModeSet(6, 0.02), InputError);
    EXPECT_THROW(RitzModeSet(2, -1.0), InputError);
    const RitzModeSet two(2, 0.02);
    EXPECT_THROW(two.phi(2, 0.5), InputError);
    EXPECT_GT(two.g(2), two.g(1));  // both torsion roots are available whatever the count
}
