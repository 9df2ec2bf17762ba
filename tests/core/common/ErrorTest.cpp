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

// A value read from a binary or mis-encoded file: what() is a C string, so a NUL byte in the
// value used to end the message there and lose the rule. Control bytes and bytes that are not
// UTF-8 are shown as \xNN, well-formed UTF-8 (a lab's "Kraftmeßdose", "θ_R") as it is, and a
// long value is cut with its length; value() keeps the bytes as they were given.
TEST(Error, ValuesFromBinaryFilesKeepTheRuleInTheMessage) {
    const std::string binary("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
    const InputError e("gauges.csv CSV header", binary,
                       "must name the columns gauge, specimen, ...");
    EXPECT_STREQ(e.what(), "gauges.csv CSV header = \\x89PNG\\x0D\\x0A\\x1A\\x0A\\x00\\x00\\x00"
                           "\\x0DIHDR: must name the columns gauge, specimen, ...");
    EXPECT_EQ(e.value(), binary);
    EXPECT_EQ(std::string(e.what()).find('\0'), std::string::npos);

    EXPECT_STREQ(InputError("name",
                            "Kraftme\xC3\x9F"
                            "dose \xCE\xB8_R",
                            "r")
                     .what(),
                 "name = Kraftme\xC3\x9F"
                 "dose \xCE\xB8_R: r");
    // overlong, surrogate, truncated and out-of-range sequences are not UTF-8 (RFC 3629)
    EXPECT_STREQ(
        InputError("n", "\xC0\xAF|\xED\xA0\x80|\xE2\x82|\xF4\x90\x80\x80|\x7F", "r").what(),
        "n = \\xC0\\xAF|\\xED\\xA0\\x80|\\xE2\\x82|\\xF4\\x90\\x80\\x80|\\x7F: r");

    const std::string longValue(1000, 'a');
    const std::string shown = InputError("line", longValue, "is too long").what();
    EXPECT_EQ(shown, "line = " + std::string(kShownValueBytes, 'a') +
                         "\xE2\x80\xA6 (1000 bytes in all): is too long");
    // a cut never splits a UTF-8 sequence: 159 ASCII bytes, then a two-byte letter
    const std::string atEdge = std::string(kShownValueBytes - 1, 'b') + "\xC3\x9F" + "tail";
    const std::string cut = InputError("v", atEdge, "r").what();
    EXPECT_NE(cut.find(std::string(kShownValueBytes - 1, 'b') + "\xC3\x9F\xE2\x80\xA6 ("),
              std::string::npos);
}
