#include "core/structure/RitzModes.h"

#include "core/common/Error.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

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
