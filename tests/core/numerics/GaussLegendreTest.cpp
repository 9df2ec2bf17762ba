// Gauss–Legendre rules against the properties that define them.
#include "core/numerics/GaussLegendre.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;

TEST(GaussLegendre, ExactForPolynomialsOfDegree2nMinus1) {
    for (int n : {1, 2, 5, 12, 20}) {
        const GaussRule r = gaussLegendre(n, -0.3, 1.7);
        for (int p = 0; p <= 2 * n - 1; ++p) {
            double s = 0;
            for (int k = 0; k < n; ++k) s += r.w[k] * std::pow(r.x[k], p);
            const double exact = (std::pow(1.7, p + 1) - std::pow(-0.3, p + 1)) / (p + 1);
            EXPECT_NEAR(s, exact, 1e-13 * std::max(1.0, std::abs(exact))) << n << " " << p;
        }
    }
    EXPECT_THROW(gaussLegendre(0), InputError);
}

// Degree 2n is the first the rule misses, by the closed-form remainder
//   ∫f − Σ w f = (b − a)^{2n+1} (n!)⁴ / ((2n + 1) ((2n)!)³) f^{(2n)},
// and for f = ((x − m)/h)^{2n} (m the midpoint, h the half-width) f^{(2n)} = (2n)!/h^{2n}.
// So the rule is not merely accurate: it is the n-point Gauss rule and no other.
TEST(GaussLegendre, MissesDegree2nByTheClosedFormRemainder) {
    const double a = -0.3, b = 1.7, m = 0.5 * (a + b), h = 0.5 * (b - a);
    for (int n = 1; n <= 8; ++n) {
        const GaussRule r = gaussLegendre(n, a, b);
        double sum = 0;
        for (int k = 0; k < n; ++k) sum += r.w[k] * std::pow((r.x[k] - m) / h, 2 * n);
        const double exact = 2 * h / (2 * n + 1);  // ∫ ((x − m)/h)^{2n} dx over [a, b]
        const double lnRemainder = (2 * n + 1) * std::log(b - a) + 4 * std::lgamma(n + 1) -
                                   std::log(2 * n + 1) - 2 * std::lgamma(2 * n + 1) -
                                   2 * n * std::log(h);
        const double remainder = std::exp(lnRemainder);
        // the remainder is a difference of two O(1) numbers: rounding of 1e-15 of them
        EXPECT_NEAR(exact - sum, remainder, 1e-9 * remainder + 1e-15) << n;
    }
}

// Weights sum to the interval's length (degree 0) and are positive; the nodes lie inside (a, b)
// and symmetric about its midpoint with symmetric weights; n = 2 and n = 3 are the textbook
// ±1/√3 and 0, ±√(3/5) with weights 5/9, 8/9, 5/9 (on [−1, 1]).
TEST(GaussLegendre, WeightsSumToTheIntervalAndNodesAreSymmetric) {
    for (int n : {1, 3, 8, 33, 200}) {
        const double a = 2.0, b = 5.5;
        const GaussRule r = gaussLegendre(n, a, b);
        ASSERT_EQ(r.x.size(), size_t(n));
        double sum = 0;
        for (int k = 0; k < n; ++k) {
            sum += r.w[k];
            EXPECT_GT(r.w[k], 0) << n;
            EXPECT_GT(r.x[k], a) << n;
            EXPECT_LT(r.x[k], b) << n;
            EXPECT_NEAR(r.x[k] - a, b - r.x[n - 1 - k], 1e-13 * (b - a)) << n << " " << k;
            EXPECT_NEAR(r.w[k], r.w[n - 1 - k], 1e-12 * r.w[k]) << n << " " << k;
        }
        EXPECT_NEAR(sum, b - a, 1e-13 * (b - a)) << n;
    }
    const GaussRule two = gaussLegendre(2);
    EXPECT_NEAR(std::abs(two.x[0]), 1 / std::sqrt(3.0), 1e-15);
    EXPECT_NEAR(two.w[0], 1.0, 1e-15);
    const GaussRule three = gaussLegendre(3);
    EXPECT_NEAR(std::abs(three.x[0]), std::sqrt(0.6), 1e-15);
    EXPECT_NEAR(three.x[1], 0.0, 1e-15);
    EXPECT_NEAR(three.w[0], 5.0 / 9.0, 1e-15);
    EXPECT_NEAR(three.w[1], 8.0 / 9.0, 1e-15);
    // and a smooth non-polynomial: ∫₀^π sin x dx = 2 to rounding with 12 points (the
    // remainder bound π^25 (12!)⁴ / (25 (24!)³) max|sin^(24)| is 2e-26)
    const GaussRule half = gaussLegendre(12, 0.0, units::kPi);
    double s = 0;
    for (size_t k = 0; k < half.x.size(); ++k) s += half.w[k] * std::sin(half.x[k]);
    EXPECT_NEAR(s, 2.0, 1e-14);
}

TEST(GaussLegendre, PointCountOutsideItsRangeNamesTheField) {
    for (int n : {0, -3, 201}) {
        try {
            gaussLegendre(n);
            ADD_FAILURE() << n << " accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "Gauss points");
            EXPECT_EQ(e.value(), std::to_string(n));
            EXPECT_NE(e.rule().find("[1, 200]"), std::string::npos);
        }
    }
    EXPECT_EQ(gaussLegendre(200).x.size(), 200u);
}
