#include "core/numerics/StudentT.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;

// Closed forms: nu = 1 is the Cauchy distribution, nu = 2 has F = 1/2 + t / (2 sqrt(2 + t^2)).
TEST(StudentT, CdfMatchesClosedFormsForOneAndTwoDegrees) {
    for (double t : {-30.0, -3.0, -0.7, 0.0, 0.3, 1.0, 4.5, 100.0}) {
        EXPECT_NEAR(stats::studentTCdf(t, 1), 0.5 + std::atan(t) / units::kPi, 1e-13) << t;
        EXPECT_NEAR(stats::studentTCdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-13) << t;
    }
}

// Printed t tables (e.g. Abramowitz & Stegun table 26.10) and the normal limit 1.959964.
TEST(StudentT, QuantilesMatchTables) {
    EXPECT_NEAR(stats::studentTQuantile(0.975, 1), 12.7062047, 1e-6);
    EXPECT_NEAR(stats::studentTQuantile(0.975, 2), 4.30265273, 1e-7);
    EXPECT_NEAR(stats::studentTQuantile(0.975, 10), 2.22813885, 1e-7);
    EXPECT_NEAR(stats::studentTQuantile(0.995, 5), 4.03214298, 1e-7);
    EXPECT_NEAR(stats::studentTQuantile(0.975, 1e7), 1.95996398, 1e-6);
    EXPECT_NEAR(stats::studentTQuantile(0.025, 10), -2.22813885, 1e-7);
    EXPECT_EQ(stats::studentTQuantile(0.5, 3), 0.0);
}

TEST(StudentT, QuantileInvertsCdf) {
    for (double nu : {1.5, 3.0, 34.0})
        for (double p : {0.6, 0.9, 0.999})
            EXPECT_NEAR(stats::studentTCdf(stats::studentTQuantile(p, nu), nu), p, 1e-12);
}

TEST(StudentT, RejectsBadArguments) {
    EXPECT_THROW(stats::studentTQuantile(1.0, 3), InputError);
    EXPECT_THROW(stats::studentTQuantile(0.9, 0), InputError);
    EXPECT_THROW(stats::incompleteBeta(1, 1, 1.5), InputError);
}
