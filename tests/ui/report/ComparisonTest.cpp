#include "ui/report/Comparison.h"

#include <gtest/gtest.h>
#include <limits>

using namespace flutter::ui;

TEST(Comparison, DifferencesAreAbsoluteAndRelativeToMeasured) {
    // 50.1 vs 48.2: difference 1.9, 100 * 1.9 / 48.2 = 3.9419...
    EXPECT_EQ(comparisonRow("f1", 50.1, 48.2, 2),
              QStringList({"f1", "50.10", "48.20", "1.90", "3.9"}));
    // Negative measured: percent relative to |measured| keeps the sign of the difference.
    EXPECT_EQ(comparisonRow("x", -9.0, -10.0, 1),
              QStringList({"x", "-9.0", "-10.0", "1.0", "10.0"}));
}

TEST(Comparison, MissingPredictionIsTextNeverANumber) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& pred : {std::optional<double>{}, std::optional<double>{nan},
                             std::optional<double>{std::numeric_limits<double>::infinity()}}) {
        const auto row = comparisonRow("U_F", pred, 27.0, 1);
        EXPECT_EQ(row, QStringList({"U_F", kNotConverged, "27.0", kNotConverged, kNotConverged}));
    }
    EXPECT_EQ(comparisonRow("MAC", std::nullopt, 0.9, 2, "n/a — no mode shape")[1],
              "n/a — no mode shape");
}

TEST(Comparison, MissingOrZeroMeasurement) {
    EXPECT_EQ(comparisonRow("f", 5.0, std::nullopt, 1),
              QStringList({"f", "5.0", kNotMeasured, kNotMeasured, kNotMeasured}));
    EXPECT_EQ(comparisonRow("f", 5.0, 0.0, 1),
              QStringList({"f", "5.0", "0.0", "5.0", kMeasuredZero}));
}

TEST(Comparison, NoNegativeZero) {
    EXPECT_EQ(formatNumber(-0.001, 2), "0.00");
    EXPECT_EQ(formatNumber(-0.006, 2), "-0.01");
    EXPECT_EQ(comparisonHeaders("Mode", "Hz"),
              QStringList({"Mode", "Predicted [Hz]", "Measured [Hz]", "Difference [Hz]",
                           "Difference [%]"}));
    EXPECT_EQ(comparisonHeaders("MAC", "")[1], "Predicted");
}
