// Locale-independent number text (core/io/NumberText.h) against the C library in the "C"
// locale (an independent implementation of the same printf/strtod rules), exact round trips,
// and the refusals of the lab's import rules.
#include "core/io/NumberText.h"
#include "core/io/CommaLocale.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

using namespace flutter;

using testlocale::CommaLocale;
using testlocale::printfC;

TEST(NumberText, ShortestReadsBackToTheSameDouble) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> mant(-1.0, 1.0);
    std::uniform_int_distribution<int> exp(-300, 300);
    for (int i = 0; i < 20000; ++i) {
        const double v = std::ldexp(mant(rng), exp(rng));
        const std::string t = numtext::shortest(v);
        const auto back = numtext::parseDouble(t);
        ASSERT_TRUE(back.has_value()) << t;
        EXPECT_EQ(*back, v) << t;  // exact: round trip is the rule
        // Never longer than the 17 digits that always round-trip.
        EXPECT_LE(t.size(), printfC(v, 17).size()) << t;
    }
    EXPECT_EQ(numtext::shortest(0.1), "0.1");
    EXPECT_EQ(printfC(0.28, 17), "0.28000000000000003");  // what %.17g wrote before
    EXPECT_EQ(numtext::shortest(0.28), "0.28");
    EXPECT_EQ(numtext::shortest(0.1 * 3), "0.30000000000000004");  // a different double
}

TEST(NumberText, SignificantDigitsEqualPrintfInTheCLocale) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> mant(-1.0, 1.0);
    std::uniform_int_distribution<int> exp(-40, 40);
    for (int digits : {15, 17}) {
        for (int i = 0; i < 5000; ++i) {
            const double v = std::ldexp(mant(rng), exp(rng));
            ASSERT_EQ(numtext::significant(v, digits), printfC(v, digits)) << v;
        }
    }
    // A value converted on the way out (0.3 m in mm computed as 0.1 * 3): 15 digits hide the
    // conversion's last bit.
    EXPECT_EQ(numtext::significant(0.1 * 3, 15), "0.3");
}

TEST(NumberText, CommaLocaleChangesNothing) {
    const std::string before = numtext::shortest(305.5) + numtext::significant(0.28, 15);
    CommaLocale loc;
    if (!loc.active) GTEST_SKIP() << "no comma-decimal locale installed (apt: locales, de_DE)";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", 305.5);
    ASSERT_EQ(std::string(buf), "305,5") << "the locale should be comma-decimal";
    EXPECT_EQ(numtext::shortest(305.5) + numtext::significant(0.28, 15), before);
    EXPECT_EQ(numtext::parseDouble("305.5").value_or(0), 305.5);
    EXPECT_FALSE(numtext::parseDouble("305,5").has_value());
}

TEST(NumberText, ParseDoubleAcceptsDecimalTextOnly) {
    EXPECT_EQ(numtext::parseDouble("-1.25e-3").value_or(0), -1.25e-3);
    EXPECT_EQ(numtext::parseDouble("12").value_or(0), 12.0);
    EXPECT_EQ(numtext::parseDouble("1E3").value_or(0), 1000.0);
    for (const char* bad : {"", " 1", "1 ", "+1", "0x5F0", "305,5", "1e", "e5", "-", ".", "inf",
                            "nan", "1e999", "1,000", "1.2.3", "--1", "1e+"}) {
        std::string why;
        EXPECT_FALSE(numtext::parseDouble(bad, &why).has_value()) << "'" << bad << "'";
        EXPECT_FALSE(why.empty()) << bad;
    }
}

TEST(NumberText, ParseIntegerRefusesFractionsHexAndOverflow) {
    EXPECT_EQ(numtext::parseInteger("6").value_or(0), 6);
    EXPECT_EQ(numtext::parseInteger("-42").value_or(0), -42);
    EXPECT_EQ(numtext::parseInteger("9223372036854775807").value_or(0),
              std::numeric_limits<std::int64_t>::max());
    std::string why;
    EXPECT_FALSE(numtext::parseInteger("6.7", &why).has_value());
    EXPECT_NE(why.find("no fraction"), std::string::npos) << why;
    EXPECT_FALSE(numtext::parseInteger("1e10", &why).has_value());
    EXPECT_NE(why.find("no fraction or exponent"), std::string::npos) << why;
    EXPECT_FALSE(numtext::parseInteger("0x5F0", &why).has_value());
    EXPECT_FALSE(numtext::parseInteger("99999999999999999999", &why).has_value());
    EXPECT_NE(why.find("within"), std::string::npos) << why;
    EXPECT_FALSE(numtext::parseInteger("", &why).has_value());
}

TEST(NumberText, IntegerText) {
    EXPECT_EQ(numtext::integer(0), "0");
    EXPECT_EQ(numtext::integer(-1234567890123), "-1234567890123");
}
