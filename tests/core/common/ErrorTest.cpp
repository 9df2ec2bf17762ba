// Bad input as one exception type whose message names the field, the value and the rule.
#include "core/common/Error.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace flutter;

TEST(Error, MessageNamesFieldValueAndRule) {
    const InputError e("chord", "-0.076", "must be positive");
    EXPECT_EQ(e.field(), "chord");
    EXPECT_EQ(e.value(), "-0.076");
    EXPECT_EQ(e.rule(), "must be positive");
    EXPECT_STREQ(e.what(), "chord = -0.076: must be positive");
    // an empty value is said to be empty rather than left blank
    EXPECT_STREQ(InputError("series name", "", "must not be empty").what(),
                 "series name = (empty): must not be empty");
    // the CLI and the GUI catch it as the standard library's bad-argument type
    const std::invalid_argument& base = e;
    EXPECT_STREQ(base.what(), e.what());
}

// Values are quoted to 12 significant figures: enough to recognise what was typed, without
// the binary tail (0.1 + 0.2 is shown as 0.3, not 0.30000000000000004).
TEST(Error, ValuesAreQuotedToTwelveFigures) {
    EXPECT_EQ(InputError::str(0.1 + 0.2), "0.3");
    EXPECT_EQ(InputError::str(1.0 / 3.0), "0.333333333333");
    EXPECT_EQ(InputError::str(-0.001), "-0.001");
    EXPECT_EQ(InputError::str(98.0e9), "98000000000");
    EXPECT_EQ(InputError::str(1.5e-20), "1.5e-20");
    EXPECT_EQ(InputError::str(42), "42");
    EXPECT_EQ(InputError::str(std::numeric_limits<double>::infinity()), "inf");
}

TEST(Error, RequirePositiveAndRequireFinite) {
    EXPECT_NO_THROW(requirePositive("chord", 0.076));
    EXPECT_NO_THROW(requirePositive("chord", std::numeric_limits<double>::min()));
    EXPECT_NO_THROW(requireFinite("twist", -1e300));
    for (double v : {0.0, -0.0, -3.0}) {
        try {
            requirePositive("free length", v);
            ADD_FAILURE() << v << " accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "free length");
            EXPECT_EQ(e.value(), InputError::str(v));
            EXPECT_EQ(e.rule(), "must be positive");
        }
    }
    // non-finite values are refused as such, by both (positive implies finite)
    for (double v : {std::nan(""), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
        for (auto check : {requirePositive, requireFinite}) {
            try {
                check("velocity", v);
                ADD_FAILURE() << v << " accepted";
            } catch (const InputError& e) {
                EXPECT_EQ(e.field(), "velocity");
                EXPECT_EQ(e.rule(), "must be a finite number");
            }
        }
    }
}
